"""The report folder (`--out`): which folder a report may be written to, and
how an earlier report is replaced (docs/reliability.md, "What each command
writes").

Every report folder holds MARKER, written last: a JSON object naming
`tooluse report` and listing each folder and file the report wrote, with
the SHA-256 of each file. A report is written into a fresh folder beside
--out, then swapped with it in one step: --out is created, or replaced if
it is empty or a report folder holding nothing but what its marker lists,
unchanged. Everything else is refused before anything is read or written,
with a ReportError naming the folder and why: an --out that is the input
folder or contains it, lies inside a run folder (a folder holding
config.json) or a report folder, contains a run folder, or exists and is
not a report folder (a report from before the marker included: its user
deletes it, or chooses another --out)."""

from __future__ import annotations

import ctypes
import errno
import hashlib
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

from .runs import REPORT_MARKER, ReportError

MARKER = REPORT_MARKER  # runs.py: what the report skips when it reads runs
WRITTEN_BY = "tooluse report"
RUN_CONFIG = "config.json"


def is_run_folder(folder: Path) -> bool:
    """Whether folder holds a config.json tooluse wrote (a JSON object naming a
    condition and a seed): another program's config.json, in a project
    folder above a sweep, does not make a run folder."""
    try:
        config = json.loads((Path(folder) / RUN_CONFIG).read_text())
    except (OSError, UnicodeDecodeError, ValueError):
        return False
    return (isinstance(config, dict) and isinstance(config.get("condition"), str)
            and isinstance(config.get("seed"), int) and not isinstance(config.get("seed"), bool))


def resolved(path: Path) -> Path:
    """path made absolute against the working folder, symbolic links, `.` and
    `..` resolved: `$(pwd)` and `.`, a link and its target, compare equal."""
    return Path(os.path.realpath(os.path.abspath(path)))


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _read_marker(folder: Path) -> dict | None:
    """The marker of a report folder, or None if folder holds none that
    `tooluse report` wrote (no file, a link, not its JSON)."""
    marker = folder / MARKER
    if marker.is_symlink() or not marker.is_file():
        return None
    try:
        doc = json.loads(marker.read_text())
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    if (not isinstance(doc, dict) or doc.get("written_by") != WRITTEN_BY
            or not isinstance(doc.get("files"), dict) or not isinstance(doc.get("folders"), list)):
        return None
    return doc


def is_report_folder(folder: Path) -> bool:
    return _read_marker(folder) is not None


