"""The `workbench` command: serve, run, sweep, tune, replay, check, list, new-skill.

Exit status: 0 fine, 1 ``check`` found problems, 2 bad usage or bad input (one clear line).
"""

from __future__ import annotations

import argparse
import errno
import json
import os
import re
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any, NoReturn

import yaml

from workbench.cli_text import aligned, did_you_mean, failed_seeds, unknown_name
from workbench.config.params import ParamsError, param_specs
from workbench.plays.play import Play, load_play
from workbench.runtime.runner import Outcome, Session
from workbench.runtime.vision import VisionPreset
from workbench.ssl.options import add_arguments as add_ssl_arguments
from workbench.ssl.options import wanted as ssl_wanted
from workbench.trials.batch import (
    Batch,
    BatchError,
    BatchSummary,
    Progress,
    TrialPool,
    check_batch,
    default_workers,
)
from workbench.workspace import Workspace, WorkspaceError

__all__ = ["main"]

REPO_ROOT = Path(__file__).resolve().parents[1]


class UsageError(Exception):
    """Bad usage or bad input: reported in one line, exit status 2."""


def default_workspace() -> Path:
    """The current folder if it is a workspace, else the one this package ships in."""
    cwd = Path.cwd()
    if all((cwd / d).is_dir() for d in ("skills", "params", "plays")):
        return cwd
    return REPO_ROOT


def open_workspace(path: str | None) -> Workspace:
    try:
        return Workspace(Path(path) if path else default_workspace())
    except WorkspaceError as exc:
        raise UsageError(str(exc)) from None


def load_named_play(ws: Workspace, name: str) -> Play:
    names = ws.play_names()
    if name not in names:
        raise UsageError(unknown_name("play", name, names))
    catalog = ws.skills()
    try:
        return load_play(ws.play_file(name), skill_names=set(catalog.classes))
    except ParamsError as exc:
        broken = [str(p) for p in catalog.problems if any(Path(p.file).stem in q.message for q in exc.problems)]
        raise UsageError("\n".join([f"play {name!r} is not usable: {exc}", *broken])) from None


def parse_sets(ws: Workspace, items: list[str]) -> dict[str, dict[str, Any]]:
    """``--set SKILL.PARAM=VALUE`` items as overrides, each checked against the skill's schema."""
    catalog = ws.skills()
    out: dict[str, dict[str, Any]] = {}
    for item in items:
        match = re.fullmatch(r"([A-Za-z_]\w*)\.([A-Za-z_]\w*)=(.*)", item)
        if not match:
            raise UsageError(f"bad --set {item!r}: expected SKILL.PARAM=VALUE")
        skill, key, raw = match.groups()
        cls = catalog.classes.get(skill)
        if cls is None:
            raise UsageError(f"bad --set {item!r}: no skill {skill!r}"
                             + did_you_mean("skill", skill, list(catalog.classes)))
        specs = {s.name: s for s in param_specs(cls.Params)} if cls.Params else {}
        if key not in specs:
            raise UsageError(f"bad --set {item!r}: {skill} has no param {key!r}"
                             + did_you_mean("param", key, list(specs), listing=f"params/{skill}.yaml"))
        try:
            value = specs[key].coerce(yaml.safe_load(raw))
        except (ValueError, yaml.YAMLError) as exc:
            raise UsageError(f"bad --set {item!r}: {exc}") from None
        out.setdefault(skill, {})[key] = value.value if hasattr(value, "value") else value
    return out


def check_writable(path: Path, option: str) -> None:
    """Fail now, before any work, if ``path`` cannot be written (its folder missing or read-only)."""
    folder = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise UsageError(f"{option} {path}: is a folder, expected a file name")
    if not folder.is_dir():
        raise UsageError(f"{option} {path}: the folder {folder} does not exist")
    try:  # the way the report will be written (a temporary file beside it), tried now
        with tempfile.NamedTemporaryFile(dir=folder, prefix=f".{path.name}.", suffix=".probe"):
            pass
    except OSError as exc:
        raise UsageError(f"{option} {path}: cannot write in {folder} ({exc.strerror})") from None


def check_host(host: str) -> None:
    """Fail now on a ``--host`` that is not an address of this machine (not 'port in use' later)."""
    from workbench.ui.server import listen_problem

    if problem := listen_problem(host, 0):
        raise UsageError(problem)


