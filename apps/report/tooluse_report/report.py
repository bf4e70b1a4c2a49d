"""`tooluse report DIR [--out REPORT]`: reads every run under DIR and writes
REPORT/report.md with its figures and tables (default REPORT = DIR/report)."""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np
import pandas as pd

from . import authors, claims, competence, figures, profile_toml, scene, tables
from .output import ReportOutput
from .runs import (SPACES, ReportError, Run, check_number, find_runs, fingerprint,
                   group_by_setting, median_trial, read_json, scene_of, seeds_text)

def _slug(label: str) -> str:
    return "".join(ch if ch.isalnum() else "-" for ch in label).strip("-").lower()


def _render_scene(tooluse: str | None, profile: str, path: Path) -> str | None:
    """Fig. 1 through the renderer; returns an error text if it cannot."""
    if not tooluse:
        return "no tooluse binary given (--tooluse)"
    cmd = [tooluse, "render", "--profile", profile, "--step", "rest", "--output", str(path)]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except OSError as e:
        return f"{' '.join(cmd)}: {e}"
    if done.returncode != 0:
        return f"{' '.join(cmd)}: {done.stderr.strip()}"
    return None


def _provenance(runs: list[Run], root: Path) -> list[str]:
    lines = []
    for manifest in sorted(root.rglob("sweep.json")):
        m = read_json(manifest, "the sweep's manifest")
        check_number(manifest, m, "wall_seconds", nullable=False)
        where = manifest.parent.relative_to(root)
        lines.append(f"- sweep `{where}`: `{m.get('command', '?')}`")
        facts = [f"{k.replace('_', ' ')} {m[k]}" for k in ("version", "host", "jobs", "started",
                                                           "finished") if k in m]
        if "wall_seconds" in m:
            facts.append(f"wall time {float(m['wall_seconds']):.0f} s")
        lines.append("  (" + ", ".join(facts) + ")")
    versions = sorted({str(r.provenance.get("version", "?")) for r in runs})
    hosts = sorted({str(r.provenance.get("host", "?")) for r in runs})
    seconds = sum(float(r.provenance.get("seconds", 0) or 0) for r in runs)
    lines.append(f"- runs: {len(runs)}; tooluse version(s): {', '.join(versions)}; "
                 f"host(s): {', '.join(hosts)}")
    lines.append(f"- trial compute time, summed over runs: {seconds:.1f} s")
    return lines


def _default_assets() -> Path:
    """The assets beside an installed report (<prefix>/share/tooluse/assets), else
    the source tree's; $TOOLUSE_ASSETS wins, as for the tooluse command."""
    if os.environ.get("TOOLUSE_ASSETS"):
        return Path(os.environ["TOOLUSE_ASSETS"])
    here = Path(__file__).resolve()
    for candidate in (here.parents[2] / "assets", here.parents[3] / "assets"):
        if (candidate / "profiles").is_dir():
            return candidate
    return here.parents[3] / "assets"


def _tests_and_claims(tests: pd.DataFrame, out_tables: dict[str, pd.DataFrame],
                      how: str) -> list[str]:
    """The U tests of the chosen pairs and the draft's claims (when any of
    its pairs is present)."""
    md = tables.tests_markdown(tests, how)

    verdicts = claims.check(tests)
    if not verdicts["verdict"].str.startswith("not tested").all():
        out_tables["claims"] = verdicts
        md += ["### The draft's claims, tested", "",
               "Each claim of the draft's Results section as comparisons of final exploration; "
               f"a comparison is as expected when its Holm-adjusted p < {claims.ALPHA} in the "
               "expected direction (or, for 'similar', when it is not significant). With few "
               "trials the tests have little power: 'similar' then holds by default.", "",
               tables.markdown(verdicts), ""]

    return md


