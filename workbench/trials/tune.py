"""Automatic tuning: Optuna searches a skill's declared param bounds for the best success rate.

``workbench tune PLAY --params SKILL.PARAM[,SKILL.PARAM...] --budget B --trials N`` proposes B
candidates (values within each param's declared ``min``/``max``, on its ``step``), scores
every one on the same N trial seeds (common random numbers: two candidates differ by their
values, not by their luck), and reports the best against the current file values.

The score is the success rate; ties are broken by the shorter median time to success. It is
one number for Optuna: ``successes/N - (median_time/timeout) / (2N)``. Success counts differ
by at least ``1/N`` and the time term is under ``1/(2N)``, so the order is exactly "rate first,
then time" (no successes counts as the full timeout).

Sampler: **TPE by default** (``--sampler tpe``), CMA-ES on request (``--sampler cmaes``). Why:

- budgets here are small (tens of candidates, each worth N simulations); CMA-ES needs a few
  generations of 4 + 3 ln(d) candidates each before its covariance means anything, TPE starts
  modelling after a handful of random draws;
- the objective is a staircase (k/N), often with a plateau of candidates that all succeed
  N/N; CMA-ES ranks its population and learns little from ties, TPE only needs "good" vs "bad";
- params are often integers or stepped floats (``search_steps_count``, slider steps): TPE
  samples them natively, CMA-ES rounds a continuous point;
- Optuna's CMA-ES does not search one-dimensional spaces (it falls back to random sampling),
  and tuning one param is common;
- Optuna 5's TPE is multivariate (it learns interactions between params) and uses the
  constant liar, so several machines can share one ``--storage`` study safely.

CMA-ES is the better choice for long runs (budget of 50+ per
param) over several continuous params. Both are seeded with ``--seed``, so the same command
proposes the same candidates.

``--storage sqlite:///tune.db`` keeps the study in a database: an interrupted tune (Ctrl-C)
keeps every finished candidate, and the same command resumes it up to the budget. The study
can be watched with ``optuna-dashboard sqlite:///tune.db``. ``--apply`` writes the best values
into the params files, keeping their comments, atomically; without it no params file changes.
"""

from __future__ import annotations

import enum
import html
import math
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from workbench.config.editor import EditConflict, ParamsEditor
from workbench.config.params import ParamsError, ParamSpec, atomic_write_text
from workbench.config.yaml_edit import YamlEditError
from workbench.plays.play import Play
from workbench.runtime.vision import VisionPreset
from workbench.trials.batch import (
    Batch,
    BatchStopped,
    TrialPool,
    TrialRecord,
    check_batch,
    params_hash,
    reproduce_command,
    summarize,
)
from workbench.trials.sweep import (
    PALETTE,
    Series,
    SweepError,
    html_page,
    numeric_spec,
    short_names,
    svg_plot,
)
from workbench.workspace import Workspace

__all__ = [
    "Candidate",
    "Sampler",
    "TuneError",
    "TuneResult",
    "TunedParam",
    "Tuner",
    "apply_values",
    "format_candidate",
    "parse_tuned_params",
    "score_of",
    "write_tune_report",
]


class TuneError(Exception):
    """Bad tune input or an unusable storage, said in one line (the command line exits 2)."""


class Sampler(enum.Enum):
    TPE = "tpe"
    CMAES = "cmaes"