def check_pool_args(args: argparse.Namespace) -> None:
    """``--workers``/``--cluster``: fail before any work on a bad value."""
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers must be at least 1, got {args.workers}")
    if args.cluster is not None:
        if args.workers is not None:
            raise UsageError("give --workers or --cluster (not both): a cluster's workers are its own")
        if not re.fullmatch(r"(tcp|tls)://[^\s/:]+:\d+", args.cluster):
            raise UsageError(f"bad --cluster {args.cluster!r}: expected tcp://HOST:PORT (a Dask scheduler)")


def open_pool(ws: Workspace, args: argparse.Namespace, *, trials: int) -> TrialPool:
    """A pool for ``trials`` trials (no more processes than trials); UsageError if unusable."""
    workers = None if args.cluster else min(args.workers or default_workers(), trials)
    try:
        return TrialPool(ws, workers=workers, cluster=args.cluster)
    except BatchError as exc:
        raise UsageError(str(exc)) from None


def cmd_run(args: argparse.Namespace) -> int:
    ws = open_workspace(args.workspace)
    if args.all == bool(args.play):
        raise UsageError("give a PLAY or --all (not both)")
    check_pool_args(args)
    if args.watch:
        from workbench.trials.watch import watch_run

        return watch_run(args)
    names = ws.play_names() if args.all else [args.play]
    plays = [load_named_play(ws, n) for n in names]
    overrides = parse_sets(ws, args.set or [])
    vision = VisionPreset(args.vision)
    if ssl_wanted(args):  # live on SSL networks (workbench/ssl/cli.py)
        from workbench.ssl.cli import LinkError
        from workbench.ssl.cli import cmd_run as cmd_run_ssl

        try:
            return cmd_run_ssl(args, ws, plays, overrides)
        except LinkError as exc:
            raise UsageError(str(exc)) from None
    for play in plays:
        try:
            check_batch(ws, play, vision=vision, overrides=overrides)
        except ParamsError as exc:
            raise UsageError(f"play {play.name!r} cannot start: {exc}") from None
    if args.record or args.record_failures:
        return run_recorded(args, plays, vision, overrides)
    batches = [Batch.of(p.name, trials=args.trials, seed=args.seed, vision=vision, overrides=overrides) for p in plays]
    label = "all plays" if args.all else plays[0].name
    progress = Progress(args.trials * len(plays), label, enabled=False if args.json else None)
    with open_pool(ws, args, trials=args.trials * len(plays)) as pool:
        try:  # every play's trials at once: with --all the workers run different plays side by side
            results = pool.run(
                batches, on_record=lambda _i, r: progress.advance(succeeded=r.result.outcome is Outcome.SUCCESS)
            )
        finally:
            progress.close()
    summaries = [BatchSummary.of(p.name, args.seed, vision, r) for p, r in zip(plays, results, strict=True)]
    if not args.json:
        for summary in summaries:
            print(format_summary(summary))
    if args.json:
        data = [s.to_json() for s in summaries]
        print(json.dumps(data if args.all else data[0], indent=2))
    return 0


def run_recorded(
    args: argparse.Namespace, plays: list[Play], vision: VisionPreset, overrides: dict[str, dict[str, Any]]
) -> int:
    """``run --record DIR`` / ``--record-failures DIR``: the trials run here, one after another,
    each recorded; every trial (or each that did not succeed) is written to DIR as MCAP."""
    from workbench.recording import RecordingError, record_trials

    if args.record and args.record_failures:
        raise UsageError("give --record or --record-failures (not both)")
    if args.workers is not None or args.cluster is not None:
        raise UsageError("recorded trials run in this process, one after another: drop --workers/--cluster")
    directory = Path(args.record or args.record_failures)
    if directory.exists() and not directory.is_dir():
        raise UsageError(f"{directory} is not a folder")
    ws = open_workspace(args.workspace)
    summaries: list[BatchSummary] = []
    written: list[list[str]] = []
    progress = Progress(args.trials * len(plays), "recording", enabled=False if args.json else None)
    try:
        for play in plays:
            got = record_trials(
                ws,
                play,
                trials=args.trials,
                seed=args.seed,
                vision=vision,
                overrides=overrides,
                directory=directory,
                only_failures=bool(args.record_failures),
                on_trial=lambda rec, _path: progress.advance(succeeded=rec.result.outcome is Outcome.SUCCESS),
            )
            summaries.append(BatchSummary.of(play.name, args.seed, vision, [rec for rec, _ in got]))
            written.append([str(path) for _, path in got if path is not None])
    except (RecordingError, OSError) as exc:
        raise UsageError(f"cannot write recordings to {directory}: {exc}") from None
    finally:
        progress.close()
    if args.json:
        data = [{**s.to_json(), "recordings": w} for s, w in zip(summaries, written, strict=True)]
        print(json.dumps(data if args.all else data[0], indent=2))
        return 0
    for summary, files in zip(summaries, written, strict=True):
        print(format_summary(summary))
        print(f"  recorded {len(files)} trial(s) in {directory}" + (f": {', '.join(files)}" if len(files) <= 5 else ""))
    return 0