def _authors_section(label: str, slug: str, by_condition: dict[str, list[Run]],
                     reference: pd.DataFrame, conditions: list[str], out: Path,
                     fig_dir: Path) -> tuple[list[str], dict[str, pd.DataFrame], dict]:
    t0 = time.time()
    table, moved, samples = authors.compare(by_condition, reference, conditions)
    if table.empty:
        first = int(reference["iteration"].min())
        return ["### Comparison with the authors' runs (January 2016)", "",
                f"Not made: every run is shorter than the authors' first checkpoint ({first} "
                "iterations).", ""], {}, {}
    path = fig_dir / f"authors-{slug}.png"
    authors.figure(samples, reference, path, f"Object cells, ours beside the authors' ({label})")
    md = ["### Comparison with the authors' runs (January 2016)", "",
          "Their 100 trials per condition (`assets/reference/authors-2016`, rebuilt from their "
          "published data) against ours, at each of their checkpoints up to our N. Object "
          "cells: median [IQR]; `percentile`: where our median falls among their trials "
          "(`scipy.stats.percentileofscore`, kind 'mean'); two-sided Mann-Whitney U test of "
          "our trials against theirs, Holm-adjusted over the checkpoints of a condition.", ""]
    shown = table.assign(ours=[f"{m:.0f} [{q}]" for m, q in zip(table["median"], table["iqr"])],
                         authors=[f"{m:.0f} [{q}]" for m, q in
                                  zip(table["median_authors"], table["iqr_authors"])])
    md += [tables.markdown(shown[["condition", "iteration", "n", "ours", "n_authors", "authors",
                                  "percentile", "inside_iqr", "U", "p", "p_holm",
                                  "stars_holm"]], ".3g"), ""]
    if path.exists():
        md += [f"![authors]({path.relative_to(out)})", ""]
    if not moved.empty:
        md += ["Share of trials that had moved the object (any movement after the bootstrap "
               "that left it away from rest) by each iteration, ours and theirs; two-sided "
               "Fisher exact test (`scipy.stats.fisher_exact`).", "",
               tables.markdown(moved, ".3g"), ""]
    d = authors.distance(table)
    md += [f"Distance over the {d['rows']} rows: mean |percentile - 50| = "
           f"{d['mean_abs_percentile_gap']:.1f}; our median inside their IQR in "
           f"{d['inside_iqr']}; different at Holm p < 0.05 in {d['differ_holm_005']}. "
           f"(Computed in {time.time() - t0:.1f} s.)", ""]
    return md, {"authors_object_cells": table, "authors_moved_by": moved}, d


def _conditions_table(by_condition: dict[str, list[Run]], conds: list[str]) -> list[str]:
    """What each condition is, from its runs' config.json: the description,
    its file (a user's) or built-in, what it is (the fingerprint that tells
    two conditions of one name apart), its modules, the keys of its own
    [learning] table, its trials and their seeds."""
    rows = ["| condition | description | modules | own learning keys | trials | seeds |",
            "|---|---|---|---|---|---|"]
    for c in conds:
        config = by_condition[c][0].config
        text = str(config.get("condition_description", "")).replace("|", "\\|")
        if config.get("condition_file"):
            text += f" (file `{config['condition_file']}`)"
        fp = config.get("condition_fingerprint")
        if isinstance(fp, str):
            text += f" `{fp.split(':')[-1][:8]}`"
        arch = config.get("architecture")
        modules = ", ".join(f"{m['name']}: {m['input']} -> {m['output']}"
                            for m in arch["modules"]) if isinstance(arch, dict) else "built-in"
        own = config.get("condition_learning") or {}
        own_text = ", ".join(f"{k} = {json.dumps(v)}" for k, v in own.items()) if own else ""
        rows.append(f"| {c} | {text} | {modules} | {own_text.replace('|', '/')} | "
                    f"{len(by_condition[c])} | {seeds_text(r.seed for r in by_condition[c])} |")
    return rows + [""]


