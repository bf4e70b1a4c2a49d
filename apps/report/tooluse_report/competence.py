"""Competence on test goals: how close a condition's learners come to goals
they are given at checkpoints, without learning from them, answered by one
rule or more: `exploit` (the learner's own models, without exploration
noise) and `dataset` (the nearest of everything the trial did); a run's
competence.csv and competence.json, docs/run-outputs.md.

The unit pooled, drawn and tested is a goal set answered by one rule: per
trial, the median error over the set's goals at each checkpoint; per
condition, the median and the IQR (25th-75th percentile) of those per-trial
medians, per checkpoint; at the last checkpoint common to the pooled
trials, two-sided Mann-Whitney U tests between conditions on the per-trial
medians, of the exploration tests' pairs, Holm over the pairs of one unit.

Trials pool only what measured the same thing: a unit is a set's name, its
fingerprint (its goals) and the rule, so two sets of one name that differ
are reported apart, tagged, never pooled; a trial whose set was not
answered by a rule (competence.json's per-set answers) has no data for that
unit; and at a checkpoint only the trials evaluated at it pool. A trial
evaluated at checkpoints without the comparison's is left out of it, named."""

from __future__ import annotations

import json
import textwrap
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import tables
from .figures import DPI, SPACE_TITLES, colour_of, ordered_conditions, plt
from .runs import ReportError, Run, read_json

TABLE = "competence.csv"
EVALUATION = "competence.json"
COLUMNS = ["iteration", "set", "space", "goal", "answer", "error", "module", "tool"]
TEXT = ["set", "space", "answer", "module", "tool"]
# Goals and iterations are small non-negative integers: 18 digits always fit
# in an int64, so a longer one is refused rather than overflowing.
NON_NEGATIVE_INTEGER = r"[0-9]{1,18}"
# What each rule measures, said once per unit in report.md; a rule the
# report does not know is named as written.
RULES = {"exploit": "the learner's own models, without exploration noise",
         "dataset": "the nearest of everything the trial did (a nearest-neighbour model over "
                    "all its iterations), the authors' measure of their next study"}


@dataclass
class Evaluation:
    """One trial's competence: what was evaluated (competence.json) and the
    per-trial median error of each set and rule at each checkpoint (the rows
    themselves are not kept: a report reads hundreds of trials)."""
    run: Run
    config: dict
    sets: dict[str, dict]      # name -> its entry of competence.json's sets
    medians: pd.DataFrame      # set, answer, iteration, goals, median


def present(by_condition: dict[str, list[Run]]) -> bool:
    """Whether any trial holds competence files (else the report is what it
    was before competence was measured)."""
    return any((r.path / TABLE).exists() or (r.path / EVALUATION).exists()
               for rs in by_condition.values() for r in rs)


def load(run: Run) -> Evaluation | None:
    """The run's competence, checked; None when it has neither file. A file
    without the other, or a damaged one, is a ReportError naming it."""
    table, evaluation = run.path / TABLE, run.path / EVALUATION
    if not table.exists() and not evaluation.exists():
        return None
    if not evaluation.exists():
        raise ReportError(f"{evaluation}: cannot read the competence evaluation: no such file "
                          f"({TABLE} beside it says what was measured, not how)")
    if not table.exists():
        raise ReportError(f"{table}: cannot read the table: no such file ({EVALUATION} "
                          "beside it says it was measured)")
    config = read_json(evaluation, "the competence evaluation")
    sets = _check_evaluation(evaluation, config)
    rows = read_table(table, sets, config["evaluate_at"], int(run.config["iterations"]))
    g = rows.groupby(["set", "answer", "iteration"], sort=False)["error"]
    medians = pd.DataFrame({"goals": g.size(), "median": g.median()}).reset_index()
    return Evaluation(run=run, config=config, sets=sets, medians=medians)


