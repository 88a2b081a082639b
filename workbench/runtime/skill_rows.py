"""The live panel's rows: which of a robot's skills a frame shows, and each one's :class:`SkillRecord`.

A robot's rows are its assigned skill first, then every other skill that ran this frame, is
initialized or raised, in the catalog's order. Each row holds the answers of the queries the
panel shows (``is_valid``, ``is_finished``, ``exposed_values``, the timer, the state); a query
that raises shows as ``"raised Name"`` rather than stopping the frame. A Session asks for the
rows of the frames it builds whole (under a Recorder or the browser); headless trials never do.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping
from typing import Any

from workbench.runtime.frame import SkillRecord
from workbench.runtime.skill import Skill
from workbench.runtime.skill_set import SkillSet
from workbench.workspace import code_version

__all__ = ["SkillRows"]

_new_row = tuple.__new__


def _raised(exc: Exception) -> str:
    return f"raised {type(exc).__name__}"


def _state_value(value: Any) -> Any:
    return value if value is None or isinstance(value, str | int | float | bool) else str(value)


# The state Enum member's name and value, by the member's id (an Enum member's name and value
# are slow to read, and never change; its hash is a Python call): (member, name, value). The
# member is held, so its id is never another object's.
_STATES: dict[int, tuple[enum.Enum, str, Any]] = {}


def _state(state: enum.Enum) -> tuple[enum.Enum, str, Any]:
    """The state Enum member, its name and its value (kept in ``_STATES``)."""
    got = _STATES[id(state)] = (state, state.name, _state_value(state.value))
    return got


class _Shown:
    """A skill that can be shown for a robot: the skill, its name and its code version (read once:
    a skill object runs one version of its file)."""

    __slots__ = ("code", "name", "skill")

    def __init__(self, skill: Skill) -> None:
        self.skill = skill
        self.name = skill.get_name()
        version = code_version(type(skill))
        self.code = version.label() if version is not None else None

    def row(self, has_been_run: bool, vision_time_s: float) -> SkillRecord:
        """This frame's row: the queries the live panel makes (one that raises is shown so)."""
        skill = self.skill
        initialized = skill.initialized
        try:
            valid: bool | str = bool(skill.is_valid())
        except Exception as exc:
            valid = _raised(exc)
        finished: bool | str | None = None
        if skill.params is not None:
            try:
                finished = bool(skill.is_finished())
            except Exception as exc:
                finished = _raised(exc)
        try:
            got = skill.exposed_values()
            exposed: dict[str, Any] | str = (
                got.copy() if type(got) is dict else dict(got) if isinstance(got, Mapping) else str(got)
            )
        except Exception as exc:
            exposed = _raised(exc)
        state = skill.state
        if state is None:
            name = value = None
        else:
            known = _STATES.get(id(state))
            _, name, value = known if known is not None and known[0] is state else _state(state)
        if initialized:
            since = skill.frustrated_since_s
            timer_s: float | None = skill.timer.elapsed_s()
            frustrated_s: float | None = 0.0 if since is None else vision_time_s - since
        else:
            timer_s = frustrated_s = None
        # The row made as the tuple it is (a NamedTuple's own __new__ is a Python call).
        return _new_row(SkillRecord, (self.name, initialized, has_been_run, timer_s, valid, skill.last_evaluation,
                                      frustrated_s, finished, name, value, exposed, skill.last_error, self.code))


class SkillRows:
    """The rows of every robot's skills, frame by frame (made anew by
    ``Session.follow_skills`` when the robots' skill objects change, at a reset or a live-code reload)."""

    def __init__(self, skill_sets: Mapping[int, SkillSet], assigned: Mapping[int, Skill | None],
                 catalog: Mapping[str, type]) -> None:
        self._order = {name: i for i, name in enumerate(catalog)}
        # Per robot: its skill set, its assigned skill, the skills shown so far (in panel order).
        self._robots: list[tuple[int, SkillSet, Skill | None, list[_Shown], set[str]]] = []
        for rid, skill_set in skill_sets.items():
            skill = assigned.get(rid)
            shown = [_Shown(skill)] if skill is not None else []
            self._robots.append((rid, skill_set, skill, shown, {s.name for s in shown}))

    def rows(self, vision_time_s: float) -> dict[int, tuple[SkillRecord, ...]]:
        """Each robot's rows now (a robot with none is left out)."""
        out: dict[int, tuple[SkillRecord, ...]] = {}
        for rid, skill_set, assigned, shown, names in self._robots:
            ran = skill_set.last_ran
            for name in ran:
                if name not in names:  # ran for the first time: shown from now on, in the panel's order
                    names.add(name)
                    shown.append(_Shown(skill_set.skills[name]))
                    shown.sort(key=lambda s, a=assigned: (s.skill is not a, self._order.get(s.name, len(self._order))))
            rows = []
            for entry in shown:
                has_run = entry.name in ran
                if has_run or entry.skill is assigned or entry.skill.initialized or entry.skill.last_error:
                    rows.append(entry.row(has_run, vision_time_s))
            if rows:
                out[rid] = tuple(rows)
        return out
