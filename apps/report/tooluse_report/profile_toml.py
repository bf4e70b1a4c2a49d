"""A profile file written again from a run's config.json (`profile_values`:
every value of the file it ran, canonical, numbers as doubles), for
`tooluse render` to draw the scene the runs ran: a user's scene file is
recorded by its name only, its path was the sweep's working folder's, and
the file may have been edited since."""

from __future__ import annotations

import json
import math
import re

# A TOML bare key; any other key is written quoted.
BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")


def _key(name: str) -> str:
    return name if BARE_KEY.fullmatch(name) else json.dumps(name)


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        # The values were recorded as doubles: a whole number is written as
        # an integer, as the profile reader takes an integer where it wants a
        # number and refuses 50.0 where it wants a count.
        if isinstance(v, float) and not math.isfinite(v):
            raise ValueError(f"{v!r} is not a finite number")
        return str(int(v)) if float(v).is_integer() and abs(v) < 2**53 else repr(float(v))
    if isinstance(v, str):
        return json.dumps(v)  # a JSON string is a TOML basic string
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    raise ValueError(f"{json.dumps(v)} is not a profile value")


def _tables(v) -> bool:
    """A list of tables (`[[environment.sticks]]`)."""
    return isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v)


def _write(prefix: list[str], table: dict, lines: list[str]) -> None:
    for k, v in table.items():
        if not isinstance(v, dict) and not _tables(v):
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in table.items():
        path = prefix + [_key(k)]
        if isinstance(v, dict):
            lines.append(f"[{'.'.join(path)}]")
            _write(path, v, lines)
        elif _tables(v):
            for item in v:
                lines.append(f"[[{'.'.join(path)}]]")
                _write(path, item, lines)


def profile_text(values: dict) -> str:
    """The TOML text of a profile with these values (config.json's
    profile_values); ValueError if they are not a profile's."""
    if not isinstance(values, dict):
        raise ValueError(f"profile_values is {json.dumps(values)}, expected a JSON object")
    lines: list[str] = []
    _write([], values, lines)
    return "\n".join(lines) + "\n"