def _competence_and_counts(label: str, slug: str, by_condition: dict[str, list[Run]], out: Path,
                           fig_dir: Path, choice: dict | None, notes: list[str] | None,
                           out_tables: dict[str, pd.DataFrame],
                           tools: tuple | None = ("stick1", "stick2")) -> list[str]:
    """The competence part (where trials measured it) and the babbling and
    tool-choice counts, of any scene; their tables into `out_tables`.
    `tools`: the producers counted (None: every one chosen)."""
    md: list[str] = []
    # Only where trials measured it: a sweep without competence files is
    # reported as it was before competence was measured.
    if competence.present(by_condition):
        section, tabs, said = competence.section(label, slug, by_condition, out, fig_dir,
                                                 choice)
        md += section
        out_tables.update(tabs)
        if notes is not None:
            notes += said

    babbling = tables.babbling_counts(by_condition)
    tool_counts = tables.tool_counts(by_condition, tools)
    out_tables["babbling_counts"] = babbling
    out_tables["tool_counts"] = tool_counts
    if not babbling.empty:
        md += ["### How often each module babbled (mean per trial)", "",
               tables.markdown(babbling, ".1f"), ""]
    if not tool_counts.empty:
        md += ["### Tool choices (mean per trial)", "", tables.markdown(tool_counts, ".1f"), ""]
    return md


def _scene_section(label: str, slug: str, by_condition: dict[str, list[Run]], out: Path,
                   fig_dir: Path, choice: dict | None, notes: list[str] | None,
                   picture: tuple) -> tuple[list[str], dict[str, pd.DataFrame]]:
    """The rest of a setting's section in a scene of its own (scene.py):
    `picture`, report.md's link to the scene at rest, or None and why not."""
    link, why = picture
    md = ([f"![the scene]({link})", "", "The scene at rest (`tooluse render`, from the values "
           "config.json records).", ""] if link else [f"(The scene is not rendered: {why})", ""])
    section, out_tables = scene.section(label, slug, by_condition, out, fig_dir, choice)
    md += section
    md += _competence_and_counts(label, slug, by_condition, out, fig_dir, choice, notes,
                                 out_tables, tools=None)
    return md, out_tables


