"""The Tune tab: search a play's params with :mod:`workbench.trials.tune` in a background thread.

The params offered are the current play's skills' bounded numbers, a checkbox each (its name,
doc and bounds above it, as in the Params tab), rebuilt when the play changes. The score is
explained in one line beside the numbers it came from, and the score plot's axis is fitted to
the scores seen.

The tune runs on its own thread (with a :class:`TrialPool` of all cores but one); its
callbacks only write widgets (progress, the score plot, the best so far). ``Apply best``
writes the best values into the params files (only when they beat the current ones); the
watcher then hot-reloads them into the live session.
"""

from __future__ import annotations

import math
import threading
import traceback
from collections.abc import Callable
from typing import Any

import numpy as np
import viser

from workbench.config.params import ParamsError
from workbench.runtime.vision import VisionPreset
from workbench.ui.panels import param_caption, problem_line
from workbench.workspace import Workspace

__all__ = ["SCORE_WORDS", "TunePanel", "score_line", "score_scales", "tunable_params"]

SCORE_WORDS = ("<small>**score** = success rate − (median time to success ÷ timeout) ÷ (2 × trials): "
               "more successes always win; among equal rates, the faster one does.</small>")


def score_line(stats: dict[str, Any], score: float, timeout_s: float) -> str:
    """One candidate's score with the numbers it came from, e.g. ``9/10 succeeded (90%), median 2.31 s
    of 8 s → score 0.900 − 0.014 = 0.886``."""
    n = int(stats.get("trials") or 0)
    rate = stats.get("success_rate")
    if not n or not isinstance(rate, int | float):
        return f"score {score:.3f}"
    median = stats.get("median_time_s")
    time_part = f", median {median:.2f} s of {timeout_s:g} s" if isinstance(median, int | float) else ", none succeeded"
    successes = stats.get("successes", round(rate * n))
    return (f"{successes}/{n} succeeded ({rate:.0%}){time_part} → score {rate:.3f} − {rate - score:.3f} "
            f"= {score:.3f}")


def score_scales(scores: list[float]) -> dict[str, Any]:
    """The plot's scales: x by candidate number, y fitted to the scores seen (a little margin, never
    a fixed 0-1.5)."""
    seen = [v for v in scores if math.isfinite(v)]
    if not seen:
        lo, hi = 0.0, 1.0
    else:
        lo, hi = min(seen), max(seen)
        pad = max((hi - lo) * 0.1, 0.02)
        lo, hi = lo - pad, hi + pad
    return {"x": viser.uplot.Scale(time=False), "y": viser.uplot.Scale(auto=False, range=(lo, hi))}


def tunable_params(ws: Workspace, play_name: str) -> list[tuple[str, Any]]:
    """(skill, spec) of every bounded number of the play's skills (the one under test first, then
    the robots' own, in play order): what Tune can search."""
    from workbench.config.params import param_specs
    from workbench.plays.play import load_play

    catalog = ws.skills()
    play = load_play(ws.play_file(play_name), skill_names=set(catalog.classes))
    names: list[str] = []
    for name in (play.skill, *(r.skill for r in play.ours if r.skill)):
        if name and name not in names:
            names.append(name)
    out = []
    for name in names:
        cls = catalog.classes.get(name)
        for spec in param_specs(cls.Params) if cls is not None and cls.Params is not None else ():
            if spec.type in (int, float) and spec.min is not None and spec.max is not None and spec.min < spec.max:
                out.append((name, spec))
    return out