class ReportOutput:
    """The --out of one report: checked when made, staged, then committed
    (swapped into place) or discarded."""

    def __init__(self, root: Path, out: Path):
        self.given = Path(out)
        self.target = resolved(out)
        self.staging: Path | None = None
        self._created: list[Path] = []  # parent folders made for it, deepest last
        self._check(resolved(root), Path(root))

    def _refuse(self, why: str) -> ReportError:
        return ReportError(f"--out '{self.given}' {why}")

    def _check(self, root: Path, given_root: Path) -> None:
        target = self.target
        if target == root:
            raise self._refuse(f"is the input folder '{given_root}': its runs would be replaced "
                               "by the report; choose another --out (default: DIR/report)")
        if target in root.parents:
            raise self._refuse(f"contains the input folder '{given_root}': its runs would be "
                               "replaced by the report; choose another --out (default: "
                               "DIR/report)")
        for above in target.parents:
            if is_run_folder(above):
                raise self._refuse(f"lies inside the run folder '{above}' (it holds "
                                   f"{RUN_CONFIG}); choose a folder outside it")
            if os.path.lexists(above / MARKER):
                raise self._refuse(f"lies inside the report folder '{above}', which the next "
                                   "report into it replaces whole; choose a folder outside it")
        self._check_replaceable()

    def _check_replaceable(self, folder: Path | None = None) -> None:
        """An existing --out (or `folder`) is replaced only if it is empty, or a
        report folder holding nothing but what its marker lists, each file as
        the report wrote it."""
        target = folder or self.target
        if not os.path.lexists(target):
            return
        if target.is_symlink() or not target.is_dir():
            raise self._refuse("exists and is not a folder")
        try:
            if not any(target.iterdir()):
                return
        except OSError as e:
            raise self._refuse(f"cannot be read: {e.strerror or e}")
        marker = _read_marker(target)
        if marker is None:
            raise self._refuse(
                f"exists and is not a report folder: it holds no {MARKER}, the file tooluse "
                "report leaves in every report folder it writes (a report written before "
                "tooluse did so has none either); it is not replaced: delete it yourself, "
                "or choose another --out")
        files, folders = marker["files"], set(marker["folders"])
        foreign = None  # the first entry the report did not write; a run folder is said first
        for where, subfolders, names in os.walk(target, onerror=self._unreadable):
            here = Path(where)
            if RUN_CONFIG in names and is_run_folder(here):
                raise self._refuse(f"contains the run folder '{here}' (it holds {RUN_CONFIG}); "
                                   "choose another --out")
            if foreign is not None:
                continue
            for name in subfolders:
                path = here / name
                if path.is_symlink() or path.relative_to(target).as_posix() not in folders:
                    foreign = foreign or path
            for name in names:
                path = here / name
                rel = path.relative_to(target).as_posix()
                if rel == MARKER:
                    continue
                try:
                    same = (not path.is_symlink() and path.is_file() and rel in files
                            and files[rel] == _sha256(path))
                except OSError:
                    same = False
                if not same:
                    foreign = foreign or path
        if foreign is not None:
            raise self._foreign(foreign)

    def _unreadable(self, error: OSError) -> None:
        raise self._refuse(f"cannot be read: {error}")

    def _foreign(self, path: Path) -> ReportError:
        return self._refuse(f"is a report folder, but '{path}' was not written there by the "
                            "report, or was changed since; it is not replaced: move that out, "
                            "or choose another --out")

    def stage(self) -> Path:
        """A fresh folder beside --out (same file system) to write the report into."""
        parent = self.target.parent
        missing = []
        while not parent.exists():
            missing.append(parent)
            parent = parent.parent
        try:
            for folder in reversed(missing):
                folder.mkdir()
                self._created.append(folder)
            self.staging = Path(tempfile.mkdtemp(prefix=f".{self.target.name}.tmp-",
                                                 dir=self.target.parent))
        except OSError as e:
            self.discard()
            raise ReportError(f"cannot create the report folder '{self.given}': "
                              f"{e.strerror or e}")
        return self.staging

    def _seal(self) -> None:
        """The marker, last: a folder without one is not a report."""
        staging = self.staging
        files, folders = {}, []
        for where, subfolders, names in os.walk(staging):
            here = Path(where)
            folders += [(here / n).relative_to(staging).as_posix() for n in subfolders]
            for name in names:
                files[(here / name).relative_to(staging).as_posix()] = _sha256(here / name)
        doc = {"written_by": WRITTEN_BY,
               "about": "This folder was written by `tooluse report`, which replaces it whole "
                        "the next time it writes a report here, as long as it holds only the "
                        "files listed below, unchanged (docs/reliability.md).",
               "folders": sorted(folders), "files": dict(sorted(files.items()))}
        (staging / MARKER).write_text(json.dumps(doc, indent=2) + "\n")

    def commit(self) -> None:
        """The staged report into place: created, or swapped with the old
        folder in one step (checked again: it may have changed while the
        report was made), which is then removed."""
        try:
            self._seal()
            if os.path.lexists(self.target):
                self._check_replaceable()
                if not _exchange(self.staging, self.target):
                    _swap_in_two_steps(self.staging, self.target)
                # Now the old report, checked once more: a file written into
                # it between the check and the swap is kept, with the folder.
                try:
                    self._check_replaceable(self.staging)
                except ReportError:
                    print(f"tooluse report: the old report folder held a file it did not "
                          f"write by the time it was replaced: it is kept, whole, at "
                          f"'{self.staging}'", file=sys.stderr)
                else:
                    shutil.rmtree(self.staging)
            else:
                os.rename(self.staging, self.target)
        except OSError as e:
            raise ReportError(f"cannot write the report folder '{self.given}': "
                              f"{e.strerror or e}")
        self.staging = None
        self._created = []

    def discard(self) -> None:
        """Removes what stage() made: the staged folder, and the parent
        folders it created (if still empty)."""
        if self.staging is not None:
            shutil.rmtree(self.staging, ignore_errors=True)
            self.staging = None
        for folder in reversed(self._created):
            try:
                folder.rmdir()
            except OSError:
                break
        self._created = []


_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


def _exchange(a: Path, b: Path) -> bool:
    """Swaps two folders atomically (renameat2 RENAME_EXCHANGE): readers see
    the old report or the new one, never none. False where the system or
    the file system cannot."""
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_uint]
    if renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    e = ctypes.get_errno()
    if e in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(e, os.strerror(e), str(b))


def _swap_in_two_steps(staging: Path, target: Path) -> None:
    """Without an atomic exchange: the old folder moved aside (onto a fresh
    empty folder), the new one renamed into place, the old one left at the
    staging name for the caller to remove; put back if the second rename fails."""
    aside = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
    os.rename(target, aside)
    try:
        os.rename(staging, target)
    except OSError:
        os.rename(aside, target)
        raise
    os.rename(aside, staging)
