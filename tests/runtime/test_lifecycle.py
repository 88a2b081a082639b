"""The seed's lifecycle is the code path: the order of the hooks in a frame, pinned.

A composite skill runs a lower-level one for a few frames, then stops running it; every hook
of both writes to one log. The frame loop must call, per frame: ``run`` (initialize once, then
execute, the sub-skill inside its parent's execute), then ``SkillSet.evaluate_skills`` (each
skill that ran, in the order it ran), then ``SkillSet.update_skills`` (same order), then motion
control and physics, then ``SkillSet.reset_skills`` (``reset_skill`` of each skill that ran, and
``uninitialize`` of a sub-skill its parent stopped running, by the framework, not by hand).
"""

from __future__ import annotations

import pytest

from workbench.plays.play import load_play
from workbench.runtime.frame import Frame
from workbench.runtime.runner import Session

HOOKS = """
from workbench.api import Skill

class Logged(Skill):
    log: list  # shared with the test, set after construction

    def note(self, hook):
        self.log.append((self.frame.frame_number, self.get_name(), hook))

    def initialize(self):
        self.note("initialize")

    def evaluate(self):
        self.note("evaluate")
        return True

    def update(self):
        self.note("update")
"""

PARENT = (
    HOOKS.replace("class Logged", "class Parent")
    + """
    def execute(self):
        self.note("execute")
        if self.frame.frame_number < 3:  # runs its child for frames 0-2, then no more
            self.skill_set.get_skill("child").run()
"""
)

CHILD = (
    HOOKS.replace("class Logged", "class Child")
    + """
    def execute(self):
        self.note("execute")
"""
)

PLAY = """
skill: parent
timeout_s: 1.0
ball: {position: [0.0, 0.0]}
ours:
  - {id: 0, position: [-2.0, 0.0], heading_deg: 0, skill: parent}
validations:
  - eventually: robot_near_point
    robot: 0
    point: [4.0, 2.5]
    distance_m: 0.01
"""


@pytest.fixture
def session(workspace_factory) -> Session:
    ws = workspace_factory({"skills/parent.py": PARENT, "skills/child.py": CHILD, "plays/p.yaml": PLAY})
    return Session(ws, load_play(ws.play_file("p"), skill_names=set(ws.skills().classes)), seed=1)


def test_the_hooks_of_a_frame_run_in_the_seeds_order(session: Session) -> None:
    skill_set = session.skill_sets[0]
    log: list[tuple[int, str, str]] = []
    for skill in skill_set.skills.values():
        skill.log = log  # type: ignore[attr-defined]
    after: list[tuple[int, dict[str, bool], dict[str, bool], tuple[str, ...]]] = []

    def end_of_frame(frame: Frame) -> None:  # after physics and reset_skills
        skills = skill_set.skills
        after.append(
            (
                frame.frame_number - 1,
                {n: k.has_been_run for n, k in skills.items()},
                {n: k.initialized for n, k in skills.items()},
                skill_set.last_ran,
            )
        )

    session.add_frame_listener(end_of_frame)
    for _ in range(5):
        session.step()

    frame0 = [
        (0, "parent", "initialize"),
        (0, "parent", "execute"),
        (0, "child", "initialize"),
        (0, "child", "execute"),
        (0, "parent", "evaluate"),
        (0, "child", "evaluate"),
        (0, "parent", "update"),
        (0, "child", "update"),
    ]
    with_child = [
        ("parent", "execute"),
        ("child", "execute"),
        ("parent", "evaluate"),
        ("child", "evaluate"),
        ("parent", "update"),
        ("child", "update"),
    ]
    alone = [("parent", "execute"), ("parent", "evaluate"), ("parent", "update")]
    expected = frame0 + [(f, *h) for f in (1, 2) for h in with_child] + [(f, *h) for f in (3, 4) for h in alone]
    assert log == expected

    # reset_skills after every frame: nothing counts as run; the child, no longer run from
    # frame 3 on, was uninitialized by the framework (its next run would initialize it again).
    assert all(not any(ran.values()) for _, ran, _, _ in after)
    assert [(f, init["child"], names) for f, _, init, names in after] == [
        (0, True, ("parent", "child")),
        (1, True, ("parent", "child")),
        (2, True, ("parent", "child")),
        (3, False, ("parent",)),
        (4, False, ("parent",)),
    ]
    assert all(init["parent"] for _, _, init, _ in after)


def test_a_sub_skill_run_again_after_a_pause_initializes_afresh(workspace_factory) -> None:
    child_again = PARENT.replace("if self.frame.frame_number < 3:", "if self.frame.frame_number != 2:")
    ws = workspace_factory({"skills/parent.py": child_again, "skills/child.py": CHILD, "plays/p.yaml": PLAY})
    session = Session(ws, load_play(ws.play_file("p"), skill_names=set(ws.skills().classes)), seed=1)
    log: list[tuple[int, str, str]] = []
    for skill in session.skill_sets[0].skills.values():
        skill.log = log  # type: ignore[attr-defined]
    for _ in range(5):
        session.step()
    assert [f for f, name, hook in log if (name, hook) == ("child", "initialize")] == [0, 3]
    assert [f for f, name, hook in log if (name, hook) == ("parent", "initialize")] == [0]
