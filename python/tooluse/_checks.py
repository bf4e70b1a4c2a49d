"""Argument checks of the Python layer: what the C++ bindings would otherwise
convert silently (200.7 iterations to 200, a complex motor vector to its real
part) or refuse with a pybind11 signature dump (a seed of 2**64) is refused
here as a :class:`tooluse.InputError` naming the argument and its value."""

from __future__ import annotations

import operator
from typing import Any, Optional

import numpy as np

from . import _tooluse

INT32_MAX = 2**31 - 1
INT64_MAX = 2**63 - 1
UINT64_MAX = 2**64 - 1


def integer(name: str, value: Any, low: int, high: int) -> int:
    """``value`` as an int: an int or a NumPy integer (not a bool, a float or a
    string). Values beyond [low, high], the C++ type's range, are refused here
    (in range, the C++ side gives its own message for tighter limits)."""
    if isinstance(value, (bool, np.bool_)):
        raise _tooluse.InputError(f"{name}={value!r}: expected an integer, got a bool")
    try:
        v = operator.index(value)
    except TypeError:
        raise _tooluse.InputError(
            f"{name}={value!r}: expected an integer, got {type(value).__name__}") from None
    if not low <= v <= high:
        raise _tooluse.InputError(f"{name}={v}: expected an integer in {low}..{high}")
    return v


def optional_real(name: str, value: Any) -> Optional[float]:
    """``value`` as a float, or None: an int, a float or a NumPy real (not a
    bool or a string); whether it is in range is the C++ side's to say."""
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer,
                                                                     np.floating)):
        raise _tooluse.InputError(f"{name}={value!r}: expected a number, got "
                                  f"{type(value).__name__}")
    return float(value)


def motors(name: str, m: Any) -> Optional[np.ndarray]:
    """``m`` as an array of real numbers (integer or floating dtype), as it is if
    it already is one (so that a C-contiguous float64 array is read in place)."""
    if m is None:
        return None
    try:
        a = np.asarray(m)
    except (ValueError, TypeError) as e:  # ragged nested sequences
        raise _tooluse.InputError(f"{name}: expected real numbers in an array, got {e}") from None
    if a.dtype.kind not in "iuf":
        raise _tooluse.InputError(
            f"{name}: expected real numbers, got an array of dtype {a.dtype}")
    return a
