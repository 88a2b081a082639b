"""What the command line prints, as plain text: aligned tables, failed trials, "did you mean".

The commands in :mod:`workbench.cli` decide what to say; this module decides how it reads:
columns padded to their widest cell (never run together), every failed seed with its reason
(the first ``limit`` in full, the rest by seed number), and the nearest names (difflib) for a
name that is not one of the known ones.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Sequence
from typing import Any

__all__ = ["aligned", "did_you_mean", "failed_seeds", "nearest", "unknown_name"]

FAILED_IN_FULL = 20  # failed trials listed with their reason; the rest by seed only


def nearest(name: str, names: Iterable[str], *, n: int = 3) -> list[str]:
    """The known names closest to ``name``, best first: difflib's matches within a little of the best."""
    names = list(names)
    scored = sorted(((difflib.SequenceMatcher(None, name, m).ratio(), m) for m in names), reverse=True)
    if not scored or scored[0][0] < 0.6:
        return [m for m in names if name and m.startswith(name)][:n]
    best = scored[0][0]
    return [m for ratio, m in scored[:n] if ratio >= 0.6 and ratio >= best - 0.1]


def did_you_mean(kind: str, name: str, names: Sequence[str], *, listing: str = "workbench list") -> str:
    """What follows "no {kind} {name!r}": the nearest names, or the few there are, or where to see them."""
    if not names:
        return f" (there are no {kind}s)"
    close = nearest(name, names)
    if close:
        return f"; did you mean {' or '.join(repr(c) for c in close)}? ({listing} shows all {len(names)})"
    if len(names) <= 8:
        return f"; {kind}s: {', '.join(names)}"
    return f", and no {kind} has a name like it ({listing} shows all {len(names)})"


def unknown_name(kind: str, name: str, names: Sequence[str], *, listing: str = "workbench list") -> str:
    """``unknown play 'x'; did you mean 'y'? ...``"""
    return f"unknown {kind} {name!r}" + did_you_mean(kind, name, names, listing=listing)


def aligned(rows: Sequence[Sequence[str]], *, indent: str = "  ", gap: str = "  ") -> list[str]:
    """Rows of cells as lines, every column padded to its widest cell (the last column is not padded)."""
    if not rows:
        return []
    columns = max(len(r) for r in rows)
    widths = [max((len(r[c]) for r in rows if c < len(r)), default=0) for c in range(columns)]
    lines = []
    for r in rows:
        cells = [cell.ljust(widths[c]) if c < len(r) - 1 else cell for c, cell in enumerate(r)]
        lines.append((indent + gap.join(cells)).rstrip())
    return lines


def failed_seeds(results: Sequence[Any], *, limit: int = FAILED_IN_FULL) -> list[str]:
    """The trials that did not succeed (``seed``, ``outcome``, ``time_s``, ``reason``), as lines.

    The first ``limit`` each with its outcome, time and reason, aligned; any beyond that by seed
    number only; nothing when every trial succeeded."""
    failed = [r for r in results if r.outcome.value != "success"]
    if not failed:
        return []
    rows = [[f"seed {r.seed}", r.outcome.value, f"at {r.time_s:.2f} s", str(r.reason or "")] for r in failed[:limit]]
    lines = [f"  failed seeds ({len(failed)}; rerun one with --seed SEED --trials 1):", *aligned(rows, indent="    ")]
    rest = failed[limit:]
    if rest:
        seeds = ", ".join(str(r.seed) for r in rest)
        lines.append(f"    and {len(rest)} more: seeds {seeds} (--json has every reason)")
    return lines