def _check_evaluation(path: Path, config: dict) -> dict[str, dict]:
    """competence.json's keys the report reads: evaluate_at (iterations >= 0,
    increasing), answers (the rules asked for), sets (each a name, a space, a
    count, a fingerprint and the rules it was answered by, of those asked;
    names distinct) and not_evaluated (sentences; absent: none). Returns the
    sets by name."""
    def refuse(key: str, value, expected: str) -> ReportError:
        return ReportError(f"{path}: '{key}' is {json.dumps(value)}, expected {expected}")

    def count(value) -> bool:
        return isinstance(value, int) and not isinstance(value, bool) and value >= 0

    def rules(value) -> bool:
        return (isinstance(value, list) and all(isinstance(v, str) and v != "" for v in value)
                and len(set(value)) == len(value))

    at = config.get("evaluate_at")
    if (not isinstance(at, list) or not all(count(v) for v in at)
            or any(a >= b for a, b in zip(at, at[1:]))):
        raise refuse("evaluate_at", at, "a list of iterations >= 0 in increasing order")
    asked = config.get("answers")
    if not rules(asked):
        raise refuse("answers", asked, "a list of distinct answer rules")
    said = config.get("not_evaluated", [])
    if not isinstance(said, list) or not all(isinstance(v, str) for v in said):
        raise refuse("not_evaluated", said, "a list of sentences")
    listed = config.get("sets")
    if not isinstance(listed, list):
        raise refuse("sets", listed, "a list of goal sets")
    sets: dict[str, dict] = {}
    for k, entry in enumerate(listed):
        if not isinstance(entry, dict):
            raise refuse(f"sets[{k}]", entry, "an object")
        for key, ok, expected in (
                ("name", lambda v: isinstance(v, str) and v != "", "a name"),
                ("space", lambda v: isinstance(v, str) and v != "", "a space's name"),
                ("count", lambda v: count(v) and v > 0, "a number of goals >= 1"),
                ("fingerprint", lambda v: isinstance(v, str) and v != "", "a fingerprint"),
                ("answers", lambda v: rules(v) and set(v) <= set(asked),
                 f"a list of distinct rules of 'answers' ({', '.join(asked) or 'none'})")):
            if not ok(entry.get(key)):
                raise refuse(f"sets[{k}].{key}", entry.get(key), expected)
        if entry["name"] in sets:
            raise refuse(f"sets[{k}].name", entry["name"], "a name no other set has")
        sets[entry["name"]] = entry
    return sets


def _read(path: Path, dtype) -> pd.DataFrame:
    """competence.csv as pandas reads it with `dtype`, its header checked."""
    try:
        df = pd.read_csv(path, dtype=dtype, keep_default_na=False, skip_blank_lines=False)
    except (OSError, UnicodeDecodeError, pd.errors.ParserError,
            pd.errors.EmptyDataError) as e:
        # One line: pandas ends some of its messages with a line break.
        raise ReportError(f"{path}: cannot read the table: {' '.join(str(e).split())}")
    if len(df) and not isinstance(df.index, pd.RangeIndex):
        # pandas takes a first line with one field more than the header for
        # an index column, and would shift every value by one column.
        raise ReportError(f"{path}:2: more fields than the header's {len(df.columns)}")
    if list(df.columns) != COLUMNS:
        raise ReportError(f"{path}: unexpected header {list(df.columns)} (expected {COLUMNS})")
    return df


def _numbers_hold(df: pd.DataFrame) -> bool:
    """iteration and goal integers >= 0, error finite numbers >= 0 (as pandas
    parsed them: every value of a column of integers makes it int64)."""
    if len(df) == 0:
        return True
    ints = all(df[n].dtype == np.int64 and (df[n] >= 0).all() for n in ("iteration", "goal"))
    error = df["error"]
    return bool(ints and error.dtype.kind in "if" and np.isfinite(error).all()
                and (error >= 0).all())


