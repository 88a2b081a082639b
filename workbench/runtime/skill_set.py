"""A robot's SkillSet: its own instance of every discovered skill, and the params they load."""

from __future__ import annotations

import traceback
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any, TypeVar, overload

from workbench.config.params import ParamsError, Problem, load_params_file
from workbench.model.destination import Destination
from workbench.model.system import SystemParams
from workbench.runtime.skill import SKILL_FAILURES, DebugDraw, Event, EventKind, Skill, Strategy
from workbench.runtime.vision import VisionModule

__all__ = ["ParamSource", "SkillSet"]

T = TypeVar("T")


class ParamSource:
    """Reads ``params/<skill>.yaml`` files, applying overrides (a play's, ``--set``'s).

    Each file is read and validated once per generation, however many robots load it; a
    reload starts a new generation for the files that changed (validate-then-swap).
    """

    def __init__(self, params_dir: Path, overrides: Mapping[str, Mapping[str, Any]] | None = None) -> None:
        self.params_dir = params_dir
        self.overrides: dict[str, dict[str, Any]] = {k: dict(v) for k, v in (overrides or {}).items()}
        self._cache: dict[str, Any] = {}

    def path(self, skill_name: str) -> Path:
        return self.params_dir / f"{skill_name}.yaml"

    def load(self, skill_name: str, cls: type) -> Any:
        """The validated params of one skill (cached); ParamsError if its file is bad."""
        hit = self._cache.get(skill_name)
        if hit is None:
            try:
                hit = load_params_file(cls, self.path(skill_name), overrides=self.overrides.get(skill_name))
            except ParamsError as exc:
                hit = exc
            self._cache[skill_name] = hit
        if isinstance(hit, ParamsError):
            raise hit
        return hit

    def invalidate(self, skill_names: Iterable[str] | None = None) -> None:
        """Forget cached files so the next load reads them again (all when None)."""
        if skill_names is None:
            self._cache.clear()
        else:
            for name in skill_names:
                self._cache.pop(name, None)