def cmd_replay(args: argparse.Namespace) -> int:
    """``replay FILE``: check a recording; show it in the browser, or with --summary print what it holds."""
    from workbench.recording import RecordingError, format_recording_summary, load_recording

    try:
        recording = load_recording(Path(args.file))
    except RecordingError as exc:
        raise UsageError(str(exc)) from None
    ws = open_workspace(args.workspace)
    play = recording.meta.play if recording.meta is not None else "?"
    if play not in ws.play_names():
        raise UsageError(f"{args.file}: the recorded play {play!r} is not in {ws.plays_dir}")
    if not args.summary:
        from workbench.ui.server import serve_replay

        check_host(args.host)
        return serve_replay(recording, host=args.host, port=args.port, workspace=ws, token=server_token(args))
    print(format_recording_summary(recording))
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from workbench.trials.sweep import (
        SweepError,
        check_ranges,
        format_sweep,
        parse_param_range,
        run_sweep,
        write_sweep_report,
    )

    ws = open_workspace(args.workspace)
    check_pool_args(args)
    play = load_named_play(ws, args.play)
    base = parse_sets(ws, args.set or [])
    vision = VisionPreset(args.vision)
    try:
        ranges = [parse_param_range(ws, item) for item in args.param or []]
        cells = check_ranges(ranges, base)
        check_batch(ws, play, vision=vision, overrides=base)
    except SweepError as exc:
        raise UsageError(str(exc)) from None
    except ParamsError as exc:
        raise UsageError(f"play {play.name!r} cannot start: {exc}") from None
    if args.report:
        check_writable(Path(args.report), "--report")
    with open_pool(ws, args, trials=(cells + 1) * args.trials) as pool:
        progress = Progress((cells + 1) * args.trials, f"sweep {play.name}", enabled=False if args.json else None)
        try:
            result = run_sweep(
                ws,
                play,
                ranges,
                trials=args.trials,
                seed=args.seed,
                vision=vision,
                base=base,
                pool=pool,
                on_record=lambda _r: progress.advance(),
            )
        except SweepError as exc:
            raise UsageError(str(exc)) from None
        finally:
            progress.close()
    if args.report:
        write_sweep_report(result, Path(args.report))
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    else:
        print(format_sweep(result))
        if args.report:
            print(f"report: {args.report}")
    return 0


