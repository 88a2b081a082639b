"""The build of the workbench's compiled code: its two extension modules.

- ``workbench.sim._native``, the simulator's hot paths: setup.py hands :func:`ffibuilder` to
  setuptools (``cffi_modules``), so ``pip install`` / ``uv pip install -e .`` compiles
  ``native.c`` into ``workbench/sim/_native*.so``. The binding's declarations are ``native.h``,
  the same file ``native.c`` includes: one declaration for every caller.
- ``workbench.runtime._trajectory``, the trajectory estimates skills call
  (``workbench/runtime/trajectory.c``, a plain CPython extension: it takes and returns Python
  objects): :func:`trajectory_extension`, in setup.py's ``ext_modules``.

Both share ``python_hypot.h`` and are compiled with :data:`CFLAGS`. Each module remembers the
:func:`source_hash` of the files it was built from, so an edit of the C that was not rebuilt is
refused at import (:mod:`workbench.sim.native`, :mod:`workbench.runtime.motion`), not run stale.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
SOURCES = (HERE / "native.h", HERE / "native.c", HERE / "python_hypot.h")
TRAJECTORY_SOURCES = (HERE.parent / "runtime" / "trajectory.c", HERE / "python_hypot.h")
# Every operation rounds as written, in the order written: no fused multiply-add, no fast-math
# (a build never changes a seeded run: bench/fingerprint.py). -O3 (after Python's own flags)
# only adds optimizations that keep IEEE results (no reassociation without fast-math): a
# quarter less time in navigate than -O2.
CFLAGS = ["-O3", "-ffp-contract=off", "-fno-fast-math"]


def source_hash(sources: tuple[Path, ...] = SOURCES) -> str | None:
    """A digest of the C sources (default: ``_native``'s) as they are now (None where they are
    not installed)."""
    digest = hashlib.sha256()
    for path in sources:
        try:
            digest.update(path.read_bytes())
        except FileNotFoundError:
            return None
    return digest.hexdigest()[:16]


def declarations() -> str:
    """native.h without its preprocessor lines (the include guard), for cffi's ``cdef``."""
    return "\n".join(line for line in SOURCES[0].read_text().splitlines() if not line.lstrip().startswith("#"))


def ffibuilder() -> Any:
    """cffi's FFI that builds ``workbench.sim._native`` (setuptools calls it at install)."""
    from cffi import FFI

    builder = FFI()
    # The one function the binding adds to native.h's: which sources it was built from.
    builder.cdef(declarations() + "\nconst char *native_source_hash(void);")
    builder.set_source(
        "workbench.sim._native",
        '#include "native.h"\nconst char *native_source_hash(void) { return NATIVE_SOURCE_HASH; }',
        sources=["workbench/sim/native.c"],  # relative to the project (setuptools runs setup.py there)
        include_dirs=["workbench/sim"],
        define_macros=[("NATIVE_SOURCE_HASH", f'"{source_hash()}"')],
        extra_compile_args=CFLAGS,
        libraries=["m"],
    )
    return builder


def trajectory_extension() -> Any:
    """setuptools' Extension that builds ``workbench.runtime._trajectory`` (setup.py's ``ext_modules``)."""
    from setuptools import Extension

    return Extension(
        "workbench.runtime._trajectory",
        sources=["workbench/runtime/trajectory.c"],  # relative to the project, as above
        include_dirs=["workbench/sim"],
        define_macros=[("TRAJECTORY_SOURCE_HASH", f'"{source_hash(TRAJECTORY_SOURCES)}"')],
        extra_compile_args=CFLAGS,
        libraries=["m"],
    )
