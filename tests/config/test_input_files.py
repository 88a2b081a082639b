"""Bounded, validated input files (issue 17): every kind of hostile or broken params or play file
is one ParamsError naming the file (and the line, where there is one), never a traceback, a hang
or a memory blow-up; and a fuzz run of the loaders finds no other exception.
"""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from workbench.config.params import MAX_FILE_BYTES, ParamsError, load_params_file, param
from workbench.plays.play import load_play


@dataclass(frozen=True)
class SmallParams:
    speed_mps: float = param(doc="speed", min=0.0, max=3.0)
    steps_count: int = param(doc="steps")
    gain_frac: float = param(doc="an unbounded number")


GOOD = "speed_mps: 1.5  # why\nsteps_count: 3\ngain_frac: 0.5\n"
BOMB = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{n}: &{n} [{', '.join(['*' + p] * 10)}]\n" for p, n in zip("abcdefgh", "bcdefghi", strict=True)
)

# (name, file bytes, words the one problem must contain, the line it must name or None)
BAD_BYTES = [
    ("latin-1", "speed_mps: 1.5  # café\n".encode("latin-1"), "not UTF-8 text", 1),
    ("utf-16", GOOD.encode("utf-16"), "not UTF-8 text", 1),
    ("random bytes", bytes(range(128, 256)) * 4, "not UTF-8 text", 1),
    ("control character", b"speed_mps: 1.5\nsteps_count: 3\x07\n", "is not allowed in YAML", 2),
    ("400-digit integer", GOOD.replace("3", "9" * 400).encode(), "within ±2^53", 2),
    ("infinite float", GOOD.replace("0.5", "1.0e+400").encode(), "finite", 3),
    ("NaN", GOOD.replace("0.5", ".nan").encode(), "finite", 3),
    ("list as a key", (GOOD + "[a, b]: 1\n").encode(), "is not a name", 4),
    ("mapping as a key", (GOOD + "? {a: 1}\n: 2\n").encode(), "is not a name", 4),
    ("number as a key", (GOOD + "7: 1\n").encode(), "is not a name", 4),
    ("merge key", b"base: &b {speed_mps: 1.5}\n<<: *b\n", "merge keys", 2),
    ("custom tag", GOOD.replace("1.5", "!foo 1.5").encode(), "tag '!foo'", 1),
    ("python tag", b"!!python/object/apply:os.system ['echo hi']\n", "python/object", 1),
    ("alias bomb", BOMB.encode(), "alias bomb", None),
    ("syntax error", b"speed_mps: [1.5\nsteps_count: 3\n", "YAML syntax error", None),
]


@pytest.mark.parametrize(("what", "data", "says", "line"), BAD_BYTES, ids=[b[0] for b in BAD_BYTES])
def test_a_bad_params_file_is_one_error_naming_file_and_line(
    tmp_path: Path, what: str, data: bytes, says: str, line: int | None
) -> None:
    path = tmp_path / "small.yaml"
    path.write_bytes(data)
    with pytest.raises(ParamsError) as info:
        load_params_file(SmallParams, path)
    problems = info.value.problems
    assert len(problems) == 1, problems
    assert problems[0].file == str(path) and says in problems[0].message, problems[0]
    if line is not None:
        assert problems[0].line == line, problems[0]
    assert "\n" not in str(problems[0])


def special_file(tmp_path: Path, kind: str) -> Path:
    path = tmp_path / "small.yaml"
    if kind == "directory":
        path.mkdir()
    elif kind == "dangling link":
        path.symlink_to(tmp_path / "gone.yaml")
    elif kind == "FIFO":
        os.mkfifo(path)
    elif kind == "too big":
        path.write_text(GOOD + "#" * MAX_FILE_BYTES)
    return path


@pytest.mark.parametrize(
    ("kind", "says"),
    [
        ("directory", "not a regular file (a directory)"),
        ("dangling link", "dangling symbolic link"),
        ("FIFO", "not a regular file (a FIFO)"),
        ("too big", f"larger than {MAX_FILE_BYTES} bytes"),
        ("missing", "file not found"),
    ],
)
def test_a_params_path_that_is_not_a_small_regular_file_is_refused_unopened(
    tmp_path: Path, kind: str, says: str
) -> None:
    path = special_file(tmp_path, kind)
    with pytest.raises(ParamsError) as info:  # a FIFO is never opened: this would block forever
        load_params_file(SmallParams, path)
    (problem,) = info.value.problems
    assert problem.file == str(path) and says in problem.message


