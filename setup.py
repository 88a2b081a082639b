"""Builds the workbench's C code at install: the simulator's (workbench/sim/native.c, declared
in native.h), the trajectory estimates (workbench/runtime/trajectory.c) and the plane geometry
(workbench/model/geometry.c).

It also compiles the SSL protocols' ``.proto`` files (workbench/ssl/proto/) into ``_pb2``
modules beside them, with grpcio-tools' ``protoc`` (workbench/ssl/proto_build.py), in the
``build_py`` step that wheel and editable installs both run.

Everything else about the package is in pyproject.toml. ``workbench/native_build.py`` describes
the three extension modules (``workbench.sim._native`` through cffi; ``_trajectory`` and
``_geometry``, the estimates and geometry skills call, as plain Extensions); an editable install
(``uv pip install -e .``) puts the built files beside the sources. Without a working C
compiler the install stops with one line saying so: the workbench has no other code to fall
back on.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

from setuptools import setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py


class BuildNative(build_ext):
    """setuptools' build_ext, with a one-line reason when the C code cannot be built."""

    def run(self) -> None:
        try:
            super().run()
        except Exception as exc:  # the compiler's own output is above: say in one line what it means
            compiler = getattr(self.compiler, "compiler_so", None) or ["the C compiler"]
            sys.exit(
                "skill-workbench: cannot build the workbench's C code (workbench/sim/native.c, "
                "workbench/runtime/trajectory.c, workbench/model/geometry.c): "
                f"{compiler[0]} failed ({type(exc).__name__}); install a C compiler (or set CC) "
                "and Python's headers, then install again"
            )


class BuildProtos(build_py):
    """setuptools' build_py, after generating the SSL protocols' ``_pb2`` modules into the sources."""

    def run(self) -> None:
        sys.path.insert(0, str(Path(__file__).resolve().parent / "workbench" / "ssl"))
        try:
            from proto_build import compile_protos  # the package is not importable before its install

            compile_protos(Path(__file__).resolve().parent)
        except RuntimeError as exc:
            sys.exit(f"skill-workbench: cannot compile the SSL protocols (workbench/ssl/proto/*.proto): {exc}")
        finally:
            sys.path.pop(0)
        super().run()


def native_build() -> ModuleType:
    """workbench/native_build.py, read from its file (the package is not importable before its install)."""
    path = Path(__file__).resolve().parent / "workbench" / "native_build.py"
    spec = importlib.util.spec_from_file_location("native_build", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


setup(
    cffi_modules=["workbench/native_build.py:ffibuilder"],
    ext_modules=native_build().extensions(),
    cmdclass={"build_ext": BuildNative, "build_py": BuildProtos},
)
