"""Instructions a frame of bench_sim's plays, counted by callgrind: the figure load does not move.

    python bench/bench_instructions.py [--cases one,12,22] [--tree DIR]

Wall-clock speed on a shared machine moves by 30-40 % from run to run; the number of
instructions a frame takes does not. For each case this steps the play of ``bench_sim.py``
(seed 1, 60 warm-up frames) under ``valgrind --tool=callgrind`` with instrumentation off until the
warm-up is done, counts the next N frames only (a ten-line C library built here with the machine's
``cc`` switches callgrind on and off around them), and prints the count over N. Hash
randomisation is off (``PYTHONHASHSEED=0``): with it on, two runs of the same tree differ by
more than most changes do. What is left moves by a percent or two (the watchdog thread's wakes,
the garbage collector's timing).

``--tree DIR`` counts another checkout (e.g. an older commit from ``git archive``, with its
compiled parts built) with this interpreter: the child imports the session from DIR, in the
package layout of either today or before the folders (``workbench.runner``). valgrind is needed
(Debian's ``valgrind``, which has the header), and a C compiler; a count takes about a minute a
case on this project's machine.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CASES = {  # name: (our robots running skills, their robots, division, frames counted)
    "one": (1, 1, "B", 2000),
    "12": (12, 0, "B", 300),
    "22": (22, 0, "A", 150),
}
CONTROL = """
#include <valgrind/callgrind.h>
void counting_on(void) { CALLGRIND_ZERO_STATS; CALLGRIND_START_INSTRUMENTATION; }
void counting_off(void) { CALLGRIND_STOP_INSTRUMENTATION; }
"""
CHILD = """
import ctypes, sys, tempfile
from pathlib import Path
sys.path.insert(0, "bench")
from bench_sim import play_text
try:
    from workbench.plays.play import load_play
    from workbench.runtime.runner import Session
except ImportError:  # a tree from before the folders
    from workbench.play import load_play
    from workbench.runner import Session
from workbench.workspace import Workspace
control = ctypes.CDLL(sys.argv[1])
ours, theirs, division, frames = int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], int(sys.argv[5])
ws = Workspace(Path.cwd())
path = Path(tempfile.mkdtemp()) / "bench.yaml"
path.write_text(play_text(ours, theirs, division))
session = Session(ws, load_play(path, skill_names=set(ws.skills().classes)), seed=1)
for _ in range(60):
    session.step()
control.counting_on()
for _ in range(frames):
    session.step()
control.counting_off()
"""


def build_control(folder: Path) -> Path:
    """The library that switches callgrind's counting on and off (callgrind's client requests)."""
    (folder / "control.c").write_text(CONTROL)
    library = folder / "control.so"
    built = subprocess.run(
        [os.environ.get("CC", "cc"), "-shared", "-fPIC", "-O1", "-o", str(library), str(folder / "control.c")],
        capture_output=True,
        text=True,
        check=False,
    )
    if built.returncode != 0:
        sys.exit(
            f"bench_instructions: cannot build the counting switch (needs cc and valgrind's header):\n{built.stderr}"
        )
    return library


def count(tree: Path, control: Path, ours: int, theirs: int, division: str, frames: int) -> int:
    """callgrind's instructions for stepping the play ``frames`` frames after the warm-up."""
    script = control.parent / "child.py"
    script.write_text(CHILD)
    run = subprocess.run(
        ["valgrind", "--tool=callgrind", "--instr-atstart=no", "--callgrind-out-file=/dev/null", sys.executable]
        + [str(script), str(control), str(ours), str(theirs), division, str(frames)],
        cwd=tree,
        env=os.environ | {"PYTHONHASHSEED": "0", "PYTHONPATH": str(tree), "OPENBLAS_NUM_THREADS": "1"},
        capture_output=True,
        text=True,
        check=False,
    )
    found = re.search(r"Collected : (\d+)", run.stderr)
    if run.returncode != 0 or found is None:
        sys.exit(f"bench_instructions: the count in {tree} failed:\n{run.stderr[-2000:]}")
    return int(found.group(1))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", default="one,12,22", help=f"comma-separated, of {', '.join(CASES)}")
    parser.add_argument("--tree", type=Path, default=REPO, help="the checkout to count (default: this one)")
    args = parser.parse_args()
    names = args.cases.split(",")
    unknown = [n for n in names if n not in CASES]
    if unknown:
        parser.error(f"--cases: unknown {', '.join(unknown)}; expected some of {', '.join(CASES)}")
    tree = args.tree.resolve()
    with tempfile.TemporaryDirectory() as folder:
        control = build_control(Path(folder))
        for name in names:
            ours, theirs, division, frames = CASES[name]
            per_frame = count(tree, control, ours, theirs, division, frames) / frames
            print(
                f"{tree.name}, case {name} ({ours} of ours running skills, {theirs} of theirs, Division {division}): "
                f"{per_frame / 1000:.1f} k instructions a frame over {frames} frames",
                flush=True,
            )


if __name__ == "__main__":
    main()
