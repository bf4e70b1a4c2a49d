"""Conditions and architectures from dicts: the keys of a condition file
(docs/experiments.md) as a Python dict, checked by the same code as a file.

A dict is written as a TOML file, one key per line, into a folder named by
its contents' hash (under ``$XDG_CACHE_HOME/tooluse/conditions``, or
``folder=``), so that the same dict is always the same file: a run's
config.json names it, and a resume compares it. A condition's
``architecture`` may itself be a dict (written beside it). The library then
reads the file as any other; its messages, which name a file's line and
key, are given back naming the dict's keys:
``condition['learning']['exploration_noise']: must be in [0, 10] (...)``.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
from pathlib import Path
from typing import Any, Mapping, Optional, Union

from . import _tooluse

PathLike = Union[str, "os.PathLike[str]"]

_BARE = re.compile(r"^[A-Za-z0-9_-]+$")
# What a dict's file was written from, by path: each line's key path.
_WRITTEN: dict[str, tuple[str, list[tuple[str, str]]]] = {}


def _string(text: str, where: str) -> str:
    """A TOML basic string: quotes, backslashes and the control characters
    (DEL included) escaped, any other character as it is."""
    out = ['"']
    for ch in text:
        code = ord(ch)
        if 0xD800 <= code <= 0xDFFF:
            raise _tooluse.InputError(f"{where}: {text!r} holds a lone surrogate "
                                      f"(U+{code:04X}), which no file can hold")
        if ch in '"\\':
            out.append("\\" + ch)
        elif code < 0x20 or code == 0x7F:
            out.append(f"\\u{code:04X}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def _key(k: Any, where: str) -> str:
    if not isinstance(k, str) or not k:
        raise _tooluse.InputError(f"{where}: a key is {k!r}, not a non-empty string")
    return k if _BARE.match(k) else _string(k, where)


def _value(v: Any, where: str) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return _string(v, where)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x, f"{where}[{i}]") for i, x in enumerate(v)) + "]"
    try:  # NumPy scalars
        import numpy as np
        if isinstance(v, np.generic):
            return _value(v.item(), where)
    except ImportError:  # pragma: no cover
        pass
    raise _tooluse.InputError(f"{where}: {v!r} ({type(v).__name__}) is not a value a condition "
                              "file can hold (text, number, true/false, or a list of them)")


def _is_table_list(v: Any) -> bool:
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(x, Mapping) for x in v)


def _toml(d: Mapping[str, Any], root: str) -> tuple[str, list[tuple[str, str]]]:
    """The TOML text of ``d`` and, per line (1-based: index 0 is line 1), the
    dict path it holds and that of its table."""
    lines: list[str] = []
    paths: list[tuple[str, str]] = []

    def table(t: Mapping[str, Any], header: Optional[str], path: str, dotted: str) -> None:
        if not isinstance(t, Mapping):
            raise _tooluse.InputError(f"{path}: expected a dict, got {type(t).__name__}")
        if header is not None:
            lines.append(header)
            paths.append((path, path))
        nested = []
        for k, v in t.items():
            where = f"{path}[{k!r}]"
            key = _key(k, path)
            if isinstance(v, Mapping) or _is_table_list(v):
                nested.append((k, key, v))
                continue
            lines.append(f"{key} = {_value(v, where)}")
            paths.append((where, path))
        for k, key, v in nested:
            name = f"{dotted}.{key}" if dotted else key
            if isinstance(v, Mapping):
                table(v, f"[{name}]", f"{path}[{k!r}]", name)
            else:
                for i, item in enumerate(v):
                    table(item, f"[[{name}]]", f"{path}[{k!r}][{i}]", name)

    if not isinstance(d, Mapping):
        raise _tooluse.InputError(f"{root}: expected a dict, got {type(d).__name__}")
    table(d, None, root, "")
    if not lines:
        lines.append("")
        paths.append((root, root))
    return "\n".join(lines) + "\n", paths


def _cache_folder() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "tooluse" / "conditions"


def _write(text: str, path: Path) -> None:
    """``text`` into ``path``, unless it already holds it (a file written by an
    earlier call); a file of other contents there is not overwritten."""
    if path.exists():
        if path.read_text(encoding="utf-8") == text:
            return
        raise _tooluse.InputError(f"'{path}' exists with other contents: choose another folder")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + f".{os.getpid()}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def condition_file(condition: Mapping[str, Any], *, name: str = "dict",
                   folder: Optional[PathLike] = None) -> Path:
    """Write the condition ``condition`` (a condition file's keys; its
    ``architecture`` a name, a path or a dict of an architecture file's
    keys) as ``<name>.toml`` and return its path, for :class:`tooluse.Agent`,
    :func:`tooluse.run` or ``tooluse run --condition``. ``name`` is the
    condition's name in the run (config.json, the report). The file is not
    checked here: the first use checks it, naming the dict's keys."""
    if not isinstance(name, str) or not _BARE.match(name):
        raise _tooluse.InputError(f"name={name!r}: expected a name of letters, digits, - and _")
    if not isinstance(condition, Mapping):
        raise _tooluse.InputError(f"condition: expected a dict, got {type(condition).__name__}")
    d = dict(condition)
    arch = d.get("architecture")
    arch_text = None
    if isinstance(arch, str) and ("/" in arch or arch.endswith(".toml")):
        # A path is the caller's (relative to where Python runs), not the
        # written file's folder.
        d["architecture"] = os.path.abspath(arch)
    if isinstance(arch, Mapping):
        arch_text, arch_paths = _toml(arch, "condition['architecture']")
        d["architecture"] = f"{name}.architecture.toml"
    text, paths = _toml(d, "condition")
    digest = hashlib.sha256((text + "\0" + (arch_text or "")).encode()).hexdigest()[:16]
    where = Path(folder) if folder is not None else _cache_folder() / digest
    path = where / f"{name}.toml"
    if arch_text is not None:
        arch_path = where / f"{name}.architecture.toml"
        _write(arch_text, arch_path)
        _WRITTEN[str(arch_path.resolve())] = ("condition['architecture']", arch_paths)
    _write(text, path)
    _WRITTEN[str(path.resolve())] = ("condition", paths)
    return path


