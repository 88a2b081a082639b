"""The mypyc trial: a copy of this tree with the frame loop's framework modules compiled by mypyc.

    python bench/mypyc_trial.py [OUT]     # build the copy (default: a new temporary folder)

Copies ``workbench/``, ``skills/``, ``params/``, ``plays/`` and ``bench/`` (with the C extension
and the ``_pb2`` modules already built here) into OUT, marks the few classes mypyc must treat
specially (below), and compiles ``MODULES`` with mypyc, which it needs installed
(``uv pip install mypy``). The tree here is left as it is. Then measure the copy against this
tree with the same Python, e.g.::

    cd OUT && PYTHONPATH=$PWD python bench/bench_sim.py --seconds 3 --no-scaling
    cd OUT && PYTHONPATH=$PWD python bench/fingerprint.py --check BEFORE.json

What it found (issue 12; callgrind, 12 robots): about 6 % fewer instructions a frame with every
class native, about 10 % with vision's frame classes left to the interpreter; the skills, which
stay interpreted (teams copy and reload them), read native attributes through descriptors that
CPython 3.11 does not specialize and that box a float on every read.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MODULES = [
    "workbench/runtime/skill.py",
    "workbench/runtime/skill_set.py",
    "workbench/runtime/runner.py",
    "workbench/runtime/vision.py",
    "workbench/runtime/motion.py",
    "workbench/runtime/navigation.py",
    "workbench/model/geometry.py",
    "workbench/model/destination.py",
    "workbench/model/world.py",
    "workbench/model/field.py",
    "workbench/plays/opponents.py",
    "workbench/plays/validation.py",
]
# Left interpreted: workbench/sim/physics.py (the Simulator is weakly referenced, which mypyc's
# native classes do not allow; as a non-native class mypyc 2.4 fails on its nested callback).
IMPORT = "from __future__ import annotations\n"
MARK = "from mypy_extensions import mypyc_attr\n"
# (file, text, replacement): each text must be found once, or the trial stops naming it.
EDITS = [
    # Skills are interpreted subclasses of the compiled Skill.
    ("workbench/runtime/skill.py", "\nclass Skill:", "\n@mypyc_attr(allow_interpreted_subclasses=True)\nclass Skill:"),
    # A property mypyc compiles (it cannot compile a property made of attrgetter).
    (
        "workbench/runtime/skill.py",
        '    frame: VisionFrame = property(attrgetter("vision.current"), doc="The current vision frame.")'
        "  # type: ignore[assignment]\n",
        '    @property\n    def frame(self) -> VisionFrame:\n        """The current vision frame."""\n'
        "        return self.vision.current\n",
    ),
    # mypy keeps self.outcome narrowed to None after this test, across _judge, which sets it; mypyc
    # trusts the narrowing and raises TypeError where the frame is judged. A local is not shared.
    (
        "workbench/runtime/runner.py",
        "        if self.outcome is not None:\n            return None\n        if self.external",
        "        ended: Outcome | None = self.outcome\n        if ended is not None:\n"
        "            return None\n        if self.external",
    ),
] + [
    # What skills read most stays an ordinary class: an interpreted skill reads a native class's
    # attribute 3-5 times slower than a slot (these three native: 6 % gained instead of 10 %).
    ("workbench/runtime/vision.py", f"\n@dataclass(slots=True)\nclass {name}:",
     f"\n@mypyc_attr(native_class=False)\n@dataclass(slots=True)\nclass {name}:")
    for name in ("BallObservation", "RobotObservation", "VisionFrame")
]


def build(out: Path) -> None:
    for part in ("workbench", "skills", "params", "plays", "bench"):
        shutil.copytree(REPO / part, out / part, ignore=shutil.ignore_patterns("__pycache__", "*__mypyc*"))
    for rel, text, new in EDITS:
        path = out / rel
        source = path.read_text()
        if source.count(text) != 1:
            sys.exit(f"mypyc_trial: {rel}: expected to find once: {text.strip()[:70]!r} (the source moved?)")
        source = source.replace(text, new)
        if MARK not in source:
            source = source.replace(IMPORT, IMPORT + "\n" + MARK, 1)
        path.write_text(source)
    # Other modules are checked only as far as the compiled ones use them (as pyproject.toml's
    # [tool.mypy], which the copy has not). Two error codes are off for annotations of frame.py
    # its callers here do not meet (Frame.system may be None, DebugRecord's tuples are plain): the
    # callee is interpreted, so mypyc checks nothing there at run time.
    flags = ["--ignore-missing-imports", "--follow-imports=silent",
             "--disable-error-code=union-attr", "--disable-error-code=arg-type"]
    env = {**os.environ, "CFLAGS": "-ffp-contract=off"}  # as native_build.py: every operation rounds as written
    subprocess.run([sys.executable, "-m", "mypyc", *flags, *MODULES], cwd=out, env=env, check=True)
    check = "import workbench.runtime.runner as m; print(m.__file__)"
    where = subprocess.run([sys.executable, "-c", check], cwd=out, env={**env, "PYTHONPATH": str(out)},
                           capture_output=True, text=True, check=True).stdout.strip()
    if not where.endswith(".so"):
        sys.exit(f"mypyc_trial: the copy imports {where}, not a compiled module")
    print(f"mypyc_trial: built {out} ({len(MODULES)} modules compiled; runner from {Path(where).name})")


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="mypyc_trial_"))
    if out.exists() and any(out.iterdir()):
        sys.exit(f"mypyc_trial: {out} is not empty")
    out.mkdir(parents=True, exist_ok=True)
    build(out)


if __name__ == "__main__":
    main()