def _section(label: str, by_condition: dict[str, list[Run]], out: Path, fig_dir: Path,
             profile: str = "", reference: pd.DataFrame | None = None,
             choice: dict | None = None, notes: list[str] | None = None,
             picture: tuple = (None, None)) -> tuple[list[str], dict[str, pd.DataFrame]]:
    """One setting's section. `choice`: the pairs to test (--reference,
    --pairs), else the draft's where its conditions ran, and all others.
    What the user must hear of on stderr is added to `notes`. A setting of
    another scene than the study's is reported by _scene_section (`picture`:
    report.md's link to the scene at rest, or None and why not)."""
    slug = _slug(label)
    md = [f"## {label}", ""]
    conds = figures.ordered_conditions(by_condition)
    trials = {c: len(by_condition[c]) for c in conds}
    seeds = [r.seed for rs in by_condition.values() for r in rs]
    md.append("Conditions and trials: " + ", ".join(f"{c} x {trials[c]}" for c in conds) +
              f". Seeds: {seeds_text(seeds)}.")
    md.append("")
    md += _conditions_table(by_condition, conds)
    if not by_condition[conds[0]][0].classic:  # a setting is of one scene
        section, out_tables = _scene_section(label, slug, by_condition, out, fig_dir, choice,
                                             notes, picture)
        return md + section, out_tables
    spaces = tables.spaces_of(by_condition)
    others = [sp for sp in spaces if sp not in SPACES]

    fig3 = fig_dir / f"fig3-{slug}.png"
    figures.fig3_exploration(by_condition, fig3, label, spaces)
    bootstraps = sorted({int(r.config.get("bootstrap_iterations", 100))
                         for rs in by_condition.values() for r in rs})
    md += ["### Fig. 3: exploration of each sensory space", "",
           "Mean over trials with a band of one standard deviation; one curve per condition. "
           "Iterations count after the " + "/".join(map(str, bootstraps)) +
           " bootstrap iterations of motor babbling." +
           (" After the study's five spaces, the conditions' other goal spaces ("
            + ", ".join(f"`{sp}`" for sp in others) + "), each on its own grid "
            "(`exploration_grids` in config.json; docs/model.md §6.4), with the conditions "
            "that babble in it." if others else ""), "",
           f"![Fig. 3]({fig3.relative_to(out)})", ""]

    out_tables: dict[str, pd.DataFrame] = {}
    summary = tables.exploration_summary(by_condition, spaces)
    out_tables["exploration_final"] = summary
    md += ["### Final exploration (% of cells)", "",
           "Mean, standard deviation and median over trials, at the last measurement row.", ""]
    wide = pd.DataFrame({"condition": conds})
    for space in spaces:
        cells = []
        for cond in conds:
            r = summary[(summary["condition"] == cond) & (summary["space"] == space)]
            cells.append(f"{r.iloc[0]['mean']:.3g} ± {r.iloc[0]['std']:.2g} "
                         f"({r.iloc[0]['median']:.3g})" if len(r) else "")
        wide[space] = cells
    wide["trials"] = [trials[c] for c in conds]
    md.append("Each cell: mean ± std (median) over trials, in % of the space's cells; empty "
              "where a condition has no such goal space.")
    for space in others:
        apart = tables.other_grids(by_condition, space)
        if apart:
            md.append(f"`{space}`: left empty for {', '.join(apart)}, whose trials measured it "
                      "on another grid (or not all of them measured it): their cells are not "
                      "those of the others.")
    md.append("")
    md.append(tables.markdown(wide))
    md.append("")

    choice = choice or {}
    pairs, how = tables.choose_pairs(conds, choice.get("reference"), choice.get("pairs"))
    tests = tables.condition_tests(by_condition, pairs, spaces)
    out_tables["mann_whitney"] = tests
    if not tests.empty:
        md += _tests_and_claims(tests, out_tables, how)
    elif len(conds) > 1:
        md += ["### Mann-Whitney U tests (final exploration)", "",
               f"Pairs: {how}: none could be tested.", ""]

    covered = authors.applies(profile, by_condition, reference) if reference is not None else []
    if covered:
        section, tabs, d = _authors_section(label, slug, by_condition, reference,
                                            figures.ordered_conditions(covered), out, fig_dir)
        md += section
        uncovered = authors.without_reference(by_condition, reference)
        if uncovered:
            one = len(uncovered) == 1
            md += ["Not compared: " + ", ".join(uncovered) + ": the authors' published data "
                   f"hold no runs of {'this condition' if one else 'these conditions'} (their "
                   f"saved configurations name {'it' if one else 'them'}, their results do "
                   "not).", ""]
        out_tables.update(tabs)
        if d:
            out_tables["authors_distance"] = pd.DataFrame([d])

    md += _competence_and_counts(label, slug, by_condition, out, fig_dir, choice, notes,
                                 out_tables)

    # Figs. 4 and 5 and the waves: one trial each, by a stated rule.
    medians = {c: median_trial(by_condition[c]) for c in conds}
    rule = ("the trial whose final object-space exploration is the median of its condition "
            "(the lower median for an even number of trials; ties: smaller seed)")
    # The draft's conditions where they ran; else the hierarchies of the sweep
    # (the authors' names, a user's condition).
    hierarchies = [c for c in conds if by_condition[c][0].config.get("module_choice")]
    fig4_condition = "H1" if "H1" in medians else (hierarchies[0] if hierarchies else None)
    if fig4_condition:
        fig4 = fig_dir / f"fig4-{slug}.png"
        figures.fig4_trial(medians[fig4_condition], fig4)
        md += [f"### Fig. 4: one {fig4_condition} trial", "",
               f"Trial: seed {medians[fig4_condition].seed}, {rule}.", "",
               f"![Fig. 4]({fig4.relative_to(out)})", ""]
    # Fig. 5 draws each choice at its goal in the plane: a condition of a
    # user's choosing among producers of a wider space is named instead.
    def in_plane(c: str) -> bool:
        return "goal_x" in by_condition[c][0].tables["tool_choices"].columns

    choosing = [c for c in hierarchies if not by_condition[c][0].tables["tool_choices"].empty]
    fig5_conditions = [c for c in ("H1", "H1-CL") if c in medians] or [
        c for c in choosing if in_plane(c)][:4]
    wider = [c for c in choosing if not in_plane(c)]
    if wider:
        md += ["Fig. 5 is drawn for choices in a plane; " + "; ".join(
            f"{c} chooses in a "
            f"{sum(col.startswith('goal_') for col in by_condition[c][0].tables['tool_choices'].columns)}"
            "-D space" for c in wider) + ": no Fig. 5 for it.", ""]
    if fig5_conditions:
        fig5 = fig_dir / f"fig5-{slug}.png"
        figures.fig5_tools({c: medians[c] for c in fig5_conditions}, fig5)
        md += ["### Fig. 5: tool chosen against the goal position", "",
               f"Blue: long stick (stick 1), red: short stick (stick 2); one trial per condition "
               f"({rule}). Inside the dashed circle (|goal| <= {tables.BOTH_STICKS_REACH}) both "
               "sticks can reach the goal.", "", f"![Fig. 5]({fig5.relative_to(out)})", ""]
        per_trial, test = tables.fig5_statistic(by_condition, fig5_conditions)
        out_tables["long_stick_share"] = per_trial
        if not per_trial.empty:
            means = per_trial.groupby("condition")[["long_stick_share",
                                                    "far_long_stick_share"]].agg(["mean", "std"])
            means.columns = [f"{a} {b}" for a, b in means.columns]
            md += ["Share of long-stick choices per trial (mean and std over trials): among "
                   f"goals both sticks can reach (|goal| <= {tables.BOTH_STICKS_REACH}), and "
                   "among far goals only the long stick reaches:", "",
                   tables.markdown(means.reset_index()), ""]
            if not test.empty:
                md += [tables.markdown(test.drop(columns=["space"])), ""]
    # Every condition's waves: flat ones too, whose behaviours are measured alike.
    waves = fig_dir / f"waves-{slug}.png"
    figures.behaviour_waves(medians, waves)
    md += ["### Behaviour waves", "",
           "Share of iterations whose final state shows a hand-only, stick or object "
           f"behaviour, per 100 iterations; one trial per condition ({rule}), every condition "
           "of the setting.", "",
           f"![waves]({waves.relative_to(out)})", ""]
    return md, out_tables


