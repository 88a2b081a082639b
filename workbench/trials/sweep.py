"""Parameter sweeps: a grid of param values, every cell scored on the same trial seeds.

``workbench sweep PLAY --param SKILL.PARAM=LO:HI:STEPS [--param ...] --trials N`` runs the
play N times (seeds SEED..SEED+N-1, the same for every cell: common random numbers, so two
cells differ by their params, not by their luck) for every combination of the parameters'
values, and names the best cell: the highest success rate, ties broken by the shorter median
time. It also runs the current file values once, to compare. ``--report FILE.html`` writes a
self-contained HTML page (inline SVG, no scripts) with, for each parameter, success rate and
median time against the parameter with 95% confidence bands, and the table of every cell.
"""

from __future__ import annotations

import datetime
import html
import itertools
import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from workbench.config.params import ParamSpec, atomic_write_text, param_specs
from workbench.plays.play import Play
from workbench.runtime.vision import VisionPreset
from workbench.trials.batch import (
    Batch,
    TrialPool,
    TrialRecord,
    reproduce_command,
    summarize,
)
from workbench.workspace import Workspace

__all__ = [
    "Cell",
    "ParamRange",
    "SweepError",
    "SweepResult",
    "check_ranges",
    "format_sweep",
    "numeric_spec",
    "parse_param_range",
    "rank_key",
    "run_sweep",
    "write_sweep_report",
]


class SweepError(Exception):
    """Bad sweep input, said in one line (the command line exits 2)."""


# ----- what to sweep -----------------------------------------------------------------------


def numeric_spec(workspace: Workspace, key: str, *, what: str) -> tuple[str, ParamSpec]:
    """The skill and spec of ``SKILL.PARAM``; SweepError unless it exists and is a number."""
    match = re.fullmatch(r"([A-Za-z_]\w*)\.([A-Za-z_]\w*)", key)
    if not match:
        raise SweepError(f"bad {what} {key!r}: expected SKILL.PARAM")
    skill, name = match.groups()
    catalog = workspace.skills()
    cls = catalog.classes.get(skill)
    if cls is None:
        raise SweepError(f"bad {what} {key!r}: no skill {skill!r} (skills: {', '.join(catalog.classes)})")
    specs = {s.name: s for s in param_specs(cls.Params)} if cls.Params else {}
    if name not in specs:
        raise SweepError(f"bad {what} {key!r}: {skill} has no param {name!r} (params: {', '.join(specs)})")
    spec = specs[name]
    if spec.type not in (int, float):
        kind = getattr(spec.type, "__name__", str(spec.type))
        raise SweepError(f"bad {what} {key!r}: it is not numeric ({kind}); only int and float params can be searched")
    return skill, spec


@dataclass(frozen=True, slots=True)
class ParamRange:
    """One swept parameter and its grid values."""

    skill: str
    spec: ParamSpec
    values: tuple[float, ...]

    @property
    def key(self) -> str:
        return f"{self.skill}.{self.spec.name}"


def parse_param_range(workspace: Workspace, item: str) -> ParamRange:
    """``SKILL.PARAM=LO:HI:STEPS`` as a range of STEPS values from LO to HI (both included)."""
    if "=" not in item:
        raise SweepError(f"bad --param {item!r}: expected SKILL.PARAM=LO:HI:STEPS")
    key, _, grid = item.partition("=")
    skill, spec = numeric_spec(workspace, key, what="--param")
    parts = grid.split(":")
    if len(parts) != 3:
        raise SweepError(f"bad --param {item!r}: expected SKILL.PARAM=LO:HI:STEPS, e.g. {key}=0.1:0.5:5")
    try:
        lo, hi = (float(yaml.safe_load(p)) for p in parts[:2])
        steps = int(parts[2])
    except (TypeError, ValueError, yaml.YAMLError):
        raise SweepError(f"bad --param {item!r}: LO and HI must be numbers and STEPS an integer") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo >= hi:
        raise SweepError(f"bad --param {item!r}: {parts[0]}:{parts[1]} is not a range (LO must be below HI)")
    if steps < 2:
        raise SweepError(f"bad --param {item!r}: STEPS must be at least 2 (one value is a --set)")
    if (spec.min is not None and lo < spec.min) or (spec.max is not None and hi > spec.max):
        raise SweepError(f"bad --param {item!r}: {lo:g}:{hi:g} leaves {key}'s declared bounds [{spec.min}, {spec.max}]")
    raw = [lo + (hi - lo) * i / (steps - 1) for i in range(steps)]
    if spec.type is int:
        values: list[float] = sorted({round(v) for v in raw})
        if len(values) < 2:
            raise SweepError(f"bad --param {item!r}: {key} is an integer and {lo:g}:{hi:g} holds only one")
    else:
        values = [float(f"{v:.12g}") for v in raw]  # 0.1 + 0.2 shows as 0.3
    return ParamRange(skill, spec, tuple(values))