class SkillSet:
    """Every skill, once, for one robot; and the operations the seed runs on all of them."""

    def __init__(
        self,
        robot_id: int,
        skill_classes: Mapping[str, type[Skill]],
        *,
        system: SystemParams,
        vision: VisionModule,
        strategy: Strategy,
        destination: Destination,
    ) -> None:
        self.robot_id = robot_id
        self.destination = destination
        self.debug = DebugDraw()
        self.strategy = strategy
        self.skills: dict[str, Skill] = {}
        self.ran: list[Skill] = []  # run() appends; reset_skills() moves it to last_ran
        self.last_ran: tuple[str, ...] = ()
        self._last_ran_skills: list[Skill] = []  # the skills that ran last frame
        self._system, self._vision = system, vision
        for name, cls in skill_classes.items():
            self.skills[name] = self.new_skill(cls)

    def new_skill(self, cls: type[Skill]) -> Skill:
        """A fresh instance of ``cls`` for this robot (not yet one of its skills: see :meth:`install_skill`)."""
        return cls(
            robot_id=self.robot_id,
            skill_set=self,
            system=self._system,
            vision=self._vision,
            strategy=self.strategy,
            command=self.destination,
            debug=self.debug,
        )

    def install_skill(self, name: str, skill: Skill) -> None:
        """Make ``skill`` this robot's ``name`` (a new skill, or new code for one: live code reload).

        Between frames only. The instance it replaces is forgotten, also as one that ran last
        frame, so it is never uninitialized or reset again.
        """
        old = self.skills.get(name)
        self.skills[name] = skill
        if old is not None and old in self._last_ran_skills:
            self._last_ran_skills = [skill if s is old else s for s in self._last_ran_skills]

    def remove_skill(self, name: str) -> None:
        """Forget the skill ``name`` (its file was removed). Between frames only."""
        old = self.skills.pop(name, None)
        if old is not None:
            self._last_ran_skills = [s for s in self._last_ran_skills if s is not old]

    @overload
    def get_skill(self, name: str) -> Skill: ...

    @overload
    def get_skill(self, name: str, kind: type[T]) -> T: ...

    def get_skill(self, name: str, kind: type[Any] | None = None) -> Any:
        """This robot's skill ``name``; with ``kind``, typed as that and checked to be one.

        ``kind`` is what the caller relies on: best a ``typing.Protocol`` marked
        ``@runtime_checkable`` that names the methods it calls (a skill cannot import another
        skill's class, and with live code that class is new on every save), or a base class.
        TypeError if the skill is not one; KeyError if there is no such skill.
        """
        try:
            skill = self.skills[name]
        except KeyError:
            raise KeyError(f"no skill {name!r}; skills: {', '.join(self.skills)}") from None
        if kind is not None and not isinstance(skill, kind):
            named = {*vars(kind), *getattr(kind, "__annotations__", {})}  # its methods and attributes
            missing = [m for m in named if not m.startswith("_") and not hasattr(skill, m)]
            why = f" (it has no {', '.join(sorted(missing))})" if missing else ""
            raise TypeError(f"skill {name!r} is a {type(skill).__name__}, not a {kind.__name__}{why}")
        return skill

    def evaluate_skills(self) -> list[Skill]:
        """Call ``evaluate`` on every skill that ran this frame, in the order they ran; keep
        each result (``last_evaluation``) and how long it has been frustrated.

        A skill that did not run this frame has nothing to evaluate. Returns the skills whose
        ``evaluate`` raised: they are reported here, and the frame loop stops their robot.
        """
        failed: list[Skill] = []
        for skill in self.ran:
            try:
                ok = bool(skill.evaluate())
            except SKILL_FAILURES:
                failed.append(self._failed(skill, "evaluate"))
                continue
            skill.last_evaluation = ok
            if ok:
                skill.frustrated_since_s = None
            elif skill.frustrated_since_s is None:
                skill.frustrated_since_s = skill.frame.time_s
        return failed

    def update_skills(self) -> list[Skill]:
        """Call ``update`` on every skill that ran this frame, after ``evaluate_skills``, in
        the order they ran. Returns the skills whose ``update`` raised (reported here)."""
        failed: list[Skill] = []
        for skill in self.ran:
            try:
                skill.update()
            except SKILL_FAILURES:
                failed.append(self._failed(skill, "update"))
        return failed

    def load_skill_params(self, source: ParamSource, names: Iterable[str] | None = None) -> list[Problem]:
        """``load_values`` on every skill (or the named ones); the problems of those that failed."""
        problems: list[Problem] = []
        for name in self.skills if names is None else names:
            skill = self.skills.get(name)
            if skill is not None:
                problems.extend(skill.load_values(source))
        return problems

    def reset_skills(self) -> None:
        """After the frame: ``reset_skill`` on every skill that ran, so each may run again next
        frame; and ``uninitialize`` every skill that ran last frame but not this one.

        The second part is what a composite skill would otherwise do by hand: a lower-level
        skill it stopped running starts afresh (``initialize``, its timer reset) the next time
        it runs. ``last_ran`` names this frame's skills, in the order they ran.
        """
        ran = self.ran
        for skill in ran:
            skill.reset_skill()
        if ran != self._last_ran_skills:  # the same skills as last frame (the usual case): nothing stopped
            for skill in self._last_ran_skills:
                if skill not in ran:
                    skill.uninitialize()
            self.last_ran = tuple(skill.get_name() for skill in ran)
        self._last_ran_skills = ran
        self.ran = []

    def _failed(self, skill: Skill, hook: str) -> Skill:
        skill.last_error = traceback.format_exc()
        self.strategy.report(
            Event(
                EventKind.SKILL_ERROR,
                f"{skill.get_name()}.{hook}() on robot {self.robot_id} raised",
                skill.frame.time_s,
                robot_id=self.robot_id,
                skill=skill.get_name(),
                traceback=skill.last_error,
                hook=hook,
            )
        )
        return skill