# ----- what to tune ------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class TunedParam:
    """One param Optuna searches: its skill, spec, and the declared bounds and step."""

    skill: str
    spec: ParamSpec

    @property
    def key(self) -> str:
        return f"{self.skill}.{self.spec.name}"

    @property
    def step(self) -> float | None:
        """The declared step if the bounds hold a whole number of them (values on the GUI's grid)."""
        s, lo, hi = self.spec.step, self.spec.min, self.spec.max
        if s is None or s <= 0 or lo is None or hi is None:
            return None
        n = (hi - lo) / s
        if self.spec.type is int:
            return int(s) if float(s).is_integer() and abs(n - round(n)) < 1e-9 else None
        return s if abs(n - round(n)) < 1e-6 else None

    def distribution(self) -> Any:
        from optuna.distributions import FloatDistribution, IntDistribution

        lo, hi = self.spec.min, self.spec.max
        assert lo is not None and hi is not None
        if self.spec.type is int:
            return IntDistribution(int(lo), int(hi), step=self.step or 1)
        return FloatDistribution(float(lo), float(hi), step=self.step)

    def contains(self, value: float) -> bool:
        """Inside the bounds and on the step grid (what Optuna's distribution accepts)."""
        lo, hi, step = self.spec.min, self.spec.max, self.step
        assert lo is not None and hi is not None
        if not lo <= value <= hi:
            return False
        return step is None or abs((value - lo) / step - round((value - lo) / step)) < 1e-6

    def plain(self, value: Any) -> int | float:
        """The value as the file will hold it (so what is scored is exactly what ``--apply`` writes)."""
        return int(value) if self.spec.type is int else float(f"{float(value):.12g}")


def parse_tuned_params(workspace: Workspace, items: Sequence[str]) -> list[TunedParam]:
    """``SKILL.PARAM`` names (each item may hold several, comma-separated), checked to be tunable."""
    keys = [k.strip() for item in items for k in item.split(",") if k.strip()]
    if not keys:
        raise TuneError("give the params to tune: --params SKILL.PARAM[,SKILL.PARAM...]")
    out: list[TunedParam] = []
    for key in keys:
        try:
            skill, spec = numeric_spec(workspace, key, what="--params")
        except SweepError as exc:
            raise TuneError(str(exc)) from None
        if spec.min is None or spec.max is None:
            raise TuneError(
                f"bad --params {key!r}: it declares no min and max in its Params, so there is nothing to search"
            )
        if not spec.min < spec.max:
            raise TuneError(f"bad --params {key!r}: its declared bounds [{spec.min}, {spec.max}] are not a range")
        if any(p.key == key for p in out):
            raise TuneError(f"--params names {key} twice")
        out.append(TunedParam(skill, spec))
    return out


def score_of(stats: Mapping[str, Any], timeout_s: float) -> float:
    """Success rate, minus a time term too small to outweigh one more success (see the module doc)."""
    n = stats["trials"]
    if n == 0:
        return 0.0
    median = stats["median_time_s"]
    frac = 1.0 if median is None else min(max(median / timeout_s, 0.0), 1.0)
    return stats["success_rate"] - frac / (2 * n)


# ----- results -----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Candidate:
    """One scored set of values (``number`` is Optuna's trial number; -1 for the current values)."""

    number: int
    values: dict[str, int | float]
    stats: dict[str, Any]
    score: float
    params_hash: str
    current: bool = False

    def to_json(self) -> dict[str, Any]:
        return {
            "number": self.number,
            "values": self.values,
            "score": self.score,
            "current": self.current,
            "params_hash": self.params_hash,
            **self.stats,
        }