# ----- running -----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Cell:
    """One grid point: its values by ``SKILL.PARAM`` and its trials."""

    values: dict[str, float]
    records: tuple[TrialRecord, ...]

    def stats(self) -> dict[str, Any]:
        return summarize(self.records)

    def to_json(self) -> dict[str, Any]:
        hashes = sorted({r.params_hash for r in self.records})
        return {"values": self.values, **self.stats(), "params_hash": hashes[0] if len(hashes) == 1 else hashes}


def rank_key(stats: Mapping[str, Any]) -> tuple[float, float]:
    """Sort key, best first: higher success rate, then shorter median time (none: last)."""
    median = stats["median_time_s"]
    return (-stats["success_rate"], median if median is not None else math.inf)


@dataclass(slots=True)
class SweepResult:
    play: str
    seed: int
    trials: int
    vision: VisionPreset
    ranges: list[ParamRange]
    base: dict[str, dict[str, Any]]  # --set overrides under every cell
    cells: list[Cell]
    current: Cell  # the file's values (and --set), for comparison
    current_values: dict[str, Any] = field(default_factory=dict)  # swept keys' values in the file
    pool: str = ""

    @property
    def best_index(self) -> int:
        return min(range(len(self.cells)), key=lambda i: (rank_key(self.cells[i].stats()), i))

    @property
    def best(self) -> Cell:
        return self.cells[self.best_index]

    def overrides_of(self, cell: Cell) -> dict[str, dict[str, Any]]:
        out = {k: dict(v) for k, v in self.base.items()}
        for r in self.ranges:
            out.setdefault(r.skill, {})[r.spec.name] = cell.values[r.key]
        return out

    def reproduce(self, cell: Cell) -> str:
        return reproduce_command(
            self.play, seed=self.seed, trials=self.trials, vision=self.vision, overrides=self.overrides_of(cell)
        )

    def to_json(self) -> dict[str, Any]:
        best = self.best
        return {
            "play": self.play,
            "seed": self.seed,
            "trials": self.trials,
            "vision": self.vision.value,
            "params": [
                {"name": r.key, "values": list(r.values), "current": self.current_values[r.key]} for r in self.ranges
            ],
            "set": self.base,
            "cells": [c.to_json() for c in self.cells],
            "best": {"index": self.best_index, **best.to_json(), "reproduce": self.reproduce(best)},
            "current": {**self.current.to_json()},
        }


def check_ranges(ranges: Sequence[ParamRange], base: Mapping[str, Mapping[str, Any]] | None = None) -> int:
    """SweepError unless the ranges make a grid (at least one, no param twice, none also --set); its size."""
    if not ranges:
        raise SweepError("give at least one --param SKILL.PARAM=LO:HI:STEPS")
    keys = [r.key for r in ranges]
    if len(set(keys)) != len(keys):
        raise SweepError(f"--param names a param twice: {', '.join(sorted({k for k in keys if keys.count(k) > 1}))}")
    for r in ranges:
        if r.spec.name in (base or {}).get(r.skill, {}):
            raise SweepError(f"{r.key} is both swept (--param) and fixed (--set)")
    return math.prod(len(r.values) for r in ranges)


