"""Local worker processes die with their parent (issue 17): ``kill -9`` of a running ``workbench run
--workers 2`` leaves no worker behind at 100% CPU."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest


def children_of(pid: int) -> set[int]:
    out = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.add(int(entry.name))
    return out


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def descendants(pid: int) -> set[int]:
    found, todo = set(), [pid]
    while todo:
        kids = children_of(todo.pop())
        found |= kids
        todo += list(kids)
    return found


def cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_workers_die_when_their_parent_is_killed() -> None:
    """Whatever the pool's start method (fork, or forkserver when threads run: then the workers
    are the server's children, not the parent's), no worker outlives a parent killed with -9,
    and the helper processes go with them."""
    proc = subprocess.Popen([sys.executable, "-m", "workbench.cli", "run", "intercept_ball", "--trials", "100000",
                             "--workers", "2"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        workers: set[int] = set()
        while len(workers) < 2 and time.monotonic() < deadline:
            tree = descendants(proc.pid)
            workers = {p for p in tree if "resource_tracker" not in cmdline(p)
                       and not ("forkserver" in cmdline(p) and p in children_of(proc.pid))}
            time.sleep(0.05)  # polling interval of a bounded wait
        assert len(workers) >= 2, "the workers did not start"
        everything = descendants(proc.pid)
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    deadline = time.monotonic() + 10
    while any(alive(w) for w in everything) and time.monotonic() < deadline:
        time.sleep(0.05)
    left = [w for w in everything if alive(w)]
    for w in left:
        os.kill(w, signal.SIGKILL)
    assert not [w for w in workers if w in left], f"workers {left} outlived their parent"
    assert not left, f"helper processes {[cmdline(p)[:60] for p in left]} outlived the parent"
