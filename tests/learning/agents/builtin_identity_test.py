#!/usr/bin/python3
"""The built-in conditions give the run folders they gave before conditions
became files: every CSV and config.json byte for byte, as recorded in
tests/data/builtin_run_hashes.txt (the seven of the study on both profiles
and the authors' eight on cogsci2016 at 3000 iterations, H1 and H0-TR on
paper at 50 000). An entry 'exploration.csv#five' is the hash of the rows of
the study's five spaces alone: those of a file that gained rows for a goal
space of its own later, which must leave the five's rows as they were.

Usage: builtin_identity_test.py TOOLUSE_BINARY SOURCE_DIR
"""
import hashlib
import subprocess
import sys
import tempfile
from collections import defaultdict
from pathlib import Path


# The header's and the study's five spaces' rows of exploration.csv.
FIVE = {b"space", b"hand", b"stick1", b"stick2", b"object", b"boxes"}


def main():
    tooluse, source = sys.argv[1], Path(sys.argv[2])
    expected = defaultdict(dict)  # folder -> file -> sha256
    for line in (source / "tests/data/builtin_run_hashes.txt").read_text().splitlines():
        if not line or line.startswith("#"):
            continue
        digest, path = line.split(" ", 1)
        folder, name = path.split("/")
        expected[folder][name] = digest
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for folder, files in sorted(expected.items()):
            profile, rest = folder.split("-", 1)
            condition, iterations = rest.rsplit("-", 1)
            args = [tooluse, "run", "--condition", condition, "--profile", profile,
                    "--iterations", iterations, "--out", str(Path(tmp) / folder)]
            args += ["--seed", "7", "--measure-every", "500"] if iterations == "3000" else ["--seed", "3"]
            r = subprocess.run(args, capture_output=True, text=True)
            if r.returncode != 0:
                failures.append(f"{folder}: exit {r.returncode}: {r.stderr.strip()}")
                continue
            made = {p.name for p in (Path(tmp) / folder).iterdir()
                    if p.suffix == ".csv" or p.name == "config.json"}
            whole = {name for name in files if not name.endswith("#five")}
            if made != whole:
                failures.append(f"{folder}: files {sorted(made)} != {sorted(whole)}")
            for name, digest in files.items():
                p = Path(tmp) / folder / name.removesuffix("#five")
                if not p.exists():
                    continue
                data = p.read_bytes()
                if name.endswith("#five"):
                    data = b"".join(line for line in data.splitlines(keepends=True)
                                    if line.split(b",")[1] in FIVE)
                if hashlib.sha256(data).hexdigest() != digest:
                    failures.append(f"{folder}/{name} differs")
        print(f"{len(expected)} run folders, {sum(len(f) for f in expected.values())} files compared")
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