def run_sweep(
    workspace: Workspace,
    play: Play,
    ranges: Sequence[ParamRange],
    *,
    trials: int,
    seed: int = 0,
    vision: VisionPreset = VisionPreset.PERFECT,
    base: Mapping[str, Mapping[str, Any]] | None = None,
    pool: TrialPool,
    on_record: Callable[[TrialRecord], None] | None = None,
) -> SweepResult:
    """Every cell of the grid (and the current values) on seeds ``seed .. seed + trials - 1``."""
    check_ranges(ranges, base)
    keys = [r.key for r in ranges]
    base_plain = {k: dict(v) for k, v in (base or {}).items()}
    grid = [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*(r.values for r in ranges))]
    batches = []
    for values in grid:
        overrides = {k: dict(v) for k, v in base_plain.items()}
        for r in ranges:
            overrides.setdefault(r.skill, {})[r.spec.name] = values[r.key]
        batches.append(Batch.of(play.name, trials=trials, seed=seed, vision=vision, overrides=overrides))
    batches.append(Batch.of(play.name, trials=trials, seed=seed, vision=vision, overrides=base_plain))
    callback = None if on_record is None else (lambda _i, rec: on_record(rec))
    results = pool.run(batches, on_record=callback)
    cells = [Cell(values, tuple(recs)) for values, recs in zip(grid, results[:-1], strict=True)]
    current = Cell({}, tuple(results[-1]))
    in_use = current.records[0].params if current.records else {}
    current_values = {r.key: in_use.get(r.skill, {}).get(r.spec.name) for r in ranges}
    current = Cell(current_values, current.records)
    return SweepResult(
        play.name, seed, trials, vision, list(ranges), base_plain, cells, current, current_values, pool.description
    )


# ----- text --------------------------------------------------------------------------------


def _fmt_value(v: Any) -> str:
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def _fmt_rate(stats: Mapping[str, Any]) -> str:
    lo, hi = stats["success_ci"]
    return (
        f"{stats['successes']}/{stats['trials']} {100 * stats['success_rate']:3.0f}%  [{100 * lo:.0f}-{100 * hi:.0f}%]"
    )


def _fmt_time(stats: Mapping[str, Any]) -> str:
    return f"{stats['median_time_s']:.2f} s" if stats["median_time_s"] is not None else "-"


def short_names(keys: Sequence[str]) -> dict[str, str]:
    """``SKILL.PARAM`` -> PARAM where that is unambiguous."""
    names = [k.split(".", 1)[1] for k in keys]
    return {k: (n if names.count(n) == 1 else k) for k, n in zip(keys, names, strict=True)}


def format_sweep(result: SweepResult) -> str:
    keys = [r.key for r in result.ranges]
    names = short_names(keys)
    widths = [max(len(names[k]), 8) for k in keys]
    best_i = result.best_index
    lines = [
        f"sweep {result.play}: {len(result.cells)} cells x {result.trials} trials "
        f"(seeds {result.seed}-{result.seed + result.trials - 1}), {result.vision.value} vision, {result.pool}",
        "   "
        + "  ".join(names[k].ljust(w) for k, w in zip(keys, widths, strict=True))
        + "  success [95% CI]          median time",
    ]
    for i, cell in enumerate(result.cells):
        s = cell.stats()
        mark = " * " if i == best_i else "   "
        vals = "  ".join(_fmt_value(cell.values[k]).ljust(w) for k, w in zip(keys, widths, strict=True))
        lines.append(f"{mark}{vals}  {_fmt_rate(s):26s} {_fmt_time(s)}")
    best, cur = result.best.stats(), result.current.stats()
    setting = " ".join(f"{k}={_fmt_value(v)}" for k, v in result.best.values.items())
    current = " ".join(f"{k}={_fmt_value(v)}" for k, v in result.current_values.items())
    lines += [
        f"best: {setting}: {_fmt_rate(best)}, median {_fmt_time(best)}",
        f"current ({current}): {_fmt_rate(cur)}, median {_fmt_time(cur)}",
        f"reproduce: {result.reproduce(result.best)}",
    ]
    return "\n".join(lines)


# ----- the HTML report ---------------------------------------------------------------------

PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e")


@dataclass(slots=True)
class Series:
    """One thing drawn on a plot: points joined by a line (or not), with an optional band."""

    label: str
    xs: list[float]
    ys: list[float | None]
    lo: list[float | None] | None = None
    hi: list[float | None] | None = None
    color: str = PALETTE[0]
    line: bool = True
    points: bool = True
    step: bool = False  # a staircase (best so far)
    error_bars: bool = False  # the band drawn as a bar at each point instead of a filled area


