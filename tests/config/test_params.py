"""Params files: every kind of bad file is an error naming file, key, line and expectation."""

from __future__ import annotations

import enum
from dataclasses import dataclass
from pathlib import Path

import pytest

from workbench.config.params import ParamsError, atomic_write_text, load_params_file, param, unit_of
from workbench.runtime.skill_set import ParamSource


class Mode(enum.Enum):
    FAST = "fast"
    SAFE = "safe"


@dataclass(frozen=True)
class ExampleParams:
    speed_mps: float = param(doc="speed", min=0.0, max=3.0)
    steps_count: int = param(doc="steps", min=1, max=10)
    enabled: bool = param(doc="on or off")
    mode: Mode = param(doc="how")


GOOD = """# a comment
speed_mps: 1.5   # why
steps_count: 3
enabled: true
mode: fast
"""


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "example.yaml"
    path.write_text(text)
    return path


def problems_of(tmp_path: Path, text: str) -> list[str]:
    with pytest.raises(ParamsError) as info:
        load_params_file(ExampleParams, write(tmp_path, text))
    return [str(p) for p in info.value.problems]


def test_good_file_loads_typed_values(tmp_path: Path) -> None:
    params = load_params_file(ExampleParams, write(tmp_path, GOOD))
    assert params == ExampleParams(speed_mps=1.5, steps_count=3, enabled=True, mode=Mode.FAST)
    assert isinstance(params.speed_mps, float)


def test_int_is_accepted_for_float(tmp_path: Path) -> None:
    params = load_params_file(ExampleParams, write(tmp_path, GOOD.replace("1.5", "2")))
    assert params.speed_mps == 2.0 and isinstance(params.speed_mps, float)


def test_unknown_key_names_key_and_line(tmp_path: Path) -> None:
    (problem,) = problems_of(tmp_path, GOOD + "sped_mps: 2\n")
    assert "example.yaml:6" in problem and "'sped_mps'" in problem and "unknown key" in problem
    assert "speed_mps" in problem  # lists the known keys


def test_missing_key_says_what_was_expected(tmp_path: Path) -> None:
    (problem,) = problems_of(tmp_path, GOOD.replace("steps_count: 3\n", ""))
    assert "'steps_count'" in problem and "missing key" in problem and "an integer in [1, 10]" in problem


@pytest.mark.parametrize(
    ("old", "new", "expect"),
    [
        ("1.5", '"fast"', "expected a number in [0.0, 3.0] (m/s)"),
        ("steps_count: 3", "steps_count: 2.5", "expected an integer"),
        ("enabled: true", "enabled: 1", "expected true or false"),
        ("mode: fast", "mode: reckless", "expected one of 'fast', 'safe'"),
        ("1.5", "3.5", "out of bounds"),
        ("1.5", ".nan", "got NaN"),
    ],
)
def test_wrong_type_or_out_of_bounds(tmp_path: Path, old: str, new: str, expect: str) -> None:
    (problem,) = problems_of(tmp_path, GOOD.replace(old, new))
    assert expect in problem
    assert "example.yaml:" in problem  # with the line


def test_every_problem_is_reported_at_once(tmp_path: Path) -> None:
    text = GOOD.replace("1.5", "9").replace("steps_count: 3\n", "") + "extra: 1\n"
    assert len(problems_of(tmp_path, text)) == 3


def test_syntax_error_names_line(tmp_path: Path) -> None:
    (problem,) = problems_of(tmp_path, GOOD + "mode: [unclosed\n")
    assert "YAML syntax error" in problem and "example.yaml:" in problem


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ParamsError, match="file not found"):
        load_params_file(ExampleParams, tmp_path / "nope.yaml")


def test_duplicate_key(tmp_path: Path) -> None:
    (problem,) = problems_of(tmp_path, GOOD + "enabled: false\n")
    assert "duplicate key" in problem and "'enabled'" in problem


def test_overrides_replace_file_values_and_are_validated(tmp_path: Path) -> None:
    path = write(tmp_path, GOOD)
    assert load_params_file(ExampleParams, path, overrides={"speed_mps": 0.5}).speed_mps == 0.5
    with pytest.raises(ParamsError, match="out of bounds"):
        load_params_file(ExampleParams, path, overrides={"speed_mps": 5})


def test_param_source_caches_until_invalidated(tmp_path: Path) -> None:
    (tmp_path / "example.yaml").write_text(GOOD)
    source = ParamSource(tmp_path)
    first = source.load("example", ExampleParams)
    (tmp_path / "example.yaml").write_text(GOOD.replace("1.5", "2.5"))
    assert source.load("example", ExampleParams) is first  # one read per generation
    source.invalidate(["example"])
    assert source.load("example", ExampleParams).speed_mps == 2.5


def test_atomic_write_replaces_whole_file(tmp_path: Path) -> None:
    path = write(tmp_path, GOOD)
    atomic_write_text(path, "speed_mps: 1\n")
    assert path.read_text() == "speed_mps: 1\n"
    assert [p.name for p in tmp_path.iterdir()] == ["example.yaml"]  # no temp file left


def test_units_come_from_names() -> None:
    assert unit_of("lead_time_s") == "s"
    assert unit_of("kick_speed_mps") == "m/s"
    assert unit_of("max_acceleration_mps2") == "m/s²"
    assert unit_of("catch_radius_m") == "m"
    assert unit_of("enabled") == ""
