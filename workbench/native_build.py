"""The build of the workbench's compiled code, and the check that it is the build of the sources.

Three extension modules, each the one implementation of what it holds:

- ``workbench.sim._native``, the simulator's hot paths (``workbench/sim/native.c``): setup.py
  hands :func:`ffibuilder` to setuptools (``cffi_modules``). The binding's declarations are
  ``native.h``, the same file ``native.c`` includes: one declaration for every caller.
- ``workbench.runtime._trajectory`` (``workbench/runtime/trajectory.c``) and
  ``workbench.model._geometry`` (``workbench/model/geometry.c``), the trajectory estimates and the
  plane geometry skills call: plain CPython extensions (they take and return Python objects),
  :func:`extensions` in setup.py's ``ext_modules``.

``pip install`` / ``uv pip install -e .`` compiles them; an editable install puts the built files
beside the sources. All share ``workbench/sim/python_hypot.h`` (the two CPython extensions
``python_floats.h`` too) and are compiled with :data:`CFLAGS`. Each module remembers the
:func:`source_hash` of the files it was built from, and :func:`load_extension` refuses a build
of other sources, so an edit of the C that was not rebuilt fails at import with how to
rebuild, instead of running stale.
"""

from __future__ import annotations

import hashlib
import importlib
from pathlib import Path
from types import ModuleType
from typing import Any

HERE = Path(__file__).resolve().parent
HYPOT = HERE / "sim" / "python_hypot.h"
FLOATS = HERE / "sim" / "python_floats.h"
SOURCES = (HERE / "sim" / "native.h", HERE / "sim" / "native.c", HYPOT)
TRAJECTORY_SOURCES = (HERE / "runtime" / "trajectory.c", HYPOT, FLOATS)
GEOMETRY_SOURCES = (HERE / "model" / "geometry.c", HYPOT, FLOATS)
# Every operation rounds as written, in the order written: no fused multiply-add, no fast-math
# (a build never changes a seeded run: bench/fingerprint.py). -O3 (after Python's own flags)
# only adds optimizations that keep IEEE results (no reassociation without fast-math): a
# quarter less time in navigate than -O2.
CFLAGS = ["-O3", "-ffp-contract=off", "-fno-fast-math"]
HOW_TO_BUILD = "install the workbench with a C compiler present (`uv pip install -e .` or scripts/install.sh)"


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


def extensions() -> list[Any]:
    """setuptools' Extensions for ``_trajectory`` and ``_geometry`` (setup.py's ``ext_modules``)."""
    from setuptools import Extension

    return [
        Extension(
            name,
            sources=[str(sources[0].relative_to(HERE.parent))],  # relative to the project, as above
            include_dirs=["workbench/sim"],
            define_macros=[("SOURCE_HASH", f'"{source_hash(sources)}"')],
            extra_compile_args=CFLAGS,
            libraries=["m"],
        )
        for name, sources in (
            ("workbench.runtime._trajectory", TRAJECTORY_SOURCES),
            ("workbench.model._geometry", GEOMETRY_SOURCES),
        )
    ]


def load_extension(name: str, sources: tuple[Path, ...]) -> ModuleType:
    """Import the compiled module ``name`` (``_trajectory``, ``_geometry``), checked to be the
    build of ``sources`` as they are now; ImportError saying how to build it otherwise."""
    c_file = sources[0].relative_to(HERE.parent).as_posix()
    try:
        module = importlib.import_module(name)
    except ImportError as exc:  # not built (or built for another Python): there is nothing to run instead
        raise ImportError(f"{name} ({c_file}) is not built for this Python: {HOW_TO_BUILD}") from exc
    if source_hash(sources) not in (None, module.source_hash):
        raise ImportError(
            f"{name} was not built from {c_file} as it is now: "
            "install again (`uv pip install -e .` or scripts/install.sh) to rebuild it"
        )
    return module