PLAY = """
skill: still
timeout_s: 2
ball: {position: [0.0, 0.0]}
ours:
  - {id: 0, position: [-1.0, 0.0], heading_deg: 0, skill: still}
validations:
  - always: robot_in_field
    robot: 0
"""


@pytest.mark.parametrize(
    ("change", "says", "line"),
    [
        (("[-1.0, 0.0]", "[.nan, 0.0]"), "finite", 6),
        (("[-1.0, 0.0]", "[-.inf, 0.0]"), "finite", 6),
        (("[0.0, 0.0]", "[[-.inf, 1.0], 0.0]"), "finite numbers", 4),
        (("timeout_s: 2", "timeout_s: 1" + "0" * 400), "finite", 3),
        (("timeout_s: 2", "timeout_s: !!python/name:os.system 2"), "python/name", 3),
        (("description_unused", ""), None, None),
    ],
)
def test_a_bad_number_or_tag_in_a_play_is_one_error(
    tmp_path: Path, change: tuple[str, str], says: str | None, line: int | None
) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(PLAY.replace(*change))
    if says is None:  # the unchanged play loads
        assert load_play(path).skill == "still"
        return
    with pytest.raises(ParamsError) as info:
        load_play(path)
    (problem,) = info.value.problems
    assert says in problem.message and problem.line == line, problem


def test_an_alias_bomb_in_a_play_description_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(BOMB + PLAY)
    with pytest.raises(ParamsError, match="alias bomb"):
        load_play(path)


def test_check_and_run_report_a_hostile_params_file_in_one_line(copied_repo_workspace: Path) -> None:
    """The command line: exit status and one line naming the file, not a traceback."""
    (copied_repo_workspace / "params" / "move_to_ball.yaml").write_bytes(BOMB.encode())
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    for args, code in ((["check"], 1), (["run", "move_to_ball"], 2)):
        done = subprocess.run(
            [sys.executable, "-m", "workbench.cli", *args, "--workspace", str(copied_repo_workspace)],
            capture_output=True,
            text=True,
            timeout=120,
            env=env,
        )
        assert done.returncode == code, done
        assert "Traceback" not in done.stderr + done.stdout
        assert "move_to_ball.yaml" in done.stderr + done.stdout and "alias bomb" in done.stderr + done.stdout


@settings(max_examples=1500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.one_of(
        st.binary(max_size=300),
        st.text(max_size=300).map(str.encode),
        st.recursive(
            st.one_of(st.none(), st.booleans(), st.integers(), st.floats(), st.text(max_size=8)),
            lambda inner: st.one_of(
                st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=8), inner, max_size=4)
            ),
            max_leaves=12,
        ).map(lambda doc: repr(doc).encode()),
    )
)
def test_fuzz_the_loaders_raise_only_params_errors(tmp_path_factory: pytest.TempPathFactory, data: bytes) -> None:
    path = tmp_path_factory.getbasetemp() / "fuzz.yaml"
    path.write_bytes(data)
    for load in (lambda: load_params_file(SmallParams, path), lambda: load_play(path)):
        try:
            load()
        except ParamsError as exc:
            assert exc.problems and all(p.file == str(path) for p in exc.problems)


def test_an_atomic_save_keeps_the_files_mode_and_leaves_no_temporary_file(tmp_path: Path) -> None:
    from workbench.config.params import atomic_write_text

    path = tmp_path / "small.yaml"
    path.write_text(GOOD)
    path.chmod(0o640)
    atomic_write_text(path, GOOD.replace("1.5", "2.5"))
    assert (path.stat().st_mode & 0o777) == 0o640 and "2.5" in path.read_text()
    new = tmp_path / "new.yaml"
    atomic_write_text(new, GOOD)
    umask = os.umask(0)  # read it back (this test is the only thread writing files)
    os.umask(umask)
    assert (new.stat().st_mode & 0o777) == 0o666 & ~umask  # as open() would have made it, not mkstemp's 0600
    with pytest.raises(TypeError):
        atomic_write_text(path, 42)  # type: ignore[arg-type]  # fails while writing
    assert sorted(p.name for p in tmp_path.iterdir()) == ["new.yaml", "small.yaml"]
    assert "2.5" in path.read_text()