def _comparison(labelled: dict[str, dict[str, list[Run]]], out: Path, fig_dir: Path,
                scene_name: str | None = None,
                spaces: list[str] | None = None) -> tuple[list[str], pd.DataFrame]:
    """The comparison of settings of one scene: the classic scene's five
    spaces, or `spaces` of scene `scene_name`."""
    path = fig_dir / ("settings-comparison.png" if scene_name is None else
                      f"settings-comparison-{_slug(scene_name)}.png")
    figures.settings_comparison(labelled, path, spaces)
    md = ["## Comparison of settings" + (f": scene `{scene_name}`" if scene_name else ""), "",
          "Final exploration of each condition under each setting (what the runs' options "
          "and profile chose: engine and contact mode, learning rule and interest measure, "
          "profile, iterations; a condition file's own [learning] keys make it another "
          "condition, not another setting), mean and standard deviation over trials.", "",
          f"![settings]({path.relative_to(out)})", ""]
    t = tables.settings_tests(labelled, spaces)
    if not t.empty:
        md += ["Mann-Whitney U tests between settings, per condition and space (Holm over the "
               "spaces of one condition and pair; `settings_tests.csv`):", "",
               tables.markdown(t), ""]
    return md, t


def _comparisons(groups: dict[str, dict[str, list[Run]]], out: Path,
                 fig_dir: Path) -> tuple[list[str], pd.DataFrame]:
    """The comparisons of settings, each among the settings of one scene: the
    classic scene's (every profile of the study's scene, as ever) and each
    other scene's (one profile's values), on that scene's spaces; settings
    of different scenes are never compared, and report.md says so."""
    families: dict[tuple, dict[str, dict[str, list[Run]]]] = {}
    for label, by_condition in groups.items():
        key = scene_of(next(iter(by_condition.values()))[0])
        families.setdefault(key, {})[label] = by_condition
    md, frames = [], []
    # Two scenes of one name (a scene file edited between sweeps) are told apart.
    names = Counter(key[1] for key in families if key[0] == "scene")
    for key, labelled in families.items():
        if len(labelled) < 2:
            continue
        if key[0] == "classic":
            section, t = _comparison(labelled, out, fig_dir)
        else:
            name = key[1] + (f" [{fingerprint(key[2])[:6]}]" if names[key[1]] > 1 else "")
            spaces = [s for s in scene.element_spaces(next(iter(labelled.values())))
                      if all(s in scene.element_spaces(by) for by in labelled.values())]
            section, t = _comparison(labelled, out, fig_dir, name, spaces)
        md += section
        if not t.empty:
            frames.append(t)
    if len(families) > 1:
        md += ["## Settings of different scenes", "",
               "Not compared with one another: a setting is compared only with the settings "
               "of its scene, as the spaces of one scene are not those of another. The "
               "scenes and their settings:", ""]
        md += [("- the classic scene: " if key[0] == "classic" else f"- scene `{key[1]}`: ") +
               "; ".join(f"`{label}`" for label in labelled) for key, labelled in families.items()]
        md += [""]
    return md, pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def _scene_picture(tooluse: str | None, run: Run, path: Path, out: Path,
                   pictures: dict[tuple, tuple]) -> tuple[str | None, str | None]:
    """A picture of the run's scene at rest: report.md's link to it, or None
    and why not. Drawn from the values the run recorded (profile_toml.py: a
    scene file is recorded by its name, and may have been edited since), in a
    file named as the profile for the caption, once per scene (`pictures`)."""
    key = scene_of(run)
    if key not in pictures:
        try:
            text = profile_toml.profile_text(run.config.get("profile_values"))
        except ValueError as e:
            pictures[key] = (None, f"{run.path / 'config.json'}: profile_values: {e}")
            return pictures[key]
        name = run.config["profile"]
        if not re.fullmatch(r"[A-Za-z0-9_-][A-Za-z0-9._-]*", name):
            name = _slug(name) or "scene"
        with tempfile.TemporaryDirectory(prefix="tooluse-scene-") as folder:
            profile = Path(folder) / f"{name}.toml"
            profile.write_text(text)
            error = _render_scene(tooluse, str(profile), path)
        pictures[key] = (None, error) if error else (str(path.relative_to(out)), None)
    return pictures[key]