def _ticks(lo: float, hi: float, n: int = 5) -> list[float]:
    if hi <= lo:
        return [lo]
    raw = (hi - lo) / n
    mag = 10 ** math.floor(math.log10(raw))
    step = min((m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw), default=raw)
    first = math.ceil(lo / step - 1e-9) * step
    out, t = [], first
    while t <= hi + step * 1e-9:
        out.append(round(t, 12))
        t += step
    return out


def svg_plot(
    series: Sequence[Series],
    *,
    title: str,
    x_label: str,
    y_label: str,
    y_range: tuple[float, float] | None = None,
    y_format: str = "{:g}",
    vlines: Sequence[tuple[float, str, str]] = (),  # (x, label, color)
    width: int = 500,
    height: int = 280,
) -> str:
    """A small self-contained SVG line/scatter plot with confidence bands."""
    left, right, top, bottom = 56, 12, 44, 40
    pw, ph = width - left - right, height - top - bottom
    xs = [x for s in series for x in s.xs] + [v[0] for v in vlines]
    ys = [y for s in series for y in (s.ys + (s.lo or []) + (s.hi or [])) if y is not None]
    if not xs:
        xs = [0.0, 1.0]
    x0, x1 = min(xs), max(xs)
    if x1 == x0:
        x0, x1 = x0 - 0.5, x1 + 0.5
    pad = (x1 - x0) * 0.04
    x0, x1 = x0 - pad, x1 + pad
    if y_range is not None:
        y0, y1 = y_range
    else:
        y0, y1 = (min(ys), max(ys)) if ys else (0.0, 1.0)
        if y1 == y0:
            y0, y1 = y0 - 0.5, y1 + 0.5
        ypad = (y1 - y0) * 0.08
        y0, y1 = max(0.0, y0 - ypad) if y0 >= 0 else y0 - ypad, y1 + ypad

    def px(x: float) -> float:
        return left + (x - x0) / (x1 - x0) * pw

    def py(y: float) -> float:
        return top + ph - (y - y0) / (y1 - y0) * ph

    e = html.escape
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="11">',
        f'<text x="{left}" y="16" font-size="13" font-weight="bold">{e(title)}</text>',
        f'<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="#fff" stroke="#999"/>',
    ]
    for t in _ticks(y0, y1):
        out.append(f'<line x1="{left}" x2="{left + pw}" y1="{py(t):.1f}" y2="{py(t):.1f}" stroke="#eee"/>')
        out.append(f'<text x="{left - 4}" y="{py(t) + 4:.1f}" text-anchor="end">{e(y_format.format(t))}</text>')
    for t in _ticks(x0, x1):
        out.append(f'<line x1="{px(t):.1f}" x2="{px(t):.1f}" y1="{top + ph}" y2="{top + ph + 4}" stroke="#999"/>')
        out.append(f'<text x="{px(t):.1f}" y="{top + ph + 16}" text-anchor="middle">{t:g}</text>')
    out.append(f'<text x="{left + pw / 2}" y="{height - 6}" text-anchor="middle">{e(x_label)}</text>')
    out.append(
        f'<text x="14" y="{top + ph / 2}" text-anchor="middle" transform="rotate(-90 14 {top + ph / 2})">'
        f"{e(y_label)}</text>"
    )
    for x, label, color in vlines:
        out.append(
            f'<line x1="{px(x):.1f}" x2="{px(x):.1f}" y1="{top}" y2="{top + ph}" stroke="{color}" '
            f'stroke-dasharray="4 3"><title>{e(label)}</title></line>'
        )
    for s in series:
        if s.lo is not None and s.hi is not None:
            band = [
                (x, lo, hi) for x, lo, hi in zip(s.xs, s.lo, s.hi, strict=True) if lo is not None and hi is not None
            ]
            if s.error_bars:
                for x, lo, hi in band:
                    out.append(
                        f'<line x1="{px(x):.1f}" x2="{px(x):.1f}" y1="{py(lo):.1f}" y2="{py(hi):.1f}" '
                        f'stroke="{s.color}" stroke-opacity="0.35" stroke-width="3"/>'
                    )
            elif band:
                pts = [f"{px(x):.1f},{py(hi):.1f}" for x, _, hi in band]
                pts += [f"{px(x):.1f},{py(lo):.1f}" for x, lo, _ in reversed(band)]
                out.append(f'<polygon points="{" ".join(pts)}" fill="{s.color}" fill-opacity="0.15" stroke="none"/>')
        known = [(x, y) for x, y in zip(s.xs, s.ys, strict=True) if y is not None]
        if s.line and len(known) > 1:
            pts = []
            for i, (x, y) in enumerate(known):
                if s.step and i > 0:
                    pts.append(f"{px(x):.1f},{py(known[i - 1][1]):.1f}")
                pts.append(f"{px(x):.1f},{py(y):.1f}")
            out.append(f'<polyline points="{" ".join(pts)}" fill="none" stroke="{s.color}" stroke-width="1.8"/>')
        if s.points:
            for x, y in known:
                out.append(
                    f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{s.color}">'
                    f"<title>{e(s.label)}: {x:g}, {y:.4g}</title></circle>"
                )
    legend_x = float(left)
    for s in [s for s in series if s.label]:  # one row between the title and the plot
        out.append(f'<rect x="{legend_x:.0f}" y="{top - 17}" width="10" height="10" fill="{s.color}"/>')
        out.append(f'<text x="{legend_x + 14:.0f}" y="{top - 8}">{e(s.label)}</text>')
        legend_x += 24 + 6 * len(s.label)
    for _x, label, color in vlines:
        out.append(
            f'<line x1="{legend_x:.0f}" x2="{legend_x + 12:.0f}" y1="{top - 12}" y2="{top - 12}" stroke="{color}" '
            'stroke-dasharray="4 3"/>'
        )
        out.append(f'<text x="{legend_x + 16:.0f}" y="{top - 8}">{e(label)}</text>')
        legend_x += 26 + 6 * len(label)
    out.append("</svg>")
    return "\n".join(out)