def read_table(path: Path, sets: dict[str, dict], evaluate_at: list[int],
               iterations: int) -> pd.DataFrame:
    """competence.csv with its columns converted (iteration and goal int64,
    error float64, the others text), checked line by line against the
    format and against competence.json: each row's set one of its sets, in
    its space, answered by one of the set's rules, at one of its checkpoints;
    each (checkpoint, set, rule) with the set's goals 0..count-1 once each;
    every checkpoint up to the run's iterations there for every set and each
    of its rules (a set not asked by a rule, in not_evaluated, has none of
    its rows). A damaged line is named with its value."""
    df = _read(path, {name: str for name in TEXT})

    def refuse_at(bad: pd.Series, what, rows: pd.DataFrame = df) -> None:
        """The first line where `bad` holds, said by what(row)."""
        if bad.any():
            i = int(np.flatnonzero(bad.to_numpy())[0])  # the header is line 1
            raise ReportError(f"{path}:{i + 2}: {what(rows.iloc[i])}")

    if not _numbers_hold(df):
        # Read again as text, only when damaged: the value is then named as
        # the file has it.
        text = _read(path, str)
        for name in ("iteration", "goal"):
            refuse_at(~text[name].str.fullmatch(NON_NEGATIVE_INTEGER),
                      lambda r: f"column '{name}' holds a value that is not an integer >= 0 "
                                f"('{r[name]}')", text)
        error = pd.to_numeric(text["error"], errors="coerce")
        refuse_at(~np.isfinite(error), lambda r: "column 'error' holds a value that is not a "
                                                 f"finite number ('{r['error']}')", text)
        refuse_at(error < 0, lambda r: f"column 'error' holds a negative value ('{r['error']}'):"
                                       " an error is a distance, >= 0", text)
        raise ReportError(f"{path}: a number column holds a value out of the format "
                          "(docs/run-outputs.md)")  # what the checks above did not name
    df = df.astype({"iteration": np.int64, "goal": np.int64, "error": np.float64})
    refuse_at(~df["set"].isin(list(sets)),
              lambda r: f"set '{r['set']}' is not one of the sets of {EVALUATION} "
                        f"({', '.join(sets) or 'none'})")
    refuse_at(df["space"] != df["set"].map({n: s["space"] for n, s in sets.items()}),
              lambda r: f"set '{r['set']}' is in space '{r['space']}', {EVALUATION} puts it in "
                        f"'{sets[r['set']]['space']}'")
    answered = pd.MultiIndex.from_tuples([(n, a) for n, s in sets.items()
                                          for a in s["answers"]], names=["set", "answer"])
    refuse_at(pd.Series(~pd.MultiIndex.from_frame(df[["set", "answer"]]).isin(answered)),
              lambda r: f"answer '{r['answer']}' of set '{r['set']}' is not one of the set's "
                        f"answers in {EVALUATION} "
                        f"({', '.join(sets[r['set']]['answers']) or 'none'})")
    refuse_at(~df["iteration"].isin(evaluate_at),
              lambda r: f"iteration {r['iteration']} is not one of {EVALUATION}'s evaluate_at")
    refuse_at(df["goal"] >= df["set"].map({n: s["count"] for n, s in sets.items()}),
              lambda r: f"goal {r['goal']} of set '{r['set']}': the set has "
                        f"{sets[r['set']]['count']} goals ({EVALUATION}), 0.."
                        f"{sets[r['set']]['count'] - 1}")
    refuse_at(df.duplicated(["iteration", "set", "answer", "goal"]),
              lambda r: f"goal {r['goal']} of set '{r['set']}' ({r['answer']}) at iteration "
                        f"{r['iteration']} appears twice")
    # With no goal beyond the count and none twice, a complete checkpoint has
    # exactly `count` rows of the set.
    sizes = df.groupby(["iteration", "set", "answer"]).size()
    for iteration in [c for c in evaluate_at if c <= iterations]:
        for name, s in sets.items():
            for rule in s["answers"]:
                n = int(sizes.get((iteration, name, rule), 0))
                if n != s["count"]:
                    raise ReportError(f"{path}: iteration {iteration} holds {n} of the "
                                      f"{s['count']} goals of set '{name}' answered by "
                                      f"'{rule}' ({EVALUATION} lists the checkpoint and the "
                                      "set's answer)")
    return df


@dataclass
class GoalSet:
    """A goal set as the report tells sets apart: one name, one fingerprint
    (its goals); `label` tells it apart from others of its name."""
    name: str
    fingerprint: str
    space: str
    count: int
    label: str = ""


