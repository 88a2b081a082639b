"""The simulator's hot paths in C: ``native.c``, compiled on first use, with Python beside it.

``native.c`` holds the speculative contact pre-solve (:mod:`workbench.sim.speculative`), the
once-a-frame reading and driving of every robot (:mod:`workbench.sim.physics`) and every robot's
motion control (:class:`workbench.runtime.motion.MotionBatch`). It is compiled
with the machine's C compiler into a cache folder (``$XDG_CACHE_HOME/skill-workbench``, else
``~/.cache/skill-workbench``, else the temp folder), once per source, flags and machine, and
loaded with ctypes. It needs no Chipmunk header and links against nothing: it calls Chipmunk
through function pointers taken from pymunk's own cffi library.

Every C function does the same floating-point operations in the same order as its Python
version, so both give bit-identical worlds (tests check it). Without a C compiler, or with
``WORKBENCH_PURE_PYTHON=1``, the Python versions run instead (slower: see README, Performance).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import platform
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from pymunk._chipmunk_cffi import ffi, lib

__all__ = ["BodyApi", "address", "backend", "library"]

_SOURCE = Path(__file__).with_name("native.c")
PURE_PYTHON_ENV = "WORKBENCH_PURE_PYTHON"
# No -ffast-math, no fused multiply-add: the C versions must round exactly as Python does.
_CFLAGS = ["-O2", "-shared", "-fPIC", "-ffp-contract=off", "-fno-fast-math"]

_loaded: ctypes.CDLL | None = None
_load_error: str | None = None


def address(name: str) -> int:
    """Address of a Chipmunk function in pymunk's library."""
    return int(ffi.cast("uintptr_t", ffi.addressof(lib, name)))


class BodyApi(ctypes.Structure):
    """The Chipmunk body functions ``robots_read`` and ``robots_drive`` call."""

    _fields_ = [
        (name, ctypes.c_void_p)
        for name in (
            "cpBodyGetPosition",
            "cpBodyGetVelocity",
            "cpBodyGetAngle",
            "cpBodyGetAngularVelocity",
            "cpBodySetVelocity",
            "cpBodySetAngularVelocity",
        )
    ]

    @classmethod
    def from_pymunk(cls) -> BodyApi:
        return cls(*(address(name) for name, _ in cls._fields_))


def _cache_folders() -> list[Path]:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return [Path(base) / "skill-workbench", Path(tempfile.gettempdir()) / "skill-workbench"]


def _compile(source: bytes) -> Path:
    """Build the shared library (once per source, compiler flags and machine); its path."""
    compiler = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if compiler is None:
        raise OSError("no C compiler (cc or gcc) on PATH")
    key = hashlib.sha1(source + " ".join(_CFLAGS).encode() + platform.machine().encode()).hexdigest()[:16]
    for folder in _cache_folders():
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        target = folder / f"native-{key}.so"
        if target.exists():
            return target
        break
    else:
        raise OSError("no writable cache folder for the compiled simulator code")
    # Build beside the target and rename: parallel workers never load a half-written file.
    fd, partial = tempfile.mkstemp(dir=target.parent, suffix=".so")
    os.close(fd)
    try:
        result = subprocess.run(
            [compiler, *_CFLAGS, "-o", partial, str(_SOURCE), "-lm"], capture_output=True, text=True, check=False
        )
        if result.returncode != 0:
            raise OSError(f"{compiler} failed on {_SOURCE}: {result.stderr.strip()[:500]}")
        os.replace(partial, target)
    finally:
        if os.path.exists(partial):
            os.unlink(partial)
    return target


def _check(dll: ctypes.CDLL) -> None:
    """Refuse a library whose structs do not match pymunk's or this module's."""
    from workbench.sim.speculative import Speculation

    dll.speculative_sizes.restype = ctypes.c_int
    dll.speculative_sizes.argtypes = [ctypes.c_int]
    dll.body_api_size.restype = ctypes.c_int
    if dll.speculative_sizes(0) != ffi.sizeof("cpContactPointSet"):
        raise OSError("cpContactPointSet differs between pymunk and native.c")
    if dll.speculative_sizes(1) != ctypes.sizeof(Speculation):
        raise OSError("the Speculation struct differs between native.c and speculative.py")
    if dll.body_api_size() != ctypes.sizeof(BodyApi):
        raise OSError("the BodyApi struct differs between native.c and native.py")
    from workbench.runtime.motion import MotionLimits

    dll.motion_limits_size.restype = ctypes.c_int
    if dll.motion_limits_size() != ctypes.sizeof(MotionLimits):
        raise OSError("the MotionLimits struct differs between native.c and motion.py")
    dll.motion_control.restype = None
    dll.motion_control.argtypes = [ctypes.c_void_p, ctypes.c_int] + [ctypes.c_void_p] * 5
    dll.python_hypot.restype = ctypes.c_double
    dll.python_hypot.argtypes = [ctypes.c_double, ctypes.c_double]
    dll.robots_read.restype = None
    dll.robots_read.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p]
    dll.robots_drive.restype = None
    dll.robots_drive.argtypes = [ctypes.c_void_p] * 3 + [ctypes.c_int] + [ctypes.c_void_p] * 3 + [ctypes.c_double] * 3


def library() -> ctypes.CDLL | None:
    """The compiled library, or None (and the reason printed once) to use the Python code."""
    global _loaded, _load_error
    if _loaded is not None or _load_error is not None:
        return _loaded
    if os.environ.get(PURE_PYTHON_ENV, "") not in ("", "0"):
        _load_error = f"{PURE_PYTHON_ENV} is set"
        return None
    try:
        dll = ctypes.CDLL(str(_compile(_SOURCE.read_bytes())))
        _check(dll)
    except OSError as exc:
        _load_error = str(exc)
        print(f"workbench: the simulator runs its pure-Python code (slower): {exc}", file=sys.stderr)
        return None
    _loaded = dll
    return dll


def backend() -> str:
    """``"c"`` when the compiled code is in use, else ``"python"``."""
    return "c" if library() is not None else "python"