def _authors_summary(distances: list[tuple[str, dict]]) -> list[str]:
    rows = pd.DataFrame([{"setting": label, **d} for label, d in distances])
    rows = rows.sort_values(["mean_abs_percentile_gap", "setting"]).reset_index(drop=True)
    return ["## Distance from the authors' runs, per setting", "",
            "Over each setting's rows of the comparison (conditions x checkpoints), closest "
            "first: the mean distance of the percentile of our median among the authors' "
            "trials from 50, how many of our medians lie inside their IQR, and how many "
            "checkpoints differ at Holm p < 0.05. Settings that compare different conditions "
            "are not comparable by these numbers.", "", tables.markdown(rows, ".3g"), ""]


def _left_out(found) -> list[str]:
    """What the report did not count, for report.md (and, said once, stderr)."""
    md = []
    if found.warnings or found.duplicates:
        md += ["Left out:", ""] + [f"- {w}" for w in found.warnings + found.duplicates] + [""]
    if found.missing:
        md += [f"Missing or unfinished: {len(found.missing)} trial(s) that a sweep's manifest "
               "lists hold no finished run (the statistics count only the finished ones):",
               ""] + [f"- {m}" for m in found.missing] + [""]
    return md


def _tell(found) -> None:
    """On stderr: what would otherwise change n without a word."""
    for d in found.duplicates:
        print(f"tooluse report: left out a duplicate: {d}", file=sys.stderr)
    unfinished = [w for w in found.warnings if w.endswith("unfinished run, left out")]
    planned = {m.split(":")[0] for m in found.missing}
    extra = [w for w in unfinished if w.split(":")[0] not in planned]
    if found.missing or extra:
        print(f"tooluse report: {len(found.missing) + len(extra)} trial(s) missing or unfinished "
              "(never started, failed or interrupted; listed in report.md): the report counts "
              "the finished ones", file=sys.stderr)