@dataclass
class Unit:
    """What the report pools, draws and tests: a goal set answered by one rule."""
    goal_set: GoalSet
    answer: str

    @property
    def label(self) -> str:
        return f"{self.goal_set.label} ({self.answer})"


def _goal_sets(evaluations: list[Evaluation]) -> dict[tuple, GoalSet]:
    """The distinct goal sets of the evaluations, in the order first met,
    labelled: the name, with its fingerprint's first digits where a name has
    several fingerprints."""
    found: dict[tuple, GoalSet] = {}
    for e in evaluations:
        for name, s in e.sets.items():
            key = (name, s["fingerprint"])
            if key not in found:
                found[key] = GoalSet(name, s["fingerprint"], s["space"], s["count"])
    for g in found.values():
        several = sum(1 for o in found.values() if o.name == g.name) > 1
        g.label = g.name + (f" [{g.fingerprint.split(':')[-1][:8]}]" if several else "")
    # The tables key on the label: two sets must never share one (fingerprints
    # alike in their first digits, a name like another's tagged one).
    labels = Counter(g.label for g in found.values())
    for k, g in enumerate(found.values()):
        if labels[g.label] > 1:
            g.label = f"{g.name} [{g.fingerprint}, #{k + 1}]"
    return found


def _units(evaluations: list[Evaluation], goal_sets: dict[tuple, GoalSet]) -> dict[tuple, Unit]:
    """Every (goal set, rule) some trial was evaluated on, by goal set (in the
    order first met) then rule (in the order the trials asked for them)."""
    rules: list[str] = []
    found: dict[tuple, Unit] = {}
    for e in evaluations:
        rules += [r for r in e.config["answers"] if r not in rules]
        for name, s in e.sets.items():
            for rule in s["answers"]:
                found.setdefault(_key(e, name, rule),
                                 Unit(goal_sets[(name, s["fingerprint"])], rule))
    order = list(goal_sets.values())
    return dict(sorted(found.items(), key=lambda kv: (order.index(kv[1].goal_set),
                                                       rules.index(kv[1].answer))))


def _key(e: Evaluation, name: str, rule: str) -> tuple:
    return (name, e.sets[name]["fingerprint"], rule)


def _trial(e: Evaluation, condition: str) -> str:
    return f"{e.run.path} ({condition}, seed {e.run.seed})"


def _checkpoint(per_trial: pd.DataFrame) -> int:
    """The comparison's checkpoint: the last checkpoint most trials reached
    (ties: the later); the trials that were evaluated at it pool."""
    last = per_trial.groupby("trial")["iteration"].max()
    counts = Counter(last.tolist())
    return max(counts, key=lambda c: (counts[c], c))


def _fmt(v: float) -> str:
    return format(v, ".3g")


def _spread(values) -> dict:
    """The median and the IQR (numpy's linear percentiles, as pandas' quantile)."""
    q25, median, q75 = np.percentile(np.asarray(values, float), [25, 50, 75])
    return {"median": float(median), "q25": float(q25), "q75": float(q75)}


def _rows_of(frame: pd.DataFrame, unit: Unit) -> pd.DataFrame:
    return frame[(frame["set"] == unit.goal_set.label) & (frame["answer"] == unit.answer)]


def _per_trial(label: str, conds: list[str], evaluations: dict[str, list[Evaluation]],
               units: dict[tuple, Unit]) -> pd.DataFrame:
    """One row per trial, unit and checkpoint: the median error over the set's goals."""
    rows = []
    for c in conds:
        for e in evaluations[c]:
            for (name, rule), m in e.medians.groupby(["set", "answer"], sort=False):
                u = units[_key(e, name, rule)]
                m = m.sort_values("iteration")
                rows += [{"setting": label, "condition": c, "seed": e.run.seed,
                          "trial": str(e.run.path), "set": u.goal_set.label, "answer": rule,
                          "space": u.goal_set.space, "iteration": int(it), "goals": int(n),
                          "median": float(v)}
                         for it, n, v in zip(m["iteration"], m["goals"], m["median"])]
    return pd.DataFrame(rows, columns=["setting", "condition", "seed", "trial", "set", "answer",
                                       "space", "iteration", "goals", "median"])