def test_a_play_timeout_of_days_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(PLAY.replace("timeout_s: 2", "timeout_s: 1.0e+7"))
    with pytest.raises(ParamsError, match="at most 3600"):
        load_play(path)


@pytest.mark.parametrize(
    ("argv", "says"),
    [
        (["run", "move_to_ball", "--seed", "-1"], "--seed: got -1, expected an integer from 0"),
        (["run", "move_to_ball", "--trials", str(10**12)], "--trials: got 1000000000000, expected an integer from 1"),
        (["serve", "--port", "99999"], "--port: got 99999, expected an integer from 1 to 65535"),
        (["run", "move_to_ball", "--bogus"], "unrecognized arguments: --bogus"),
    ],
)
def test_a_bad_option_is_one_line_and_exit_2(argv: list[str], says: str, capsys: pytest.CaptureFixture[str]) -> None:
    from workbench.cli import main

    with pytest.raises(SystemExit) as exited:
        main(argv)
    err = capsys.readouterr().err
    assert exited.value.code == 2 and says in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize(
    ("argv", "says"),
    [
        (["serve", "--host", "999.1.1.1"], "not an address or a name this machine can resolve"),
        (["serve", "--host", "10.255.254.253"], "not an address of this machine"),
        (
            ["sweep", "intercept_ball", "--param", "intercept_ball.lead_time_s=0.1:0.3:2", "--report", "/proc/r.html"],
            "cannot write in /proc",
        ),
        (
            ["tune", "intercept_ball", "--params", "intercept_ball.lead_time_s", "--report", "/nonexistent/t.html"],
            "the folder /nonexistent does not exist",
        ),
    ],
)
def test_a_bad_host_or_report_path_fails_before_any_work(
    argv: list[str], says: str, capsys: pytest.CaptureFixture[str]
) -> None:
    from workbench.cli import main

    with pytest.raises(SystemExit) as exited:
        main(argv)
    err = capsys.readouterr().err
    assert exited.value.code == 2 and says in err and len(err.strip().splitlines()) == 1, err


def test_a_play_that_puts_a_robot_outside_the_walls_cannot_start(workspace_factory) -> None:
    from workbench.runtime.runner import Session

    still = "from workbench.api import Skill\n\nclass Still(Skill):\n    def execute(self):\n        pass\n"
    far = PLAY.replace("[-1.0, 0.0]", "[[-1.0, 50.0], 0.0]")
    ws = workspace_factory({"skills/still.py": still, "plays/p.yaml": far, "plays/ok.yaml": PLAY})
    with pytest.raises(ParamsError) as info:
        Session(ws, load_play(ws.play_file("p")), seed=1)
    (problem,) = info.value.problems
    assert problem.key == "ours[0].position" and "outside the walls of division B" in problem.message
    Session(ws, load_play(ws.play_file("ok")), seed=1)  # the same play inside the field starts


def test_output_to_a_full_device_is_one_line_not_a_traceback() -> None:
    with open("/dev/full", "w") as full:
        done = subprocess.run(
            [sys.executable, "-m", "workbench.cli", "list"], stdout=full, stderr=subprocess.PIPE, text=True, timeout=120
        )
    assert (
        done.returncode == 1
        and done.stderr.strip() == "workbench: error: cannot write the output: No space left on device"
    )


def test_a_save_removes_the_temporary_files_of_killed_saves(tmp_path: Path) -> None:
    from workbench.config.params import atomic_write_text

    path = tmp_path / "small.yaml"
    path.write_text(GOOD)
    stale, fresh, other = (tmp_path / ".small.yaml.abc123.tmp", tmp_path / ".small.yaml.def456.tmp",
                           tmp_path / ".other.yaml.abc123.tmp")
    for f in (stale, fresh, other):
        f.write_text("half")
    os.utime(stale, (0, 0))
    os.utime(other, (0, 0))
    atomic_write_text(path, GOOD)
    assert not stale.exists() and fresh.exists() and other.exists()  # only this file's, only old ones
