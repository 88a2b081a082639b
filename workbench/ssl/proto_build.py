"""Compiles the SSL protocols' ``.proto`` files (workbench/ssl/proto/) into ``_pb2`` modules at install.

setup.py calls :func:`compile_protos` from its build step (``build_py``, which an editable install
runs too), so the generated modules sit beside their ``.proto`` files in the package. It needs
``grpcio-tools`` (a build requirement in pyproject.toml: it ships ``protoc`` as a Python package,
no system compiler). The ``.proto`` files import each other by their path from the repository
root (``workbench/ssl/proto/...``), which makes the generated modules import each other as
``workbench.ssl.proto.X_pb2``.
"""

from __future__ import annotations

from pathlib import Path

PROTO_DIR = Path(__file__).resolve().parent / "proto"


def proto_files() -> list[Path]:
    return sorted(PROTO_DIR.glob("*.proto"))


def compile_protos(root: Path | None = None) -> list[Path]:
    """Generate ``X_pb2.py`` beside every ``X.proto``; the generated files. RuntimeError naming the
    file and protoc's message when one does not compile, or when grpcio-tools is missing."""
    root = root or PROTO_DIR.parents[2]
    try:
        from grpc_tools import protoc  # type: ignore[import-untyped]
    except ImportError as exc:
        raise RuntimeError(f"grpcio-tools is needed to compile {PROTO_DIR}/*.proto ({exc})") from None
    import importlib.resources

    well_known = str(importlib.resources.files("grpc_tools") / "_proto")  # google/protobuf/any.proto
    files = [str(p.relative_to(root)) for p in proto_files()]
    code = protoc.main(["grpc_tools.protoc", f"-I{root}", f"-I{well_known}", f"--python_out={root}", *files])
    if code != 0:
        raise RuntimeError(f"protoc failed ({code}) on {', '.join(files)}: see its message above")
    return [p.with_name(p.stem + "_pb2.py") for p in proto_files()]


if __name__ == "__main__":  # python -m workbench.ssl.proto_build: regenerate by hand
    for path in compile_protos():
        print(path)