def _curves(label: str, per_trial: pd.DataFrame, conds: list[str],
            units: dict[tuple, Unit]) -> pd.DataFrame:
    """Per unit, condition and checkpoint: the trials evaluated there and the
    median and IQR of their per-trial medians."""
    rows = []
    for u in units.values():
        mine = _rows_of(per_trial, u)
        for c in conds:
            for it, v in mine[mine["condition"] == c].groupby("iteration")["median"]:
                rows.append({"setting": label, "condition": c, "set": u.goal_set.label,
                             "answer": u.answer, "space": u.goal_set.space,
                             "iteration": int(it), "trials": len(v), **_spread(v)})
    return pd.DataFrame(rows, columns=["setting", "condition", "set", "answer", "space",
                                       "iteration", "trials", "median", "q25", "q75"])


def _apart(goal_sets: dict[tuple, GoalSet], conds: list[str],
           evaluations: dict[str, list[Evaluation]], per_trial: pd.DataFrame) -> list[str]:
    """The trials whose goal set of a name is not the one most trials of that
    name had (by any rule): a sentence each, saying under which label they
    are reported."""
    lines = []
    trials = per_trial.groupby("set")["trial"].nunique()
    for g in goal_sets.values():
        same_name = [o for o in goal_sets.values() if o.name == g.name]
        main = max(same_name, key=lambda o: trials.get(o.label, 0))  # the first of the largest
        if g is main:
            continue
        for c in conds:
            for e in evaluations[c]:
                if g.name in e.sets and e.sets[g.name]["fingerprint"] == g.fingerprint:
                    lines.append(f"{_trial(e, c)}: its goal set '{g.name}' ({g.fingerprint}) is "
                                 f"not that of the other {trials.get(main.label, 0)} trial(s) "
                                 f"({main.fingerprint}): reported apart, as `{g.label}`")
    return lines


def _rule(rule: str) -> str:
    return f"{rule}: {RULES[rule]}" if rule in RULES else f"answered by '{rule}'"


