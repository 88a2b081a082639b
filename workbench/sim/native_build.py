"""The build of the simulator's compiled code: cffi's builder for ``workbench.sim._native``.

setup.py hands it to setuptools (``cffi_modules``), so ``pip install`` / ``uv pip install -e .``
compiles ``native.c`` into ``workbench/sim/_native*.so``. The binding's declarations are
``native.h``, the same file ``native.c`` includes: one declaration for every caller.
"""

from __future__ import annotations

from pathlib import Path

from cffi import FFI

HERE = Path(__file__).resolve().parent
HEADER = HERE / "native.h"
# Every operation rounds as written, in the order written: no fused multiply-add, no fast-math
# (a build never changes a seeded run: bench/fingerprint.py). -O2 comes after Python's own flags.
CFLAGS = ["-O2", "-ffp-contract=off", "-fno-fast-math"]


def declarations() -> str:
    """native.h without its preprocessor lines (the include guard), for cffi's ``cdef``."""
    return "\n".join(line for line in HEADER.read_text().splitlines() if not line.lstrip().startswith("#"))


ffibuilder = FFI()
ffibuilder.cdef(declarations())
ffibuilder.set_source(
    "workbench.sim._native",
    '#include "native.h"',
    sources=["workbench/sim/native.c"],  # relative to the project (setuptools runs setup.py there)
    include_dirs=["workbench/sim"],
    extra_compile_args=CFLAGS,
    libraries=["m"],
)
