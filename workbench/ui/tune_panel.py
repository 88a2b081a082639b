"""The Tune tab: search a play's params with :mod:`workbench.trials.tune` in a background thread.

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
from workbench.ui.panels import problem_line
from workbench.workspace import Workspace

__all__ = ["TunePanel"]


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
        gui.add_markdown("Tune the **current play** (Run tab): params as `skill.param, skill.param`, "
                         "each with a declared min and max.")
        self.params = gui.add_text("Params to tune", initial_value="")
        self.budget = gui.add_number("Budget (candidates)", initial_value=20, min=1, max=1000, step=1)
        self.trials = gui.add_number("Trials per candidate", initial_value=10, min=1, max=1000, step=1)
        self.sampler = gui.add_dropdown("Sampler", options=[s.value for s in Sampler], initial_value=Sampler.TPE.value)
        self.buttons = gui.add_button_group("Tune", options=["Start tune", "Stop tune"])
        self.progress = gui.add_progress_bar(0.0, animated=False)
        self.status = gui.add_markdown("_not started_")
        self.plot = gui.add_uplot(
            (np.array([0.0, 1.0]), np.array([math.nan, math.nan])),
            (viser.uplot.Series(label="candidate"),
             viser.uplot.Series(label="score", stroke="#1f77b4", width=2)),
            scales={"x": viser.uplot.Scale(time=False)},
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
        args = (str(self.params.value), int(self.budget.value), int(self.trials.value), str(self.sampler.value),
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

        def on_candidate(candidate: Any, so_far: Any) -> None:
            if not candidate.current and math.isfinite(candidate.score):
                self.scores.append(candidate.score)
            elif not candidate.current:
                self.scores.append(math.nan)
            done = len(so_far.candidates)
            self.progress.value = min(100.0, 100.0 * done / max(budget, 1))
            best = so_far.best
            rate = candidate.stats.get("success_rate")
            self.status.content = (
                f"**{done}/{budget}** candidates · last: score {candidate.score:.3f}"
                + (f", success {rate:.0%}" if isinstance(rate, (int, float)) else "")
                + f"\n\nbest: score {best.score:.3f} · "
                + ", ".join(f"`{k}` = {v:g}" for k, v in best.values.items())
                + (" (the current values)" if best.current else "")
            )
            if self.scores:
                x = np.arange(1, len(self.scores) + 1, dtype=np.float64)
                self.plot.data = (x, np.array(self.scores, dtype=np.float64))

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
