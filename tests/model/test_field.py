"""The field's geometry (workbench.model.field): its derived dimensions, set once when it is made."""

from __future__ import annotations

import copy
import dataclasses
import pickle
from pathlib import Path

import pytest

from workbench.config.params import param_specs, params_to_dict
from workbench.model.field import FieldGeometry
from workbench.model.system import load_system

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("division", ["A", "B"])
def test_derived_dimensions_follow_the_parameters(division: str) -> None:
    f = load_system(REPO / "params" / "system.yaml", division=division).field
    assert f.half_length_m == f.field_length_m / 2
    assert f.half_width_m == f.field_width_m / 2
    assert f.their_goal == (f.field_length_m / 2, 0.0)
    assert f.our_goal == (-(f.field_length_m / 2), 0.0)
    assert f.wall_x_m == f.field_length_m / 2 + f.goal_boundary_width_m
    assert f.wall_y_m == f.field_width_m / 2 + f.boundary_width_m


def test_derived_dimensions_are_not_parameters_and_follow_a_replace_a_copy_and_a_pickle() -> None:
    f = load_system(REPO / "params" / "system.yaml", division="B").field
    names = [spec.name for spec in param_specs(FieldGeometry)]
    assert "half_length_m" not in names and "wall_x_m" not in names
    assert list(params_to_dict(f)) == names
    longer = dataclasses.replace(f, field_length_m=f.field_length_m + 2.0)
    assert longer.half_length_m == f.half_length_m + 1.0
    assert longer.wall_x_m == longer.half_length_m + f.goal_boundary_width_m
    for same in (pickle.loads(pickle.dumps(f)), copy.deepcopy(f)):
        assert same == f and hash(same) == hash(f)
        assert (same.half_length_m, same.wall_x_m, same.wall_y_m, same.their_goal) == (
            f.half_length_m, f.wall_x_m, f.wall_y_m, f.their_goal)
    with pytest.raises(dataclasses.FrozenInstanceError):
        f.wall_x_m = 0.0  # type: ignore[misc]
