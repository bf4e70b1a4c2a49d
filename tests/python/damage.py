"""Hypothesis strategies that damage a folder of tooluse outputs (a run folder,
a sweep folder): the property tests of the readers (docs/reliability.md)
apply one or two of these to a copy of a real folder and check that the
reader either reads it or refuses it with its own error naming the file.

Shared by tests/python (tooluse.load_run) and tests/apps/report (the
report's readers), which put this folder on sys.path.

A damage is plain data with a readable repr (Hypothesis prints it for a
failing example) and an ``apply(folder)``; ``file`` is the path it damages,
relative to the folder.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import signal
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hypothesis import strategies as st

# Texts put into a CSV cell: not numbers, non-finite numbers, CSV syntax.
CELL_TEXTS = ["nan", "NaN", "inf", "-inf", "Infinity", "1e999", "", " ", "x", "-", "0x10",
              "1.5", "-1", "1e-320", '"', "a,b", "\x00", "\u00e9", "None", "True"]
# Values a JSON key is given instead of its own: every JSON type.
JSON_VALUES = [None, True, False, 0, -1, 2**70, 1.5, float("nan"), float("inf"), "", "x",
               [], [1, 2], {}, {"a": 1}]


def _csv_rows(data: bytes) -> list[list[str]]:
    return list(csv.reader(io.StringIO(data.decode())))


def _csv_bytes(rows: list[list[str]]) -> bytes:
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows(rows)
    return out.getvalue().encode()


@dataclass(frozen=True)
class Damage:
    file: str        # relative to the folder
    kind: str        # what is done (below)
    args: tuple = ()

    def apply(self, folder: Path) -> None:
        path = folder / self.file
        if self.kind == "delete":
            path.unlink()
            return
        if self.kind == "replace":      # the whole file: b"" (empty), text or binary
            path.write_bytes(self.args[0])
            return
        if self.kind == "folder":       # a folder where the file was
            path.unlink()
            path.mkdir()
            return
        data = path.read_bytes()
        path.write_bytes(self.damaged(data))

    def damaged(self, data: bytes) -> bytes:
        k, a = self.kind, self.args
        if k == "truncate":
            return data[:a[0]]
        if k == "flip":                 # XOR bytes at positions
            b = bytearray(data)
            for pos, mask in a[0]:
                b[pos % len(b)] ^= mask
            return bytes(b)
        if k == "set_bytes":            # overwrite bytes at positions
            b = bytearray(data)
            for pos, value in a[0]:
                b[pos % len(b)] = value
            return bytes(b)
        if k == "insert":               # insert bytes at a position
            pos = a[0] % (len(data) + 1)
            return data[:pos] + a[1] + data[pos:]
        if k == "json_value":           # a key (a path of keys) given another value
            doc = json.loads(data)
            node = doc
            for key in a[0][:-1]:
                node = node[key]
            node[a[0][-1]] = a[1]
            return json.dumps(doc).encode()
        if k == "json_drop":
            doc = json.loads(data)
            node = doc
            for key in a[0][:-1]:
                node = node[key]
            del node[a[0][-1]]
            return json.dumps(doc).encode()
        rows = _csv_rows(data)
        if k == "drop_row":
            del rows[a[0] % len(rows)]
        elif k == "duplicate_row":
            i = a[0] % len(rows)
            rows.insert(i, list(rows[i]))
        elif k == "drop_column":
            j = a[0]
            rows = [r[:j] + r[j + 1:] for r in rows]
        elif k == "duplicate_column":
            j = a[0]
            rows = [r[:j + 1] + r[j:] for r in rows]
        elif k == "set_cell":           # row 0 is the header
            i, j = a[0] % len(rows), a[1]
            if j < len(rows[i]):
                rows[i][j] = a[2]
        elif k == "swap_columns":       # in the header only: names in the wrong order
            i, j = a[0], a[1]
            rows[0][i], rows[0][j] = rows[0][j], rows[0][i]
        elif k == "drop_header":
            rows = rows[1:]
        elif k == "header_only":
            rows = rows[:1]
        elif k == "ragged_row":         # one row with a cell more or less
            i = 1 + a[0] % max(1, len(rows) - 1)
            if i < len(rows):
                rows[i] = rows[i] + ["1"] if a[1] else rows[i][:-1]
        else:
            raise AssertionError(f"unknown damage {k}")
        return _csv_bytes(rows)


def _json_paths(doc: Any, prefix: tuple = ()) -> list[tuple]:
    """Every key of the object (and of nested objects), as a path of keys."""
    paths = []
    if isinstance(doc, dict):
        for key, value in doc.items():
            paths.append(prefix + (key,))
            paths.extend(_json_paths(value, prefix + (key,)))
    return paths


@st.composite
def damages(draw, files: dict[str, bytes]) -> Damage:
    """One damage of one of ``files`` (relative path -> pristine contents)."""
    name = draw(st.sampled_from(sorted(files)))
    data = files[name]
    n = len(data)
    # Positions: anywhere, or in the first 128 bytes (a header: JSON's first
    # key, a CSV header, the .npy header).
    position = st.integers(0, max(0, n - 1)) | st.integers(0, max(0, min(n, 128) - 1))
    kinds = ["delete", "replace", "folder"]
    if n:
        kinds += ["truncate", "flip", "set_bytes", "insert"]
    if name.endswith(".json"):
        kinds += ["json_value", "json_drop"] * 3
    if name.endswith(".csv"):
        kinds += ["drop_row", "duplicate_row", "drop_column", "duplicate_column",
                  "set_cell", "set_cell", "set_cell", "swap_columns", "drop_header",
                  "header_only", "ragged_row"]
    kind = draw(st.sampled_from(kinds))
    if kind in ("delete", "folder"):
        return Damage(name, kind)
    if kind == "replace":
        content = draw(st.sampled_from([b"", b"\n", b"{}", b"[]", b"null"]) |
                       st.text(max_size=100).map(str.encode) | st.binary(min_size=1,
                                                                        max_size=100))
        return Damage(name, kind, (content,))
    if kind == "truncate":
        return Damage(name, kind, (draw(position),))
    if kind == "flip":
        return Damage(name, kind, (tuple(draw(st.lists(
            st.tuples(position, st.integers(1, 255)), min_size=1, max_size=4))),))
    if kind == "set_bytes":
        return Damage(name, kind, (tuple(draw(st.lists(
            st.tuples(position, st.sampled_from(b'\x00\xff",\n\r.e-:{}[]0') | st.integers(0, 255)),
            min_size=1, max_size=4))),))
    if kind == "insert":
        return Damage(name, kind, (draw(position), draw(
            st.sampled_from([b"\n", b",", b'"', b"\x00", b"\xff\xfe", b"nan", b"\n\n"]) |
            st.binary(min_size=1, max_size=8))))
    if kind in ("json_value", "json_drop"):
        paths = _json_paths(json.loads(data))
        if not paths:
            return Damage(name, "replace", (b"{}",))
        path = draw(st.sampled_from(paths))
        if kind == "json_drop":
            return Damage(name, kind, (path,))
        return Damage(name, kind, (path, draw(st.sampled_from(JSON_VALUES))))
    rows = _csv_rows(data)
    width = len(rows[0])
    row = st.integers(0, max(0, len(rows) - 1))
    column = st.integers(0, width - 1)
    if kind in ("drop_row", "duplicate_row"):
        return Damage(name, kind, (draw(row),))
    if kind in ("drop_column", "duplicate_column"):
        return Damage(name, kind, (draw(column),))
    if kind == "set_cell":
        # Mostly a data row (a header name otherwise).
        i = draw(st.integers(1, max(1, len(rows) - 1)) | st.just(0))
        return Damage(name, kind, (i, draw(column), draw(st.sampled_from(CELL_TEXTS))))
    if kind == "swap_columns":
        i, j = draw(column), draw(column)
        return Damage(name, kind, (i, j)) if i != j else Damage(name, "drop_header")
    if kind == "ragged_row":
        return Damage(name, kind, (draw(row), draw(st.booleans())))
    return Damage(name, kind)


def damage_sets(files: dict[str, bytes]):
    """One or two damages, of different files."""
    return st.lists(damages(files), min_size=1, max_size=2, unique_by=lambda d: d.file)


def read_files(folder: Path) -> dict[str, bytes]:
    """Every file under folder, by path relative to it (the pristine copy)."""
    return {p.relative_to(folder).as_posix(): p.read_bytes()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@contextlib.contextmanager
def no_hang(seconds: int = 30):
    """Fails the example (rather than hanging the suite) if the body takes longer."""
    def hung(signum, frame):
        raise AssertionError(f"the reader took more than {seconds} s (a hang?)")
    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