def cmd_tune(args: argparse.Namespace) -> int:
    from workbench.trials.tune import (
        Candidate,
        Sampler,
        TuneError,
        Tuner,
        TuneResult,
        apply_values,
        format_candidate,
        parse_tuned_params,
        play_overrides,
        write_tune_report,
    )

    ws = open_workspace(args.workspace)
    check_pool_args(args)
    play = load_named_play(ws, args.play)
    base = parse_sets(ws, args.set or [])
    vision = VisionPreset(args.vision)
    try:
        params = parse_tuned_params(ws, args.params or [])
        tuner = Tuner(
            ws,
            play,
            params,
            budget=args.budget,
            trials=args.trials,
            seed=args.seed,
            vision=vision,
            sampler=Sampler(args.sampler),
            storage=args.storage,
            study_name=args.study,
            base=base,
        )
    except TuneError as exc:
        raise UsageError(str(exc)) from None
    except ParamsError as exc:
        raise UsageError(f"play {play.name!r} cannot start: {exc}") from None
    names = {p.key: p.spec.name for p in params}
    report = Path(args.report or f"tune-{play.name}.html")
    check_writable(report, "--report")
    talk = not args.json
    progress = Progress((args.budget + 1) * args.trials, f"tune {play.name}", enabled=False if args.json else None)

    def on_candidate(c: Candidate, result: TuneResult) -> None:
        if talk:
            progress.clear()
            label = "current values" if c.current else f"[{len(result.candidates)}/{args.budget}]"
            tail = "" if c.current else f"   (best so far {100 * result.best.stats['success_rate']:.0f}%)"
            print(format_candidate(c, names, label=label) + tail, flush=True)

    with open_pool(ws, args, trials=args.trials) as pool:
        if talk:
            print(
                f"tune {play.name}: {', '.join(p.key for p in params)}; budget {args.budget} candidates x "
                f"{args.trials} trials, {args.sampler} sampler, {pool.description}; study {tuner.study_name!r}",
                flush=True,
            )
        try:
            result = tuner.run(pool, on_candidate=on_candidate, on_record=lambda _r: progress.advance())
        finally:
            progress.close()
    best, current = result.best, result.current
    for note in result.notes:
        print(f"note: {note}", file=sys.stderr)
    if not current.stats:  # interrupted before even the current values were scored
        print("workbench: interrupted before any candidate finished", file=sys.stderr)
        return 130
    write_tune_report(result, report)
    applied: list[Path] = []
    if args.apply and result.improved and not result.interrupted:
        try:
            applied = apply_values(ws, best.values)
        except TuneError as exc:
            raise UsageError(str(exc)) from None
    if args.json:
        print(json.dumps({**result.to_json(), "report": str(report), "applied": [str(p) for p in applied]}, indent=2))
    else:
        print(format_candidate(best, names, label="best (the current values)" if best.current else "best"))
        print(format_candidate(current, names, label="current values"))
        print(f"reproduce: {result.reproduce(best)}")
        print(f"report: {report}")
        if args.apply and applied:
            print(f"applied to {', '.join(str(p) for p in applied)}")
            overridden = play_overrides(play, params)
            if overridden:
                sets = ", ".join(overridden)
                print(f"note: plays/{play.name}.yaml sets {sets} itself, so this play keeps its own values")
        elif args.apply and not result.interrupted:
            print("nothing applied: no candidate beat the current values")
        elif result.improved and not result.interrupted:
            print("--apply writes the best values into the params files")
    if result.interrupted:
        kept = (
            f"the {len(result.candidates)} finished candidates are kept in {args.storage}: "
            "run the same command to resume"
            if args.storage
            else "nothing was kept (no --storage)"
        )
        print(f"workbench: interrupted; {kept}", file=sys.stderr)
        return 130
    return 0


def format_summary(s: BatchSummary) -> str:
    d = s.to_json()
    median = f"{d['median_time_s']:.2f} s" if d["median_time_s"] is not None else "-"
    outcomes = ", ".join(f"{k} {v}" for k, v in d["outcomes"].items() if v)
    ci = f" [95% CI {100 * d['success_ci'][0]:.0f}-{100 * d['success_ci'][1]:.0f}%]" if "success_ci" in d else ""
    lines = [
        f"{s.play}: {d['successes']}/{d['trials']} succeeded ({100 * d['success_rate']:.0f}%){ci}, "
        f"median time {median}, {s.vision} vision, seed {s.seed} ({outcomes})"
    ]
    in_all = f" ({d['errors']} in all)" if d["errors"] else ""
    lines[0] += f", skill errors in {d['trials_with_errors']} trials{in_all}"
    lines += failed_seeds(s.results)
    return "\n".join(lines)


def check_workspace(ws: Workspace) -> list[str]:
    """Every problem with the workspace's skills, params files and plays, as lines."""
    problems: list[str] = []
    try:
        ws.system()
    except ParamsError as exc:
        return [str(p) for p in exc.problems]
    catalog = ws.skills()
    problems += [str(p) for p in catalog.problems]
    for name, cls in catalog.classes.items():
        if cls.Params is not None and not param_specs(cls.Params):
            problems.append(f"{ws.skills_dir / (name + '.py')}: Params has no fields")
    problems += [str(p) for p in ws.check_params_files(catalog)]
    for name in ws.play_names():
        try:
            play = load_play(ws.play_file(name), skill_names=set(catalog.classes))
            Session(ws, play, seed=0, catalog=catalog)
        except ParamsError as exc:
            problems += [str(p) for p in exc.problems if str(p) not in problems]
    return problems