class TunePanel:
    """Params to tune, budget, trials; Start / Stop; progress, score per candidate; Apply best."""

    def __init__(
        self,
        server: viser.ViserServer,
        ws: Workspace,
        *,
        play: Callable[[], str],
        vision: Callable[[], VisionPreset],
        notify: Callable[..., None],
    ) -> None:
        from workbench.trials.tune import Sampler

        gui = server.gui
        self.ws = ws
        self._play = play
        self._vision = vision
        self._notify = notify
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.result: Any = None
        self.scores: list[float] = []
        self.server = server
        gui.add_markdown("Tune the **current play** (Run tab): tick the params to search, each within its "
                         "declared bounds.")
        self._picks_box = gui.add_folder("Params to tune")
        self.picks: dict[str, Any] = {}  # "skill.param" -> its checkbox
        self._picks_play: tuple[str, ...] | None = None  # the params the checkboxes were built for
        self._pick_captions: list[Any] = []
        gui.add_markdown(SCORE_WORDS)
        self.budget = gui.add_number("Budget (candidates)", initial_value=20, min=1, max=1000, step=1)
        self.trials = gui.add_number("Trials per candidate", initial_value=10, min=1, max=1000, step=1)
        self.sampler = gui.add_dropdown("Sampler", options=[s.value for s in Sampler], initial_value=Sampler.TPE.value)
        self.buttons = gui.add_button_group("Tune", options=["Start tune", "Stop tune"])
        self.progress = gui.add_progress_bar(0.0, animated=False)
        self.status = gui.add_markdown("_not started_")
        self.plot = gui.add_uplot(
            (np.array([0.0, 1.0]), np.array([math.nan, math.nan]), np.array([math.nan, math.nan])),
            (viser.uplot.Series(label="candidate"),
             viser.uplot.Series(label="score", stroke="#1f77b4", width=2, points={"show": True, "size": 6}),
             viser.uplot.Series(label="best so far", stroke="#2ca02c", width=1)),
            scales=score_scales([]),
            aspect=1.6,
        )
        self.apply_btn = gui.add_button("Apply best", disabled=True)

        @self.buttons.on_click
        def _(event: viser.GuiEvent) -> None:
            if event.target.value == "Start tune":
                self.start(event.client)
            else:
                self._stop.set()

        @self.apply_btn.on_click
        def _(event: viser.GuiEvent) -> None:
            self.apply_best(event.client)

    def show_play(self, play_name: str) -> None:
        """Offer the params of ``play_name``'s skills (rebuilt only when its skills changed); ticks kept by name."""
        try:
            offered = tunable_params(self.ws, play_name)
        except Exception as exc:  # a play that does not load: say so, offer nothing
            offered, why = [], f"{type(exc).__name__}: {exc}"
        else:
            why = ""
        keys = tuple(f"{skill}.{spec.name}" for skill, spec in offered)
        if keys == self._picks_play:
            return
        self._picks_play = keys
        ticked = {k for k, box in self.picks.items() if box.value}
        for box in self.picks.values():
            box.remove()
        for node in self._pick_captions:
            node.remove()
        self.picks, self._pick_captions = {}, []
        gui = self.server.gui
        with self._picks_box:
            if not offered:
                self._pick_captions.append(gui.add_markdown(f"_{play_name}: no bounded params to tune_ {why}"))
            for (skill, spec), key in zip(offered, keys, strict=True):
                self._pick_captions.append(gui.add_markdown(f"`{skill}`.{param_caption(spec)}"))
                self.picks[key] = gui.add_checkbox("tune", initial_value=key in ticked, hint=f"search {key}")

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def start(self, client: Any = None) -> bool:
        """Start a tune in the background (False, with a notification, if one runs already)."""
        if self.running:
            self._notify("A tune is running", "stop it first", client=client)
            return False
        self._stop.clear()
        self.result = None
        self.scores = []
        self.apply_btn.disabled = True
        self.progress.value = 0.0
        self.status.content = "_checking the params..._"
        picked = ",".join(key for key, box in self.picks.items() if box.value)
        args = (picked, int(self.budget.value), int(self.trials.value), str(self.sampler.value),
                self._play(), self._vision(), client)
        self._thread = threading.Thread(target=self._run, args=args, name="workbench-tune", daemon=True)
        self._thread.start()
        return True

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=30)

    def _run(self, params: str, budget: int, trials: int, sampler: str, play_name: str, vision: VisionPreset,
             client: Any) -> None:
        from workbench.plays.play import load_play
        from workbench.trials.batch import TrialPool, default_workers
        from workbench.trials.tune import Sampler, TuneError, Tuner, parse_tuned_params

        try:
            if not params:
                raise TuneError("tick at least one param to tune (under Params to tune)")
            tuned = parse_tuned_params(self.ws, [params])
            play = load_play(self.ws.play_file(play_name), skill_names=set(self.ws.skills().classes))
            tuner = Tuner(self.ws, play, tuned, budget=budget, trials=trials, seed=0, vision=vision,
                          sampler=Sampler(sampler), storage=None)
        except TuneError as exc:
            self._fail("Cannot tune", str(exc), client)
            return
        except ParamsError as exc:
            self._fail("Cannot tune", "\n".join(problem_line(p) for p in exc.problems), client)
            return
        except Exception as exc:  # a missing play file, ...
            self._fail("Cannot tune", f"{type(exc).__name__}: {exc}", client)
            return

        timeout_s = play.timeout_s

        def on_candidate(candidate: Any, so_far: Any) -> None:
            if not candidate.current and math.isfinite(candidate.score):
                self.scores.append(candidate.score)
            elif not candidate.current:
                self.scores.append(math.nan)
            done = len(so_far.candidates)
            self.progress.value = min(100.0, 100.0 * done / max(budget, 1))
            best, current = so_far.best, so_far.current
            label = "current values" if candidate.current else f"candidate {done}"
            lines = [f"**{done}/{budget}** candidates",
                     f"{label}: {score_line(candidate.stats, candidate.score, timeout_s)}"]
            if current is not None and current.stats and not candidate.current:
                lines.append(f"current values: {score_line(current.stats, current.score, timeout_s)}")
            lines.append(f"**best**: {score_line(best.stats, best.score, timeout_s)} · "
                         + ", ".join(f"`{k}` = {v:g}" for k, v in best.values.items())
                         + (" (the current values)" if best.current else ""))
            self.status.content = "\n\n".join(lines)
            if self.scores:
                x = np.arange(1, len(self.scores) + 1, dtype=np.float64)
                ys = np.array(self.scores, dtype=np.float64)
                best_so_far = np.fmax.accumulate(np.where(np.isfinite(ys), ys, -np.inf))
                best_so_far[~np.isfinite(best_so_far)] = np.nan
                self.plot.scales = score_scales(self.scores)
                self.plot.data = (x, ys, best_so_far)

        try:
            with TrialPool(self.ws, workers=max(1, default_workers() - 1)) as pool:
                result = tuner.run(pool, on_candidate=on_candidate, should_stop=self._stop.is_set)
        except Exception as exc:
            traceback.print_exc()
            self._fail("The tune failed", f"{type(exc).__name__}: {exc}", client)
            return
        self.result = result
        self.progress.value = 100.0
        what = "stopped" if result.stopped else "done"
        if result.improved:
            self.apply_btn.disabled = False
            self._notify(f"Tune {what}", f"best score {result.best.score:.3f} beats the current "
                         f"{result.current.score:.3f}: Apply best writes it", kind="ok", client=client)
        else:
            self._notify(f"Tune {what}", "no candidate beat the current values", client=client)

    def _fail(self, title: str, body: str, client: Any) -> None:
        self.status.content = f"**{title}**: {body}"
        self._notify(title, body, kind="error", client=client)

    def apply_best(self, client: Any = None) -> list[Any]:
        """Write the best values into the params files (only if they improved); the files written."""
        from workbench.trials.tune import TuneError, apply_values

        result = self.result
        if result is None or not result.improved:
            self._notify("Nothing to apply", "no tune found values better than the current ones", client=client)
            return []
        try:
            written = apply_values(self.ws, result.best.values)
        except TuneError as exc:
            self._notify("Cannot apply", str(exc), kind="error", client=client)
            return []
        self.apply_btn.disabled = True
        self._notify("Applied the best values", ", ".join(p.name for p in written), kind="ok", client=client)
        return written
