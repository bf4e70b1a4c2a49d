"""The claims of the draft's Results section, each checked against the
statistics of the report: a verdict, and the tests that decide it."""

from __future__ import annotations

import math
from dataclasses import dataclass

import pandas as pd

ALPHA = 0.05  # on Holm-adjusted p-values


@dataclass(frozen=True)
class Comparison:
    space: str
    a: str
    b: str
    expected: str  # ">" a explores more than b, "<" less, "~" no significant difference


@dataclass(frozen=True)
class Claim:
    text: str
    comparisons: tuple[Comparison, ...]


def _cmp(spaces, a, b, expected):
    return tuple(Comparison(s, a, b, expected) for s in spaces)


OTHERS = ("stick1", "stick2", "object", "boxes")
ALL = ("hand",) + OTHERS
CLAIMS = [
    Claim("H0-MB quickly explores S_Hand but explores badly the other sensory spaces, "
          "compared to the other conditions",
          sum((_cmp(("hand",), "H0-MB", c, ">") + _cmp(OTHERS, "H0-MB", c, "<")
               for c in ("H0-GB", "H0-TR", "H1", "H1-GR", "H1-CL")), ())),
    Claim("H0-GB and H0-TR have similar exploration results",
          _cmp(ALL, "H0-GB", "H0-TR", "~")),
    Claim("H1-GR explores S_Hand, S_Stick1 and S_Stick2 less than H0-GB and H0-TR, but "
          "S_Object and S_Boxes more",
          sum((_cmp(("hand", "stick1", "stick2"), "H1-GR", c, "<") +
               _cmp(("object", "boxes"), "H1-GR", c, ">") for c in ("H0-GB", "H0-TR")), ())),
    Claim("H1-GR explores all spaces less than H1", _cmp(ALL, "H1", "H1-GR", ">")),
    Claim("H1 explores S_Hand less than H0-GB and H0-TR, S_Stick1 and S_Stick2 similarly, "
          "S_Object and S_Boxes more",
          sum((_cmp(("hand",), "H1", c, "<") + _cmp(("stick1", "stick2"), "H1", c, "~") +
               _cmp(("object", "boxes"), "H1", c, ">") for c in ("H0-GB", "H0-TR")), ())),
]


def _lookup(tests: pd.DataFrame, c: Comparison):
    """The test row for (space, a, b) in either orientation; returns (row, flipped)."""
    for a, b, flipped in ((c.a, c.b, False), (c.b, c.a, True)):
        rows = tests[(tests["space"] == c.space) & (tests["a"] == a) & (tests["b"] == b)]
        if len(rows):
            return rows.iloc[0], flipped
    return None, False


def _outcome(row, flipped) -> str:
    """'>' (a explores more), '<' or '~' (no significant difference at ALPHA after Holm)."""
    if row["p_holm"] >= ALPHA or row["rank_biserial"] == 0:
        return "~"
    more = row["rank_biserial"] > 0
    return ("<" if more else ">") if flipped else (">" if more else "<")


def check(tests: pd.DataFrame) -> pd.DataFrame:
    """One row per claim: verdict (holds / partly / does not hold / not tested)
    and how many of its comparisons came out as expected."""
    rows = []
    for claim in CLAIMS:
        results = []
        for c in claim.comparisons:
            row, flipped = _lookup(tests, c)
            if row is None:
                continue
            got = _outcome(row, flipped)
            results.append((c, got, row["p_holm"]))
        if not results:
            verdict = "not tested (conditions missing)"
        else:
            ok = sum(got == c.expected for c, got, _ in results)
            verdict = ("holds" if ok == len(results) else
                       "does not hold" if ok == 0 else "partly")
        failures = "; ".join(
            f"{c.space}: {c.a} {got} {c.b} (expected {c.expected}, Holm p={p:.2g})"
            for c, got, p in results if got != c.expected)
        rows.append({"claim": claim.text, "verdict": verdict,
                     "as expected": f"{sum(g == c.expected for c, g, _ in results)}/"
                                    f"{len(results)}",
                     "not as expected": failures})
    return pd.DataFrame(rows)