def cmd_check(args: argparse.Namespace) -> int:
    ws = open_workspace(args.workspace)
    problems = check_workspace(ws)
    for line in problems:
        print(line)
    catalog = ws.skills()
    print(
        f"{len(catalog.classes)} skills, {len(ws.play_names())} plays: "
        + (f"{len(problems)} problem(s)" if problems else "no problems")
    )
    return 1 if problems else 0


def cmd_list(args: argparse.Namespace) -> int:
    ws = open_workspace(args.workspace)
    catalog = ws.skills()
    skills = []
    for name, cls in catalog.classes.items():
        doc = (cls.__doc__ or "").strip().splitlines()
        skills.append({"name": name, "doc": doc[0] if doc else "", "params": str(ws.params_dir / f"{name}.yaml")})
    plays = []
    for name in ws.play_names():
        try:
            play = load_play(ws.play_file(name))
            plays.append({"name": name, "skill": play.skill, "description": play.description})
        except ParamsError:
            plays.append({"name": name, "skill": None, "description": "(does not load: see workbench check)"})
    if args.json:
        print(json.dumps({"skills": skills, "plays": plays}, indent=2))
        return 0
    print(f"skills ({len(skills)}):")
    print("\n".join(aligned([[s["name"], s["doc"]] for s in skills])))
    print(f"plays ({len(plays)}):")
    print("\n".join(aligned([["name", "skill", "description"]]
                            + [[p["name"], p["skill"] or "-", p["description"]] for p in plays])))
    return 0


def cmd_new_skill(args: argparse.Namespace) -> int:
    from workbench.templates import write_new_skill

    ws = open_workspace(args.workspace)
    if not re.fullmatch(r"[a-z][a-z0-9_]*", args.name) or args.name == "system":
        raise UsageError(f"bad skill name {args.name!r}: use snake_case letters, digits and _, not 'system'")
    try:
        written = write_new_skill(ws, args.name)
    except FileExistsError as exc:
        raise UsageError(f"{exc.filename} already exists; nothing written") from None
    for path in written:
        print(f"wrote {path}")
    print(f"try it: workbench run {args.name}")
    return 0


def cmd_play_from(args: argparse.Namespace) -> int:
    """``play-from FILE --frame N --name NAME``: a recorded frame as plays/NAME.yaml (workbench/plays/from_frame.py)."""
    from workbench.plays.from_frame import PlayFromFrameError, play_from_command

    ws = open_workspace(args.workspace)
    try:
        print(play_from_command(ws, args.file, frame_number=args.frame, name=args.name, jitter_m=args.jitter_m,
                                jitter_deg=args.jitter_deg, opponents=args.opponents, overwrite=args.overwrite))
    except PlayFromFrameError as exc:
        raise UsageError(str(exc)) from None
    return 0


def cmd_serve(args: argparse.Namespace) -> int:
    from workbench.ui.server import serve

    ws = open_workspace(args.workspace)
    names = ws.play_names()
    if not names:
        raise UsageError(f"{ws.plays_dir} has no plays")
    play = args.play or names[0]
    if play not in names:
        raise UsageError(unknown_name("play", play, names))
    check_host(args.host)
    external = None
    if ssl_wanted(args):  # the world from SSL-Vision, or out to it (workbench/ssl/cli.py)
        from workbench.ssl.cli import LinkError, open_link

        try:
            external = open_link(args, ws.system(load_named_play(ws, play).division))
        except LinkError as exc:
            raise UsageError(str(exc)) from None
    return serve(ws, host=args.host, port=args.port, token=server_token(args), play=play, seed=args.seed,
                 vision=VisionPreset(args.vision), external=external)