@dataclass(slots=True)
class TuneResult:
    play: str
    params: list[TunedParam]
    trials: int
    seed: int
    vision: VisionPreset
    sampler: Sampler
    budget: int
    study_name: str
    storage: str | None
    base: dict[str, dict[str, Any]]
    current: Candidate
    candidates: list[Candidate] = field(default_factory=list)  # the study's, in order (resumed ones too)
    pool: str = ""
    stopped: bool = False  # asked to stop or interrupted before the budget
    interrupted: bool = False  # by Ctrl-C (KeyboardInterrupt)
    notes: list[str] = field(default_factory=list)

    @property
    def best(self) -> Candidate:
        """The best scored candidate; the current values if nothing beat (or matched) them."""
        pool = [self.current, *self.candidates]
        return min(pool, key=lambda c: (-c.score, 0 if c.current else 1, c.number))

    @property
    def improved(self) -> bool:
        return not self.best.current and self.best.score > self.current.score

    def overrides_of(self, c: Candidate) -> dict[str, dict[str, Any]]:
        out = {k: dict(v) for k, v in self.base.items()}
        for p in self.params:
            out.setdefault(p.skill, {})[p.spec.name] = c.values[p.key]
        return out

    def reproduce(self, c: Candidate) -> str:
        return reproduce_command(
            self.play, seed=self.seed, trials=self.trials, vision=self.vision, overrides=self.overrides_of(c)
        )

    def to_json(self) -> dict[str, Any]:
        best = self.best
        return {
            "play": self.play,
            "params": [
                {"name": p.key, "min": p.spec.min, "max": p.spec.max, "step": p.step, "type": p.spec.type.__name__}
                for p in self.params
            ],
            "trials": self.trials,
            "seed": self.seed,
            "vision": self.vision.value,
            "sampler": self.sampler.value,
            "budget": self.budget,
            "study": self.study_name,
            "storage": self.storage,
            "set": self.base,
            "stopped": self.stopped,
            "current": self.current.to_json(),
            "best": {**best.to_json(), "reproduce": self.reproduce(best)},
            "improved": self.improved,
            "candidates": [c.to_json() for c in self.candidates],
            "notes": self.notes,
        }


def format_candidate(c: Candidate, names: Mapping[str, str], *, label: str) -> str:
    """One line: ``label values: successes/N (rate, CI), median time``."""
    s = c.stats
    vals = " ".join(f"{names.get(k, k)}={_fmt(v)}" for k, v in c.values.items())
    median = f"{s['median_time_s']:.2f} s" if s["median_time_s"] is not None else "-"
    lo, hi = s["success_ci"]
    return (
        f"{label} {vals}: {s['successes']}/{s['trials']} ({100 * s['success_rate']:.0f}%, "
        f"CI {100 * lo:.0f}-{100 * hi:.0f}%), median {median}"
    )


def _fmt(v: Any) -> str:
    return f"{v:.6g}" if isinstance(v, float) else str(v)


# ----- the tuner ---------------------------------------------------------------------------


def _quiet_optuna() -> Any:
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    return optuna


