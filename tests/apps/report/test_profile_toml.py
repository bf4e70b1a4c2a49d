"""profile_toml.py: a profile's TOML text from the values config.json records."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import pytest

from tooluse_report import profile_toml

ASSETS = Path(__file__).resolve().parents[3] / "assets"
PROFILES = sorted(ASSETS.glob("profiles/*.toml")) + sorted(ASSETS.glob("examples/scenes/*.toml"))


def as_recorded(value):
    """The values as config.json records them: every number a double."""
    if isinstance(value, dict):
        return {k: as_recorded(v) for k, v in value.items()}
    if isinstance(value, list):
        return [as_recorded(v) for v in value]
    if isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    return value


@pytest.mark.parametrize("path", PROFILES, ids=lambda p: p.name)
def test_a_shipped_profile_is_written_again_with_its_values(path):
    values = tomllib.loads(path.read_text())
    text = profile_toml.profile_text(as_recorded(values))
    again = tomllib.loads(text)
    assert again == values  # numerically: 50 == 50.0
    # The counts the reader wants as integers are integers again.
    assert isinstance(again["environment"]["dmp"]["steps"], int)


def test_tables_arrays_of_tables_and_odd_keys():
    values = {"a": 1.0, "b": {"c": [0.5, -2.0], "d e": "x\"y", "f": True},
              "g": [{"h": 1.0, "i": {"j": []}}, {"h": 2.5}]}
    text = profile_toml.profile_text(values)
    assert text == ('a = 1\n[b]\nc = [0.5, -2]\n"d e" = "x\\"y"\nf = true\n'
                    "[[g]]\nh = 1\n[g.i]\nj = []\n[[g]]\nh = 2.5\n")
    assert tomllib.loads(text) == values


@pytest.mark.parametrize("values", [[1], {"a": math.nan}, {"a": None}, {"a": [{"b": None}]}])
def test_what_is_not_a_profile_is_refused(values):
    with pytest.raises(ValueError):
        profile_toml.profile_text(values)