def server_token(args: argparse.Namespace) -> str | None:
    """The token a browser server requires: ``--token``, a new one off loopback, none on it or with ``--no-token``."""
    from workbench.ui.access import is_loopback, new_token

    if args.token is not None and args.no_token:
        raise UsageError("--token and --no-token exclude each other")
    if args.token is not None:
        if not re.fullmatch(r"[A-Za-z0-9_\-]{8,128}", args.token):
            raise UsageError("--token: 8 to 128 letters, digits, '-' or '_'")
        return str(args.token)
    if is_loopback(args.host):
        return None
    if args.no_token:
        print(f"workbench: warning: serving on {args.host} without a token: anyone who can reach this machine "
              "can change params, write files and run plays", file=sys.stderr)
        return None
    return new_token()


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="workbench", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command")

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("--workspace", metavar="DIR", help="folder with skills/, params/, plays/ (default: here)")

    def pool_options(p: argparse.ArgumentParser) -> None:
        p.add_argument("--workers", type=int, metavar="W", help="local worker processes (default: all cores)")
        p.add_argument("--cluster", metavar="tcp://HOST:PORT", help="run the trials on this Dask scheduler's workers")

    def token_options(p: argparse.ArgumentParser) -> None:
        p.add_argument("--token", help="require this token on every connection (default: a new one when --host "
                       "is not loopback, printed in the URL)")
        p.add_argument("--no-token", action="store_true", help="serve a non-loopback --host without a token (warned)")

    p = sub.add_parser("serve", help="start the browser workbench (the default command)")
    common(p)
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1: the page writes files)")
    p.add_argument("--port", type=PORT, default=8080)
    token_options(p)
    p.add_argument("--play", help="play preselected (default: the first)")
    p.add_argument("--seed", type=SEED, default=0)
    p.add_argument("--vision", choices=[v.value for v in VisionPreset], default="perfect")
    add_ssl_arguments(p)
    p.set_defaults(func=cmd_serve)

    p = sub.add_parser("run", help="run a play headless")
    common(p)
    p.add_argument("play", nargs="?", help="the play to run")
    p.add_argument("--all", action="store_true", help="run every play")
    p.add_argument("--trials", type=TRIALS, default=1)
    p.add_argument("--seed", type=SEED, default=0, help="trial i uses seed SEED + i")
    p.add_argument("--vision", choices=[v.value for v in VisionPreset], default="perfect")
    p.add_argument("--set", action="append", metavar="SKILL.PARAM=VALUE", help="override a param (repeatable)")
    p.add_argument("--json", action="store_true", help="print one JSON object (a list with --all)")
    p.add_argument("--record", metavar="DIR", help="record every trial to DIR/PLAY-seedS-OUTCOME.mcap (runs here)")
    p.add_argument("--record-failures", metavar="DIR", help="record only the trials that did not succeed")
    p.add_argument("--watch", action="store_true",
                   help="run again on every save of a skill, params or play file; print the new rate beside the last")
    pool_options(p)
    add_ssl_arguments(p)
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("replay", help="check a recording (.mcap) and show it in the browser (--summary: print it)")
    common(p)
    p.add_argument("file", help="a recording written by run --record or the browser")
    p.add_argument("--host", default="127.0.0.1", help="address to bind for the browser view")
    p.add_argument("--port", type=PORT, default=8080)
    token_options(p)
    p.add_argument("--summary", action="store_true", help="print the summary, never open the browser view")
    p.set_defaults(func=cmd_replay)

    p = sub.add_parser("sweep", help="run a play over a grid of param values; name the best cell")
    common(p)
    p.add_argument("play", help="the play to run")
    p.add_argument("--param", action="append", metavar="SKILL.PARAM=LO:HI:STEPS", help="a swept param (repeatable)")
    p.add_argument("--trials", type=TRIALS, default=10, help="trials per cell, on the same seeds in every cell")
    p.add_argument("--seed", type=SEED, default=0, help="trial i uses seed SEED + i")
    p.add_argument("--vision", choices=[v.value for v in VisionPreset], default="perfect")
    p.add_argument("--set", action="append", metavar="SKILL.PARAM=VALUE", help="fix a param in every cell")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--report", metavar="FILE.html", help="write an HTML report with plots and the table")
    pool_options(p)
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser("tune", help="search params' declared bounds for the best success rate (Optuna)")
    common(p)
    p.add_argument("play", help="the play to run")
    p.add_argument("--params", action="append", metavar="SKILL.PARAM[,SKILL.PARAM...]", help="the params to tune")
    p.add_argument("--budget", type=bounded_int(1, 100_000), default=20,
                   help="candidates to score (the study's total, when resumed)")
    p.add_argument("--trials", type=TRIALS, default=10, help="trials per candidate, on the same seeds for every one")
    p.add_argument("--seed", type=SEED, default=0, help="trial i uses seed SEED + i; also seeds the sampler")
    p.add_argument("--vision", choices=[v.value for v in VisionPreset], default="perfect")
    p.add_argument("--set", action="append", metavar="SKILL.PARAM=VALUE", help="fix a param for every candidate")
    p.add_argument("--sampler", choices=["tpe", "cmaes"], default="tpe", help="Optuna sampler (default: tpe)")
    p.add_argument("--storage", metavar="URL", help="keep the study in a database, e.g. sqlite:///tune.db (resumes)")
    p.add_argument("--study", metavar="NAME", help="study name in --storage (default: from the play and settings)")
    p.add_argument("--apply", action="store_true", help="write the best values into the params files")
    p.add_argument("--report", metavar="FILE.html", help="HTML report (default: tune-PLAY.html here)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    pool_options(p)
    p.set_defaults(func=cmd_tune)

    p = sub.add_parser("check", help="load every skill, params file and play; report every problem")
    common(p)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("list", help="list skills and plays")
    common(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_list)

    p = sub.add_parser("play-from", help="write a recorded frame's world as a skill play (plays/NAME.yaml)")
    common(p)
    p.add_argument("file", help="a recording (.mcap), e.g. one written by run --record-failures")
    p.add_argument("--frame", type=bounded_int(0, 2**31), required=True, metavar="N",
                   help="the frame number (as the timeline and replay --summary show it; the first recorded is 1)")
    p.add_argument("--name", required=True, help="the play's name: plays/NAME.yaml")
    p.add_argument("--jitter-m", type=float, default=0.0, metavar="M", help="positions drawn within ±M m (default 0)")
    p.add_argument("--jitter-deg", type=float, default=0.0, metavar="DEG",
                   help="headings and the ball's direction drawn within ±DEG degrees (default 0)")
    p.add_argument("--opponents", choices=["static", "recorded"], default="static",
                   help="opponents stand still (default) or keep their recorded behaviour")
    p.add_argument("--overwrite", action="store_true", help="replace plays/NAME.yaml if it exists")
    p.set_defaults(func=cmd_play_from)

    p = sub.add_parser("new-skill", help="write a new skill, its params file and its play from a template")
    common(p)
    p.add_argument("name", help="snake_case name: the file stem everywhere")
    p.set_defaults(func=cmd_new_skill)
    return parser


class _Parser(argparse.ArgumentParser):
    """argparse, with a bad option reported in one line (exit status 2) like every other bad input."""

    def error(self, message: str) -> NoReturn:
        fail(f"{self.prog}: {message} (see --help)")


def bounded_int(lo: int, hi: int) -> Callable[[str], int]:
    """An argparse type: an integer in [lo, hi], else a message naming the bounds."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"got {text[:40]!r}, expected an integer") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"got {text[:40]}, expected an integer from {lo} to {hi}")
        return value

    return parse


SEED = bounded_int(0, 2**63 - 1)  # numpy's generators take any non-negative seed; 63 bits is plenty
TRIALS = bounded_int(1, 1_000_000)
PORT = bounded_int(1, 65535)


def fail(message: str) -> NoReturn:
    print(f"workbench: error: {message}", file=sys.stderr)
    raise SystemExit(2)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    if not argv or argv[0].startswith("-") and argv[0] not in ("-h", "--help"):
        argv = ["serve", *argv]
    args = parser.parse_args(argv)
    try:
        code = args.func(args)
        sys.stdout.flush()  # here, where a full disk or a closed pipe can still be reported
        return code
    except UsageError as exc:
        fail(str(exc))
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `workbench list | head`: the reader has gone; nothing to say
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - so the exit's own flush cannot fail again
        return 141
    except OSError as exc:
        if exc.errno not in (errno.ENOSPC, errno.EIO, errno.EDQUOT):
            raise
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115
        print(f"workbench: error: cannot write the output: {exc.strerror}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