def condition_source(condition: Any) -> str:
    """A condition argument as the library takes it: a name or a path as it
    is, a dict as the file :func:`condition_file` writes."""
    if isinstance(condition, Mapping):
        return os.fspath(condition_file(condition))
    if isinstance(condition, (str, os.PathLike)):
        return os.fspath(condition)
    raise _tooluse.InputError(f"condition: expected a name, a path or a dict, got "
                              f"{type(condition).__name__}")


_DOTTED = re.compile(r"^[A-Za-z0-9_.\[\]-]+$")
_LOCATED = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+): (?P<key>[^:]+): (?P<rest>.*)$", re.S)


def in_dict_terms(message: str) -> str:
    """A message naming a line of a file written from a dict, naming the
    dict's key instead (other messages as they are)."""
    m = _LOCATED.match(message)
    if not m:
        return message
    try:
        written = _WRITTEN.get(str(Path(m["file"]).resolve()))
    except OSError:
        written = None
    if written is None:
        return message
    root, paths = written
    line = int(m["line"])
    path, table = paths[line - 1] if 0 < line <= len(paths) else (root, root)
    key = m["key"]
    if key == "top level":
        return f"{root}: {m['rest']}"
    if not _DOTTED.match(key):  # not a key: a name the message quotes ("space 'x'")
        return f"{table}: {key}: {m['rest']}"
    last = key.split(".")[-1].split("[")[0]
    if not path.endswith(f"[{last!r}]"):  # a key the dict lacks, in the line's table
        path = f"{table}[{last!r}]"
    return f"{path}: {m['rest']}"


__all__ = ["condition_file", "condition_source", "in_dict_terms"]