PAGE_STYLE = """
body { font-family: sans-serif; margin: 24px; color: #222; max-width: 1100px; }
h1 { font-size: 20px; } h2 { font-size: 16px; margin-top: 28px; }
table { border-collapse: collapse; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }
th { background: #f3f3f3; } tr.best td { font-weight: bold; outline: 2px solid #2ca02c; }
tr.current td { font-style: italic; }
.plots { display: flex; flex-wrap: wrap; gap: 12px; }
code { background: #f3f3f3; padding: 1px 4px; }
.note { color: #666; font-size: 13px; }
"""


def html_page(title: str, body: str) -> str:
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{html.escape(title)}</title><style>{PAGE_STYLE}</style></head>\n<body>\n{body}\n</body></html>\n"
    )


def _heat(rate: float) -> str:
    """Background for a success-rate cell: red at 0, green at 1."""
    r, g = round(255 - 120 * rate), round(200 + 40 * rate)
    return f"background: rgb({r},{g},{round(200 - 60 * rate)})" if rate > 0 else "background: #f4c7c3"


def _stats_cells(s: Mapping[str, Any]) -> str:
    lo, hi = s["success_ci"]
    mci = s["median_time_ci"]
    median = f"{s['median_time_s']:.3f}" if s["median_time_s"] is not None else "-"
    mci_text = f"{mci[0]:.2f}-{mci[1]:.2f}" if mci else "-"
    return (
        f"<td>{s['successes']}/{s['trials']}</td>"
        f'<td style="{_heat(s["success_rate"])}">{100 * s["success_rate"]:.0f}%</td>'
        f"<td>{100 * lo:.0f}-{100 * hi:.0f}%</td><td>{median}</td><td>{mci_text}</td>"
    )