def write_report(root: Path, out: Path, tooluse: str | None, assets: Path | None = None,
                 reference_condition: str | None = None,
                 pairs: list[tuple[str, str]] | None = None) -> Path:
    """The report over every run under root into out. `reference_condition`
    (--reference) or `pairs` (--pairs) choose the conditions' tests."""
    start = time.time()
    # --out is checked before anything is read or written (output.py).
    output = ReportOutput(root, out)
    found = find_runs(root)
    runs = found.runs
    groups = group_by_setting(runs)
    profile_of = {label: next(iter(by.values()))[0].config["profile"]
                  for label, by in groups.items()}
    choice = {"reference": reference_condition, "pairs": pairs}
    known = {c for by in groups.values() for c in by}
    for name in [reference_condition] + [c for p in pairs or [] for c in p]:
        if name is not None and name not in known:
            raise ReportError(f"{'--reference' if name == reference_condition else '--pairs'}: "
                              f"'{name}' is not a condition of the runs under {root} (they "
                              f"hold: {', '.join(figures.ordered_conditions(known))})")
    reference = None
    if any(profile_of[s] == authors.PROFILE and set(by) & set(authors.CONDITIONS)
           for s, by in groups.items()):
        reference = authors.load_reference(assets or _default_assets())
    tmp = output.stage()
    fig_dir = tmp / "figures"
    try:
        fig_dir.mkdir()
        md = ["# tooluse report", "",
              f"Runs read from `{root}`: {len(runs)} in {len(groups)} setting(s).", ""]
        md += ["## Provenance", ""] + _provenance(runs, root) + [""]
        md += _left_out(found)
        # Fig. 1 is the classic scene's; a scene of its own is drawn in the
        # sections of its settings.
        profiles = sorted({r.config["profile"] for r in runs if r.classic})
        if profiles:
            fig1 = fig_dir / "fig1-scene.png"
            error = _render_scene(tooluse, profiles[0], fig1)
            md += ["## Fig. 1: the scene", ""]
            md += ([f"![Fig. 1]({fig1.relative_to(tmp)})", "",
                    f"Profile `{profiles[0]}` at rest: the arm, the long stick (left), the "
                    "short stick (right), the sphere and the ten boxes."] if error is None
                   else [f"(not rendered: {error})"]) + [""]
        pictures: dict[tuple, tuple] = {}
        all_tables = []
        distances = []
        notes: list[str] = []
        for label, by_condition in groups.items():
            first = next(iter(by_condition.values()))[0]
            picture = (None, None)
            if not first.classic:
                picture = _scene_picture(tooluse, first, fig_dir / f"scene-{_slug(label)}.png",
                                         tmp, pictures)
            section, tabs = _section(label, by_condition, tmp, fig_dir, profile_of[label],
                                     reference, choice, notes, picture)
            md += section
            if "authors_distance" in tabs:
                distances.append((label, tabs.pop("authors_distance").iloc[0].to_dict()))
            # Hundreds of runs: keep one setting's tables in memory at a time (a
            # later use reads them again).
            for rs in by_condition.values():
                for r in rs:
                    r.tables.clear()
            for name, df in tabs.items():
                if not df.empty:
                    all_tables.append((name, label, df))
        if len(distances) > 1:
            md += _authors_summary(distances)
        names = {n for n, _, _ in all_tables}
        if len(groups) > 1:
            section, settings = _comparisons(groups, tmp, fig_dir)
            md += section
            if not settings.empty:  # its rows name their two settings
                settings.to_csv(tmp / "settings_tests.csv", index=False)
                names.add("settings_tests")
        for name in sorted(names - {"settings_tests"}):
            frames = [df.assign(setting=label) for n, label, df in all_tables if n == name]
            merged = pd.concat(frames, ignore_index=True)
            if len({tuple(f.columns) for f in frames}) > 1:
                # Where the settings' tables differ in columns (a scene's final
                # exploration has its IQR, the classic one not): `setting`
                # last, as in each, not amid the columns only some have.
                merged = merged[[c for c in merged.columns if c != "setting"] + ["setting"]]
            merged.to_csv(tmp / f"{name}.csv", index=False)
        md += ["## Files", "",
               "Tables as CSV beside this file: " +
               ", ".join(f"`{n}.csv`" for n in sorted(names)) + ".",
               "", f"Report written in {time.time() - start:.1f} s."]
        (tmp / "report.md").write_text("\n".join(md) + "\n")
        output.commit()
    except BaseException:
        output.discard()
        raise
    _tell(found)
    for note in notes:
        print(f"tooluse report: {note}", file=sys.stderr)
    return out / "report.md"


