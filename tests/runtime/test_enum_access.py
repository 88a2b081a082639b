"""Enum member reads made plain on Python 3.11 (``workbench.enum_access``): every kind of member
still reads, compares, pickles and fails as before."""

from __future__ import annotations

import enum
import pickle
import sys

import pytest

import workbench  # noqa: F401 - what applies the change


class State(enum.Enum):
    IDLE = "idle"
    BUSY = "busy"
    value = "clash"  # a member named like an Enum attribute (kept behind enum.property)


class Bits(enum.Flag):
    A = 1
    B = 2


class Level(enum.IntEnum):
    LOW = 1


def test_members_read_as_before() -> None:
    assert State.IDLE is State("idle") is State["IDLE"] and State.IDLE.name == "IDLE"
    assert State.value.value == "clash" and State("clash") is State.value
    assert Bits(3) == Bits.A | Bits.B and Level.LOW == 1 and Level.LOW + 1 == 2
    assert pickle.loads(pickle.dumps(State.BUSY)) is State.BUSY
    assert list(State) == [State.IDLE, State.BUSY, State.value]
    with pytest.raises(AttributeError):
        State.MISSING  # noqa: B018 - the read is the test
    assert not hasattr(State, "_missing_member_")


@pytest.mark.skipif(sys.version_info[:2] != (3, 11), reason="only 3.11 has the slow __getattr__")
def test_the_slow_hook_is_gone_on_3_11() -> None:
    assert "__getattr__" not in enum.EnumType.__dict__
