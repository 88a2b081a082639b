"""Builds the simulator's C code (workbench/sim/native.c, declared in native.h) at install.

Everything else about the package is in pyproject.toml. cffi compiles ``workbench.sim._native``
from ``workbench/sim/native_build.py``; an editable install (``uv pip install -e .``) puts the
built file beside the sources. Without a working C compiler the install stops with one line
saying so: the workbench has no other simulator code to fall back on.
"""

from __future__ import annotations

import sys

from setuptools import setup
from setuptools.command.build_ext import build_ext


class BuildNative(build_ext):
    """setuptools' build_ext, with a one-line reason when the C code cannot be built."""

    def run(self) -> None:
        try:
            super().run()
        except Exception as exc:  # the compiler's own output is above: say in one line what it means
            compiler = getattr(self.compiler, "compiler_so", None) or ["the C compiler"]
            sys.exit(
                "skill-workbench: cannot build the simulator's C code (workbench/sim/native.c): "
                f"{compiler[0]} failed ({type(exc).__name__}); install a C compiler (or set CC) "
                "and Python's headers, then install again"
            )

setup(cffi_modules=["workbench/sim/native_build.py:ffibuilder"], cmdclass={"build_ext": BuildNative})