def sweep_report_html(result: SweepResult) -> str:
    e = html.escape
    keys = [r.key for r in result.ranges]
    best = result.best
    plots = []
    for r in result.ranges:
        others = [k for k in keys if k != r.key]
        # The slice through the best cell: the other params held at the best cell's values.
        line = [c for c in result.cells if all(c.values[k] == best.values[k] for k in others)]
        line.sort(key=lambda c: c.values[r.key])
        xs = [float(c.values[r.key]) for c in line]
        stats = [c.stats() for c in line]
        held = ", ".join(f"{k}={_fmt_value(best.values[k])}" for k in others)
        vlines = []
        cur = result.current_values.get(r.key)
        if cur is not None:
            vlines.append((float(cur), f"current {cur:g}", "#888"))
        vlines.append((float(best.values[r.key]), "best cell", "#2ca02c"))
        rate = Series(
            "success rate (95% Wilson band)",
            xs,
            [s["success_rate"] for s in stats],
            [s["success_ci"][0] for s in stats],
            [s["success_ci"][1] for s in stats],
        )
        time = Series(
            "median time (95% band)",
            xs,
            [s["median_time_s"] for s in stats],
            [s["median_time_ci"][0] if s["median_time_ci"] else None for s in stats],
            [s["median_time_ci"][1] if s["median_time_ci"] else None for s in stats],
            color=PALETTE[1],
        )
        unit = f" ({r.spec.unit})" if r.spec.unit else ""
        plots.append(
            f"<h2>{e(r.key)}</h2>"
            + (f'<p class="note">other params held at the best cell: {e(held)}</p>' if others else "")
            + '<div class="plots">'
            + svg_plot(
                [rate],
                title=f"success rate vs {r.spec.name}",
                x_label=r.key + unit,
                y_label="success rate",
                y_range=(0.0, 1.0),
                y_format="{:.0%}",
                vlines=vlines,
            )
            + svg_plot(
                [time],
                title=f"median time vs {r.spec.name}",
                x_label=r.key + unit,
                y_label="median time to success (s)",
                vlines=vlines,
            )
            + "</div>"
        )
    head = "".join(f"<th>{e(k)}</th>" for k in keys)
    rows = []
    best_i = result.best_index
    for i, c in enumerate(result.cells):
        vals = "".join(f"<td>{_fmt_value(c.values[k])}</td>" for k in keys)
        cls = ' class="best"' if i == best_i else ""
        rows.append(
            f"<tr{cls}><td>{i}</td>{vals}{_stats_cells(c.stats())}<td><code>{c.records[0].params_hash}</code></td></tr>"
        )
    cur_vals = "".join(f"<td>{_fmt_value(result.current_values.get(k))}</td>" for k in keys)
    cur_hash = result.current.records[0].params_hash if result.current.records else ""
    rows.append(
        f'<tr class="current"><td>current</td>{cur_vals}{_stats_cells(result.current.stats())}'
        f"<td><code>{cur_hash}</code></td></tr>"
    )
    bs = best.stats()
    setting = ", ".join(f"{k} = {_fmt_value(v)}" for k, v in best.values.items())
    when = datetime.datetime.now().isoformat(timespec="seconds")
    body = (
        f"<h1>Sweep of {e(result.play)}</h1>"
        f"<p>{len(result.cells)} cells &times; {result.trials} trials, seeds {result.seed}&ndash;"
        f"{result.seed + result.trials - 1} (the same seeds in every cell), {e(result.vision.value)} vision, "
        f"{e(result.pool)}. Written {when}.</p>"
        + (f"<p>Fixed with --set: <code>{e(str(result.base))}</code></p>" if result.base else "")
        + f"<p><b>Best cell</b>: {e(setting)}: {bs['successes']}/{bs['trials']} succeeded "
        f"({100 * bs['success_rate']:.0f}%, 95% CI {100 * bs['success_ci'][0]:.0f}&ndash;"
        f"{100 * bs['success_ci'][1]:.0f}%), median time {_fmt_time(bs)}.<br>"
        f"Reproduce: <code>{e(result.reproduce(best))}</code></p>"
        + "".join(plots)
        + "<h2>Every cell</h2><table><tr><th>#</th>"
        + head
        + "<th>successes</th><th>rate</th><th>95% CI</th><th>median s</th><th>median 95% CI</th>"
        + "<th>params hash</th></tr>"
        + "".join(rows)
        + "</table>"
        + '<p class="note">Success-rate bands are 95% Wilson intervals; median-time bands are distribution-free '
        "95% intervals from order statistics (the whole range when few trials succeeded).</p>"
    )
    return html_page(f"sweep {result.play}", body)


def write_sweep_report(result: SweepResult, path: Path) -> None:
    atomic_write_text(path, sweep_report_html(result))