def section(label: str, slug: str, by_condition: dict[str, list[Run]], out: Path,
            fig_dir: Path, choice: dict | None) -> tuple[list[str], dict[str, pd.DataFrame],
                                                         list[str]]:
    """The setting's competence part: report.md's lines, its tables
    (competence_per_trial, competence_curves, competence_final,
    competence_tests) and the notes for stderr (the trials left out of a
    comparison, the sets reported apart)."""
    conds = ordered_conditions(by_condition)
    evaluations = {c: [e for e in (load(r) for r in by_condition[c]) if e is not None]
                   for c in conds}
    everyone = [e for c in conds for e in evaluations[c]]
    goal_sets = _goal_sets(everyone)
    units = _units(everyone, goal_sets)
    md = ["### Competence on test goals", "",
          "At each checkpoint of a trial (main iterations done; 0: right after the bootstrap) "
          "the learner was given every goal of each test set and answered it by each rule "
          "asked for, without learning from it; its error is the distance between the goal "
          "and what it reached, in the goal's space. **Lower error is better.** A unit is a "
          "goal set answered by one rule. Per trial, the median error over the set's goals; "
          "per condition, the median and the IQR (25th-75th percentile) of these per-trial "
          "medians. A checkpoint pools the trials evaluated at it on the same set (the same "
          "goals) by the same rule.", "",
          "Trials with competence data: " + ", ".join(
              f"{c} {len(evaluations[c])} of {len(by_condition[c])}" for c in conds) + ".", ""]
    per_trial = _per_trial(label, conds, evaluations, units)
    # A unit no trial was evaluated on (at no checkpoint up to its iterations) has nothing to show.
    units = {k: u for k, u in units.items() if len(_rows_of(per_trial, u))}
    unasked = Counter((c, why) for c in conds for e in evaluations[c]
                      for why in e.config.get("not_evaluated", []))
    if unasked:
        md += [f"Not asked ({EVALUATION}'s `not_evaluated`):", ""] + [
            f"- {c}, {n} of {len(by_condition[c])} trial{'s' if n > 1 else ''}: {why}"
            for (c, why), n in unasked.items()] + [""]
    if not units:
        return md + ["No goal set was evaluated at any checkpoint.", ""], {}, []
    have = per_trial.groupby(["set", "answer", "condition"])["trial"].nunique()
    md += ["Units (a goal set, answered by one rule):", ""]
    for u in units.values():
        g = u.goal_set
        md.append(f"- `{u.label}`: {g.count} goal{'s' if g.count > 1 else ''} in `{g.space}` "
                  f"(`{g.fingerprint}`); {_rule(u.answer)}. Trials with data: " + ", ".join(
                      f"{c} {int(have.get((g.label, u.answer, c), 0))} of "
                      f"{len(by_condition[c])}" for c in conds) + ".")
    md.append("")
    curves = _curves(label, per_trial, conds, units)
    fig = fig_dir / f"competence-{slug}.png"
    figure(curves, list(units.values()), fig, f"Competence on test goals ({label})")
    md += [f"![Competence]({fig.relative_to(out)})", "",
           "Median over trials of the per-trial median error, with the IQR as a band; a panel "
           "per unit (a row per goal set, a column per rule), a curve per condition "
           "(`competence_curves.csv`; each trial's medians: `competence_per_trial.csv`).", ""]

    finals, tests, left_out, hows = [], [], [], []
    for u in units.values():
        g = u.goal_set
        rows = _rows_of(per_trial, u)
        at = _checkpoint(rows)
        pooled = rows[rows["iteration"] == at]
        for trial, mine in rows[~rows["trial"].isin(pooled["trial"])].groupby("trial",
                                                                              sort=False):
            left_out.append(f"{trial} ({mine['condition'].iloc[0]}, seed "
                            f"{mine['seed'].iloc[0]}): `{u.label}` evaluated at "
                            f"{', '.join(map(str, mine['iteration']))}, not at {at}: left "
                            "out of its comparison")
        values = {c: pooled[pooled["condition"] == c]["median"].tolist()
                  for c in conds if (pooled["condition"] == c).any()}
        finals += [{"setting": label, "set": g.label, "answer": u.answer, "space": g.space,
                    "iteration": at, "condition": c, "trials": len(v), **_spread(v)}
                   for c, v in values.items()]
        pairs, how = _pairs(list(values), conds, choice or {})
        if len(values) > 1 and how not in hows:  # a unit of one condition has no pairs to say
            hows.append(how)
        t = tables.mann_whitney_table({u.label: values}, pairs, scale=1.0)
        if not t.empty:
            t = t.drop(columns=["space"])
            for k, (name, value) in enumerate([("setting", label), ("set", g.label),
                                               ("answer", u.answer), ("space", g.space),
                                               ("iteration", at)]):
                t.insert(k, name, value)
            tests.append(t)
    final = pd.DataFrame(finals, columns=["setting", "set", "answer", "space", "iteration",
                                          "condition", "trials", "median", "q25", "q75"])
    test_table = pd.concat(tests, ignore_index=True) if tests else pd.DataFrame()

    md += ["At the last checkpoint common to the pooled trials (of each unit, the last "
           "checkpoint most of its trials reached), each condition's median error over its "
           "trials [IQR] (`competence_final.csv`):", ""]
    shown = final.assign(**{"median [IQR]": [f"{_fmt(m)} [{_fmt(a)}, {_fmt(b)}]" for m, a, b in
                                             zip(final["median"], final["q25"], final["q75"])]})
    md += [tables.markdown(shown[["set", "answer", "space", "iteration", "condition", "trials",
                                  "median [IQR]"]]), ""]
    if not test_table.empty:
        md += ["Mann-Whitney U tests of the per-trial median errors at that checkpoint "
               f"(`competence_tests.csv`). Pairs: {'; '.join(hows)}. Two-sided, "
               "`scipy.stats.mannwhitneyu(a, b, alternative='two-sided')`, as for the "
               "exploration; `p_holm`: Holm-adjusted over the pairs of one unit. `median_a`, "
               "`median_b`: median errors (lower is better). `rank_biserial` = 2U/(n_a n_b) - 1: "
               "-1 when every trial of a erred less than every trial of b (a better), +1 when "
               "every one erred more.", "",
               tables.markdown(test_table.drop(columns=["setting"])), ""]
    elif sum(1 for c in conds if evaluations[c]) > 1:
        md += [f"Mann-Whitney U tests: pairs {'; '.join(hows)}: none could be tested." if hows
               else "Mann-Whitney U tests: none, no unit (goal set and rule) was evaluated in "
                    "two conditions.", ""]
    not_pooled = _apart(goal_sets, conds, evaluations, per_trial) + left_out
    if not_pooled:
        md += ["Not pooled:", ""] + [f"- {line}" for line in not_pooled] + [""]
    return md, {"competence_per_trial": per_trial, "competence_curves": curves,
                "competence_final": final, "competence_tests": test_table}, [
        f"competence ({label}): {line}" for line in not_pooled]


