"""scripts/check-references on small trees made for each case: a clean tree
passes; each kind of bad reference, injected, fails with `file:line: kind:
reference` and exit 1; what the allowlist and the placeholders exist for
passes.

CTest (tests/CMakeLists.txt) runs it with Debian's /usr/bin/python3; by hand:

    /usr/bin/python3 -m pytest -q tests/scripts

check-references: this file names bad references on purpose (the injected ones).
"""

from __future__ import annotations

import resource
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "check-references"
# Spelled in pieces: this file must not hold what the checker (and the
# repository's own checks) look for.
SPEC_MD = "SP" + "EC.md"
DESIGN_MD = "DES" + "IGN.md"
SHARED = ".." + "/shared"

CLEAN = {
    "README.md": "# x\n\nSee [the model](docs/model.md) and docs/model.md §4.3.\n",
    "docs/model.md": "# Model\n\nThe code: `learning/models/space.h`, learning/models/space,\n"
                     "the built-ins `assets/conditions/*.toml`, [back](../README.md),\n"
                     "[a section](#model), [a site](https://example.org/x/y.md).\n"
                     "Outputs: `out/quickstart/report/report.md`, runs/h1-1, `sweeps/paper`,\n"
                     "`build/bin/tooluse`, `<build>/bin/tooluse`, `DIR/sweep.json`,\n"
                     "/usr/bin/python3, and the issue of a carry-back.\n",
    "learning/models/space.h": "// A space (docs/model.md §4.1).\n#include \"sim/x.h\"\n",
    "learning/models/space.cc": "#include <sys/wait.h>\n",
    "sim/x.h": "// the frame_%04d.png files of scripts/render-gallery\n",
    "scripts/render-gallery": "#!/bin/sh\n# writes \"$out\"/frame.png\n",
    "assets/conditions/H1.toml": "# docs/model.md §5\ndescription = \"H1\"\n",
}


def make_tree(root: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def check(files: dict[str, str], git: bool = False) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory(prefix="check-references-") as tmp:
        root = Path(tmp)
        make_tree(root, files)
        if git:
            subprocess.run(["git", "init", "-q", str(root)], check=True)
            subprocess.run(["git", "-C", str(root), "add", "-A"], check=True)
        return subprocess.run([sys.executable, str(SCRIPT), str(root)], capture_output=True,
                              text=True)


def with_file(name: str, text: str) -> dict[str, str]:
    files = dict(CLEAN)
    files[name] = text
    return files


def test_a_clean_tree_passes():
    r = check(CLEAN)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout == ""


@pytest.mark.parametrize("text, expected", [
    (f"see {SPEC_MD} §2\n", [("external", "SP" + "EC")]),
    ("as SP" "EC §4.3 says\n", [("external", "SP" + "EC")]),
    ("SP" "EC section 8\n", [("external", "SP" + "EC")]),
    ("as the spec decides\n", [("external", "the spec")]),
    (f"{DESIGN_MD} §4\n", [("external", DESIGN_MD)]),
    ("DES" "IGN §5\n", [("external", "DES" + "IGN §")]),
    (f"read {SHARED}/reference\n", [("external", SHARED), ("path", SHARED + "/reference")]),
    ("fixed in issue #7\n", [("issue", "issue #7")]),
    ("as issue 9 asked\n", [("issue", "issue 9")]),
    ("see PR #12\n", [("issue", "PR #12")]),
    ("see docs/nothing.md\n", [("path", "docs/nothing.md")]),
    ("`learning/models/gone.h`\n", [("path", "learning/models/gone.h")]),
    ("[x](nothing.md)\n", [("path", "nothing.md")]),
    ("[x](../learning/models/gone.h)\n", [("path", "../learning/models/gone.h")]),
    ("`assets/conditions/*.json`\n", [("path", "assets/conditions/*.json")]),
    ("from `seed/paper-draft.md`\n", [("path", "seed/paper-draft.md")]),
    ("[outside](../../elsewhere/x.md)\n", [("path", "../../elsewhere/x.md")]),
])
def test_an_injected_bad_reference_fails_with_its_file_and_line(text, expected):
    r = check(with_file("docs/new.md", "# New\n\n" + text))
    assert r.returncode == 1, r.stdout + r.stderr
    assert r.stdout.splitlines() == [f"docs/new.md:3: {kind}: {what}" for kind, what in expected]
    assert f"{len(expected)} reference(s)" in r.stderr


def test_code_comments_and_assets_are_checked_too():
    r = check(with_file("sim/y.cc", "int x;\n// as issue #3 showed (sim/none.h)\n"))
    assert r.returncode == 1
    assert r.stdout.splitlines() == ["sim/y.cc:2: issue: issue #3", "sim/y.cc:2: path: sim/none.h"]


def test_a_bare_file_path_outside_markdown_is_not_guessed():
    # In code, only paths under the tree's own folders count: an include of
    # a system header or a run-time output named relative to a run is not
    # a reference into the repository.
    r = check(with_file("sim/y.cc", '#include <gtest/gtest.h>\nauto p = "report/report.md";\n'))
    assert r.returncode == 0, r.stdout


def test_binary_files_are_skipped():
    files = dict(CLEAN)
    files["docs/picture.png"] = "\0PNG issue #1 docs/nothing.md"
    r = check(files)
    assert r.returncode == 0, r.stdout


def test_git_decides_what_is_tracked():
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    assert check(CLEAN, git=True).returncode == 0
    # A file that exists but is not tracked is not in the repository: a
    # reference to it fails once git decides (untracked.md is on disk only).
    with tempfile.TemporaryDirectory(prefix="check-references-") as tmp:
        root = Path(tmp)
        make_tree(root, with_file("docs/new.md", "# New\n\n[x](untracked.md)\n"))
        subprocess.run(["git", "init", "-q", str(root)], check=True)
        subprocess.run(["git", "-C", str(root), "add", "-A"], check=True)
        (root / "docs" / "untracked.md").write_text("# not added\n")
        r = subprocess.run([sys.executable, str(SCRIPT), str(root)], capture_output=True,
                           text=True)
    assert r.returncode == 1
    assert r.stdout.splitlines() == ["docs/new.md:3: path: untracked.md"]


def test_a_file_may_say_it_names_bad_references_on_purpose():
    marker = "check-references: " + "this file names bad references on purpose"
    r = check(with_file("docs/new.md", f"<!-- {marker} -->\nissue #7, docs/nothing.md\n"))
    assert r.returncode == 0, r.stdout


def test_the_repository_is_checked_well_within_two_seconds():
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.executable, str(SCRIPT)], capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    assert cpu < 2.0, f"{cpu:.2f} s of CPU"