def default_out(folder: Path) -> Path:
    """DIR/report; beside DIR (DIR-report) when DIR is itself a run folder,
    inside which nothing is written."""
    from .output import is_run_folder
    if is_run_folder(folder) and Path(folder).resolve().name:
        resolved = Path(folder).resolve()
        return resolved.parent / (resolved.name + "-report")
    return Path(folder) / "report"


def parse_pairs(text: str) -> list[tuple[str, str]]:
    """'A:B,C:D' -> [(A, B), (C, D)]; ReportError naming a malformed pair."""
    pairs = []
    for part in text.split(","):
        names = [n.strip() for n in part.split(":")]
        if len(names) != 2 or not all(names):
            raise ReportError(f"--pairs: '{part}' is not a pair A:B (give A:B,C:D)")
        if names[0] == names[1]:
            raise ReportError(f"--pairs: '{part}' compares a condition with itself")
        pairs.append((names[0], names[1]))
    return pairs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="tooluse report", description=__doc__)
    parser.add_argument("dir", type=Path, help="folder holding the run folders of a sweep")
    parser.add_argument("--out", type=Path, default=None,
                        help="report folder (default: DIR/report, or DIR-report beside a "
                             "single run folder DIR): new, empty, or a report folder, replaced "
                             "whole (docs/reliability.md)")
    parser.add_argument("--tooluse", default=None, help="the tooluse binary, for Fig. 1")
    parser.add_argument("--assets", type=Path, default=None,
                        help="the assets folder, for the authors' reference data (default: "
                             "$TOOLUSE_ASSETS, else the installed or source tree's)")
    parser.add_argument("--reference", default=None, metavar="COND",
                        help="test every condition against COND (Mann-Whitney, Holm per space)")
    parser.add_argument("--pairs", default=None, metavar="A:B,C:D",
                        help="test these pairs of conditions instead")
    args = parser.parse_args(argv)
    out = args.out if args.out is not None else default_out(args.dir)
    try:
        pairs = parse_pairs(args.pairs) if args.pairs is not None else None
        if pairs is not None and args.reference is not None:
            raise ReportError("--reference and --pairs: give one of them")
        path = write_report(args.dir, out, args.tooluse, args.assets, args.reference, pairs)
    except ReportError as e:
        print(f"tooluse: error: {e}", file=sys.stderr)
        return 1
    try:
        print(path, flush=True)
    except OSError as e:
        # Standard output redirected to a full disk: the report is written,
        # but the command fails as tooluse's own do (apps/main.cc), with one
        # line, not a traceback. The interpreter flushes standard output
        # again at exit, so it is pointed at /dev/null first.
        print(f"tooluse: error: cannot write to standard output: {e.strerror or e}",
              file=sys.stderr)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    return 0
