"""Fingerprint seeded runs: a hash of every frame's true world, to prove a change bit-identical.

    python bench/fingerprint.py OUT.json            # write the fingerprints of this tree
    python bench/fingerprint.py --check OUT.json    # compare; exit 1 and name what differs

Runs every play in ``plays/`` plus bench_sim's crowds (12 and 22 robots) and its 6 v 6 game,
with perfect and realistic vision and seeds 1 and 2, for up to 600 frames each (about 35 s),
hashing the ball and every robot (position, heading, velocities) after every frame. A speed-up
that claims to change nothing must print ``204/204 identical`` against the file written
before it.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import struct
import sys
import tempfile
from pathlib import Path

from bench_sim import GAME_6V6, play_text

from workbench.plays.play import load_play
from workbench.runtime.runner import Session
from workbench.runtime.vision import VisionPreset
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[1]
FRAMES = 600


def fingerprint(session: Session, frames: int = FRAMES) -> str:
    h = hashlib.sha1()
    for _ in range(frames):
        session.step()
        b = session.sim.ball()
        h.update(struct.pack("6d", b.x, b.y, b.z, b.vx, b.vy, b.vz))
        for r in session.sim.robots():
            h.update(struct.pack("6d", r.x, r.y, r.heading, r.vx, r.vy, r.omega))
        if session.outcome is not None:
            h.update(str(session.outcome).encode())
            break
    return h.hexdigest()


def fingerprints() -> dict[str, str]:
    ws = Workspace(REPO)
    names = set(ws.skills().classes)
    out: dict[str, str] = {}
    with tempfile.TemporaryDirectory() as tmp:
        extra = Path(tmp)
        (extra / "crowd12.yaml").write_text(play_text(12, 0, "B"))
        (extra / "crowd22.yaml").write_text(play_text(22, 0, "A"))
        (extra / "game6v6.yaml").write_text(GAME_6V6)
        for path in sorted((REPO / "plays").glob("*.yaml")) + sorted(extra.glob("*.yaml")):
            play = load_play(path, skill_names=names)
            for vision in (VisionPreset.PERFECT, VisionPreset.REALISTIC):
                for seed in (1, 2):
                    out[f"{path.stem}/{vision.value}/{seed}"] = fingerprint(Session(ws, play, seed=seed, vision=vision))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare with FILE instead of writing it")
    parser.add_argument("file", type=Path)
    args = parser.parse_args()
    out = fingerprints()
    if not args.check:
        args.file.write_text(json.dumps(out, indent=0))
        print(f"{len(out)} fingerprints written to {args.file}")
        return
    ref = json.loads(args.file.read_text())
    differ = [k for k in ref if ref[k] != out.get(k)]
    print(f"{len(ref) - len(differ)}/{len(ref)} identical")
    for k in differ:
        print("differs:", k)
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
