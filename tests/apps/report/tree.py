"""A folder tree as {relative path: what is there}, to check that a refused
command left every file, folder and link as it was, byte for byte."""

import os
from pathlib import Path


def snapshot(root: Path) -> dict:
    """Every entry under root: a file's bytes, ("folder",) or ("link", target)."""
    tree = {}
    for where, folders, files in os.walk(root):
        here = Path(where)
        for name in folders + files:
            path = here / name
            rel = path.relative_to(root).as_posix()
            if path.is_symlink():
                tree[rel] = ("link", os.readlink(path))
            elif path.is_dir():
                tree[rel] = ("folder",)
            else:
                tree[rel] = path.read_bytes()
    return tree