def _pairs(here: list[str], conds: list[str], choice: dict) -> tuple[list[tuple[str, str]], str]:
    """The exploration tests' pairs (tables.choose_pairs) among the conditions
    with competence data at the checkpoint, and a sentence saying which."""
    reference, given = choice.get("reference"), choice.get("pairs")
    pairs, how = tables.choose_pairs(here, reference, given)
    if given:
        whole = len(pairs) == len({frozenset(p) for p in given})
        how = "the pairs given (--pairs)" + ("" if whole else ", those whose two conditions "
                                             "have competence data at the checkpoint")
    elif reference is not None and reference in conds and reference not in here:
        how = (f"every condition against {reference} (--reference), whose trials have no "
               "competence data at the checkpoint")
    return pairs, how


def figure(curves: pd.DataFrame, units: list[Unit], path: Path, title: str) -> None:
    """A row per goal set, a column per rule, a panel per unit: the median
    over trials of the per-trial median error against iterations, one line
    per condition with its IQR as a band. A set not answered by a rule has
    no panel there."""
    sets = list(dict.fromkeys(u.goal_set.label for u in units))
    rules = list(dict.fromkeys(u.answer for u in units))
    # A row shares its y axis: the rules' errors on one set side by side.
    fig, axes = plt.subplots(len(sets), len(rules), figsize=(4.4 * len(rules), 3.2 * len(sets)),
                             squeeze=False, sharey="row")
    drawn = {(u.goal_set.label, u.answer): u for u in units}
    for i, set_label in enumerate(sets):
        for j, rule in enumerate(rules):
            ax = axes[i][j]
            u = drawn.get((set_label, rule))
            if u is None:
                fig.delaxes(ax)
                continue
            rows = curves[(curves["set"] == set_label) & (curves["answer"] == rule)]
            for cond in ordered_conditions(set(rows["condition"])):
                c = rows[rows["condition"] == cond].sort_values("iteration")
                colour = colour_of(cond)
                # Markers: the checkpoints are few, and a line between two hides where they are.
                ax.plot(c["iteration"], c["median"], label=cond, color=colour, lw=1.6,
                        marker="o", ms=3)
                ax.fill_between(c["iteration"], c["q25"], c["q75"], color=colour, alpha=0.18,
                                lw=0)
            ax.set_title(f"{u.label}: {SPACE_TITLES.get(u.goal_set.space, u.goal_set.space)}",
                         fontsize=9)
            ax.set_xlabel("iterations")
            ax.set_ylim(bottom=0)
            ax.grid(alpha=0.3)
            ax.ticklabel_format(axis="x", style="sci", scilimits=(3, 3))
            if not any(drawn.get((set_label, r)) for r in rules[:j]):
                ax.set_ylabel("median error (lower is better)")
                ax.tick_params(labelleft=True)
    max(fig.axes, key=lambda ax: len(ax.get_lines())).legend(loc="best", fontsize=8)
    # Wrapped to the figure's width: a single column (one rule) is narrower
    # than a setting's label.
    fig.suptitle(textwrap.fill(title, width=int(13 * 4.4 * len(rules))), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