class Tuner:
    """One tune of one play: validates everything when built, searches when :meth:`run` is called.

    Build it (``TuneError`` / ``ParamsError`` for bad input, before any simulation), then
    ``run(pool, on_candidate=..., should_stop=...)``: it returns a :class:`TuneResult` with every
    candidate of the study. Safe to run from a background thread (the browser's Tune tab); set
    ``should_stop`` to stop between trials, and the result holds what finished.
    """

    def __init__(
        self,
        workspace: Workspace,
        play: Play,
        params: Sequence[TunedParam],
        *,
        budget: int,
        trials: int,
        seed: int = 0,
        vision: VisionPreset = VisionPreset.PERFECT,
        sampler: Sampler = Sampler.TPE,
        storage: str | None = None,
        study_name: str | None = None,
        base: Mapping[str, Mapping[str, Any]] | None = None,
    ) -> None:
        if budget < 1:
            raise TuneError(f"--budget must be at least 1 candidate, got {budget}")
        if trials < 1:
            raise TuneError(f"--trials must be at least 1, got {trials}")
        if not params:
            raise TuneError("give the params to tune: --params SKILL.PARAM[,SKILL.PARAM...]")
        self.workspace = workspace
        self.play = play
        self.params = list(params)
        self.budget = budget
        self.trials = trials
        self.seed = seed
        self.vision = vision
        self.sampler_kind = sampler
        self.base = {k: dict(v) for k, v in (base or {}).items()}
        for p in self.params:
            if p.spec.name in self.base.get(p.skill, {}):
                raise TuneError(f"{p.key} is both tuned (--params) and fixed (--set)")
        in_use = check_batch(workspace, play, vision=vision, overrides=self.base)  # ParamsError if it cannot start
        self.current_values = {p.key: p.plain(in_use[p.skill][p.spec.name]) for p in self.params if p.skill in in_use}
        missing = [p.key for p in self.params if p.key not in self.current_values]
        if missing:
            raise TuneError(f"{', '.join(missing)}: the play's robots do not load that skill")
        self.study_name = study_name or self.default_study_name()
        self.storage_url = storage
        optuna = _quiet_optuna()
        self._storage: Any = None
        if storage is not None:
            try:
                self._storage = optuna.storages.RDBStorage(storage)
            except Exception as exc:
                first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
                raise TuneError(
                    f"bad --storage {storage!r}: {first} (expected a database URL, e.g. sqlite:///tune.db)"
                ) from None
            self._check_stored_study()

    def default_study_name(self) -> str:
        keys = ",".join(p.key for p in self.params)
        base = "".join(f",{s}.{k}={_fmt(v)}" for s, vals in sorted(self.base.items()) for k, v in sorted(vals.items()))
        settings = f"n{self.trials}:seed{self.seed}:{self.vision.value}:{self.sampler_kind.value}"
        return f"{self.play.name}:{keys}:{settings}{base}"

    def _settings(self) -> dict[str, Any]:
        return {
            "play": self.play.name,
            "params": [p.key for p in self.params],
            "trials": self.trials,
            "seed": self.seed,
            "vision": self.vision.value,
            "sampler": self.sampler_kind.value,
            "set": self.base,
        }

    def _check_stored_study(self) -> None:
        optuna = _quiet_optuna()
        try:
            summaries = optuna.get_all_study_summaries(self._storage, include_best_trial=False)
        except Exception as exc:
            raise TuneError(f"cannot read --storage {self.storage_url!r}: {exc}") from None
        for s in summaries:
            if s.study_name == self.study_name:
                stored = s.user_attrs.get("workbench_settings")
                if stored is not None and stored != self._settings():
                    raise TuneError(
                        f"study {self.study_name!r} in {self.storage_url} was made with other settings "
                        f"({stored}); name another with --study"
                    )

    def _sampler(self) -> Any:
        optuna = _quiet_optuna()
        if self.sampler_kind is Sampler.CMAES:
            # (x0, to start at the current values, is deprecated since Optuna 4.9: it starts mid-range.)
            return optuna.samplers.CmaEsSampler(seed=self.seed, n_startup_trials=0, warn_independent_sampling=False)
        # A third of a small budget (at least 4, at most TPE's default 10) explores before modelling.
        return optuna.samplers.TPESampler(seed=self.seed, n_startup_trials=max(4, min(10, self.budget // 3)))

    def _study(self) -> Any:
        optuna = _quiet_optuna()
        study = optuna.create_study(
            study_name=self.study_name,
            storage=self._storage,
            sampler=self._sampler(),
            direction="maximize",
            load_if_exists=True,
        )
        if "workbench_settings" not in study.user_attrs:
            study.set_user_attr("workbench_settings", self._settings())
        return study

    def _evaluate(
        self,
        pool: TrialPool,
        overrides: dict[str, dict[str, Any]],
        should_stop: Callable[[], bool] | None,
        on_record: Callable[[TrialRecord], None] | None,
    ) -> tuple[dict[str, Any], str]:
        batch = Batch.of(self.play.name, trials=self.trials, seed=self.seed, vision=self.vision, overrides=overrides)
        callback = None if on_record is None else (lambda _i, rec: on_record(rec))
        records = pool.run([batch], on_record=callback, should_stop=should_stop)[0]
        hashes = {r.params_hash for r in records}
        return summarize(records), (hashes.pop() if len(hashes) == 1 else params_hash(overrides))

    def run(
        self,
        pool: TrialPool,
        *,
        on_candidate: Callable[[Candidate, TuneResult], None] | None = None,
        on_record: Callable[[TrialRecord], None] | None = None,
        should_stop: Callable[[], bool] | None = None,
    ) -> TuneResult:
        """Score the current values, then ask Optuna for candidates until the study has ``budget``.

        ``on_candidate(candidate, result_so_far)`` is called after each candidate (the current
        values first). Ctrl-C (KeyboardInterrupt) or ``should_stop`` end the tune early with
        ``result.stopped`` set (``result.interrupted`` for Ctrl-C): the running candidate is marked
        failed in the study, every finished one is already stored.
        """
        study = self._study()
        result = TuneResult(
            self.play.name,
            self.params,
            self.trials,
            self.seed,
            self.vision,
            self.sampler_kind,
            self.budget,
            self.study_name,
            self.storage_url,
            self.base,
            current=Candidate(-1, dict(self.current_values), {}, -math.inf, "", current=True),
            pool=pool.description,
        )
        try:
            self._search(pool, study, result, on_candidate=on_candidate, on_record=on_record, should_stop=should_stop)
        except KeyboardInterrupt:
            result.stopped = result.interrupted = True
        except BatchStopped:
            result.stopped = True
        return result

    def _search(
        self,
        pool: TrialPool,
        study: Any,
        result: TuneResult,
        *,
        on_candidate: Callable[[Candidate, TuneResult], None] | None,
        on_record: Callable[[TrialRecord], None] | None,
        should_stop: Callable[[], bool] | None,
    ) -> None:
        from optuna.trial import TrialState

        distributions = {p.key: p.distribution() for p in self.params}
        stats, phash = self._evaluate(pool, self.base, should_stop, on_record)
        result.current = Candidate(
            -1, dict(self.current_values), stats, score_of(stats, self.play.timeout_s), phash, current=True
        )
        if on_candidate is not None:
            on_candidate(result.current, result)
        stored_trials = study.get_trials(deepcopy=False)
        for t in stored_trials:
            info = t.user_attrs.get("workbench")
            if t.state is TrialState.COMPLETE and info is not None and not info.get("current"):
                result.candidates.append(self._candidate_of(t))
        if not stored_trials and all(p.contains(self.current_values[p.key]) for p in self.params):
            # The sampler learns from the current values too (not counted in the budget).
            import optuna

            study.add_trial(
                optuna.trial.create_trial(
                    params=dict(self.current_values),
                    distributions=distributions,
                    value=result.current.score,
                    user_attrs={
                        "workbench": {
                            **stats,
                            "values": dict(self.current_values),
                            "params_hash": phash,
                            "current": True,
                        },
                        "success_rate": stats["success_rate"],
                        "median_time_s": stats["median_time_s"],
                    },
                )
            )
        if result.candidates:
            result.notes.append(f"resumed study {self.study_name!r}: {len(result.candidates)} candidates were stored")
            stored = study.user_attrs.get("workbench_snapshot")
            if stored is not None and stored != pool.snapshot.digest:
                result.notes.append(
                    "the workspace's files changed since those candidates were scored: rerun them to compare"
                )
        study.set_user_attr("workbench_snapshot", pool.snapshot.digest)
        while len(result.candidates) < self.budget:
            if should_stop is not None and should_stop():
                result.stopped = True
                break
            trial = study.ask(distributions)
            values = {p.key: p.plain(trial.params[p.key]) for p in self.params}
            overrides = {k: dict(v) for k, v in self.base.items()}
            for p in self.params:
                overrides.setdefault(p.skill, {})[p.spec.name] = values[p.key]
            try:
                stats, phash = self._evaluate(pool, overrides, should_stop, on_record)
            except BaseException:
                study.tell(trial, state=TrialState.FAIL)  # not left RUNNING in the storage
                raise
            score = score_of(stats, self.play.timeout_s)
            # One attribute holds it all (each is a database write); two more for the dashboard's columns.
            trial.set_user_attr("workbench", {**stats, "values": values, "params_hash": phash})
            trial.set_user_attr("success_rate", stats["success_rate"])
            trial.set_user_attr("median_time_s", stats["median_time_s"])
            frozen = study.tell(trial, score)
            candidate = self._candidate_of(frozen)
            result.candidates.append(candidate)
            if on_candidate is not None:
                on_candidate(candidate, result)

    def _candidate_of(self, t: Any) -> Candidate:
        info = dict(t.user_attrs["workbench"])
        values = info.pop("values")
        phash = info.pop("params_hash", "")
        info.pop("current", None)
        return Candidate(t.number, dict(values), info, float(t.value), phash)


# ----- applying the best values ------------------------------------------------------------


def apply_values(workspace: Workspace, values: Mapping[str, int | float]) -> list[Path]:
    """Write ``SKILL.PARAM -> value`` into the skills' params files; the files written.

    The edit is the Params panel's (:class:`~workbench.config.editor.ParamsEditor`): each file
    keeps its comments, key order and mode, the result is validated against the skill's Params,
    and it is replaced atomically (a watcher or a running session never sees half a file).
    Nothing is written unless every file validates.
    """
    by_skill: dict[str, dict[str, Any]] = {}
    for key, value in values.items():
        skill, _, name = key.partition(".")
        by_skill.setdefault(skill, {})[name] = value
    catalog = workspace.skills()
    schemas: dict[str, type] = {}
    for skill in by_skill:
        cls = catalog.classes.get(skill)
        if cls is None or cls.Params is None:
            raise TuneError(f"no skill {skill!r} with params in {workspace.skills_dir}")
        schemas[skill] = cls.Params
    editor = ParamsEditor(workspace.params_dir, schemas)
    edits = []
    for skill, vals in by_skill.items():
        path = editor.path(skill)
        if editor.known(skill) is None:
            raise TuneError(f"cannot apply to {path}: the file is missing or unreadable")
        try:
            edit = editor.prepare(skill, vals)
        except (ValueError, YamlEditError, EditConflict) as exc:
            raise TuneError(f"cannot apply to {path}: {exc}") from None
        if edit.problems:
            raise TuneError(f"cannot apply to {path}: {ParamsError(list(edit.problems))}")
        edits.append(edit)
    for edit in edits:
        editor.commit(edit)
    return [edit.path for edit in edits]


def play_overrides(play: Play, params: Sequence[TunedParam]) -> list[str]:
    """Tuned params that the play file itself sets (a params file change will not show there)."""
    return [p.key for p in params if p.spec.name in play.params.get(p.skill, {})]


# ----- the report --------------------------------------------------------------------------


def tune_report_html(result: TuneResult) -> str:
    e = html.escape
    names = short_names([p.key for p in result.params])
    cands = result.candidates
    xs = [float(i + 1) for i in range(len(cands))]  # candidate 1, 2, ... (Optuna's numbers count the current)
    ordinal = {id(c): i + 1 for i, c in enumerate(cands)}
    best_rate: list[float | None] = []  # the success rate of the best candidate so far: a staircase
    top = result.current
    for c in cands:
        if c.score > top.score:
            top = c
        best_rate.append(top.stats["success_rate"])
    rate = Series(
        "success rate (95% Wilson)",
        xs,
        [c.stats["success_rate"] for c in cands],
        [c.stats["success_ci"][0] for c in cands],
        [c.stats["success_ci"][1] for c in cands],
        line=False,
        error_bars=True,
    )
    best_line = Series("best so far", xs, best_rate, color=PALETTE[2], points=False, step=True)
    current_rate = result.current.stats.get("success_rate")
    current_line = (
        [Series("current values", [xs[0], xs[-1]], [current_rate, current_rate], color="#888", points=False)]
        if cands and current_rate is not None
        else []
    )
    time = Series(
        "median time (95% band)",
        xs,
        [c.stats["median_time_s"] for c in cands],
        [c.stats["median_time_ci"][0] if c.stats["median_time_ci"] else None for c in cands],
        [c.stats["median_time_ci"][1] if c.stats["median_time_ci"] else None for c in cands],
        color=PALETTE[1],
        line=False,
        error_bars=True,
    )
    plots = [
        svg_plot(
            [rate, best_line, *current_line],
            title="score per candidate",
            x_label="candidate",
            y_label="success rate",
            y_range=(0.0, 1.0),
            y_format="{:.0%}",
        ),
        svg_plot([time], title="median time per candidate", x_label="candidate", y_label="median time (s)"),
    ]
    best = result.best
    for p in result.params:
        pts = Series(
            "candidates",
            [float(c.values[p.key]) for c in cands],
            [c.stats["success_rate"] for c in cands],
            line=False,
        )
        vlines = [(float(result.current.values[p.key]), "current value", "#888")]
        vlines.append((float(best.values[p.key]), "best", PALETTE[2]))
        unit = f" ({p.spec.unit})" if p.spec.unit else ""
        plots.append(
            svg_plot(
                [pts],
                title=f"success rate vs {p.spec.name}",
                x_label=p.key + unit,
                y_label="success rate",
                y_range=(0.0, 1.0),
                y_format="{:.0%}",
                vlines=vlines,
            )
        )
    head = "".join(f"<th>{e(names[p.key])}</th>" for p in result.params)
    rows = []
    for c in sorted([result.current, *cands], key=lambda c: (-c.score, 0 if c.current else 1, c.number)):
        s = c.stats
        lo, hi = s["success_ci"]
        median = f"{s['median_time_s']:.3f}" if s["median_time_s"] is not None else "-"
        cls = ' class="best"' if c is best else ' class="current"' if c.current else ""
        label = "current" if c.current else str(ordinal[id(c)])
        vals = "".join(f"<td>{_fmt(c.values[p.key])}</td>" for p in result.params)
        rows.append(
            f"<tr{cls}><td>{label}</td>{vals}<td>{s['successes']}/{s['trials']}</td>"
            f"<td>{100 * s['success_rate']:.0f}%</td><td>{100 * lo:.0f}-{100 * hi:.0f}%</td><td>{median}</td>"
            f"<td>{c.score:.4f}</td><td><code>{c.params_hash}</code></td></tr>"
        )
    cur = result.current.stats
    bs = best.stats
    verdict = "The best values beat the current ones." if result.improved else "Nothing found beats the current values."
    body = (
        f"<h1>Tune of {e(result.play)}</h1>"
        f"<p>{len(cands)} of {result.budget} candidates, each on seeds {result.seed}&ndash;"
        f"{result.seed + result.trials - 1} (the same seeds for every candidate), {e(result.vision.value)} vision, "
        f"{e(result.sampler.value.upper())} sampler, {e(result.pool)}. Study <code>{e(result.study_name)}</code>"
        + (f" in <code>{e(result.storage)}</code>" if result.storage else " (in memory)")
        + (" &mdash; <b>stopped before the budget</b>" if result.stopped else "")
        + ".</p>"
        + f"<p><b>Best</b>: {e(', '.join(f'{k} = {_fmt(v)}' for k, v in best.values.items()))}: "
        f"{bs['successes']}/{bs['trials']} ({100 * bs['success_rate']:.0f}%), median "
        f"{bs['median_time_s'] if bs['median_time_s'] is not None else '-'} s.<br>"
        f"<b>Current</b>: {e(', '.join(f'{k} = {_fmt(v)}' for k, v in result.current.values.items()))}: "
        f"{cur['successes']}/{cur['trials']} ({100 * cur['success_rate']:.0f}%), median "
        f"{cur['median_time_s'] if cur['median_time_s'] is not None else '-'} s. {verdict}<br>"
        f"Reproduce: <code>{e(result.reproduce(best))}</code></p>"
        + "".join(f'<p class="note">{e(n)}</p>' for n in result.notes)
        + '<div class="plots">'
        + "".join(plots)
        + "</div><h2>Every candidate, best first</h2><table><tr><th>#</th>"
        + head
        + "<th>successes</th><th>rate</th><th>95% CI</th><th>median s</th><th>score</th><th>params hash</th></tr>"
        + "".join(rows)
        + "</table>"
        + '<p class="note">Score = success rate, ties broken by the shorter median time '
        "(success rate &minus; median/timeout/(2N)). Bars are 95% Wilson intervals.</p>"
    )
    return html_page(f"tune {result.play}", body)


def write_tune_report(result: TuneResult, path: Path) -> None:
    atomic_write_text(path, tune_report_html(result))
