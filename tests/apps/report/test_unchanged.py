"""The report of a sweep whose runs hold no competence files (older runs,
runs made without evaluation) is the report it was before the competence
part was added: report.md and every table, byte for byte, and no other
file. The expected files (data/report-without-competence/, each named as
the file it stands for with `.expected` added: scripts/check-references
would take the report's figure links for the repository's) were written by
the report's code of before that part; when the report's text changes on
purpose, write them again with

    TOOLUSE_REPORT_EXPECTED=write PYTHONPATH=apps/report MPLBACKEND=Agg \\
        /usr/bin/python3 -m pytest -q tests/apps/report/test_unchanged.py

and review the difference (git diff) before committing it."""

import os
import re
from pathlib import Path

from tooluse_report import report

EXPECTED = Path(__file__).resolve().parent / "data" / "report-without-competence"


def expected(name: str) -> Path:
    return EXPECTED / (name + ".expected")


def normalised(text: str, root: Path) -> str:
    """report.md without what differs from one report to the next: the input
    folder's path (a temporary folder) and the time it took."""
    text = text.replace(str(root), "<sweep>")
    return re.sub(r"Report written in [0-9.]+ s\.", "Report written in <seconds> s.", text)


def test_a_sweep_without_competence_files_is_reported_as_before(sweep, tmp_path):
    root = sweep[0]
    out = tmp_path / "r"
    report.write_report(root, out, tooluse=None)
    written = {p.relative_to(out).as_posix(): p for p in out.rglob("*") if p.is_file()}
    # The figures' pixels are matplotlib's (its version, its fonts): their
    # names are compared, their bytes are not.
    got = {name: (normalised(p.read_text(), root) if name == "report.md" else
                  None if name.endswith(".png") or name == ".tooluse-report" else p.read_text())
           for name, p in written.items()}
    if os.environ.get("TOOLUSE_REPORT_EXPECTED") == "write":
        for name, text in got.items():
            if text is not None:
                expected(name).parent.mkdir(parents=True, exist_ok=True)
                expected(name).write_text(text)
        (EXPECTED / "files.txt").write_text("".join(n + "\n" for n in sorted(got)))
    assert sorted(got) == (EXPECTED / "files.txt").read_text().splitlines()
    for name, text in got.items():
        if text is not None:
            assert text == expected(name).read_text(), name
