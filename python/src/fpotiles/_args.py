# SPDX-License-Identifier: MIT
"""Argument checks shared by the package: what the C API would refuse, or
would silently truncate, raises here with a one-line message."""
from __future__ import annotations

import os
import warnings
from typing import List, Optional, Sequence, Union

import numpy as np

from ._errors import InvalidArgumentError

_U32_MAX = 0xFFFFFFFF


def uint32(name: str, value: object, low: int = 0) -> int:
    """value as a Python int in low .. 2^32 - 1: an int or numpy integer, not
    a bool, a float or a str (TypeError); out of range: InvalidArgumentError."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an int, not {type(value).__name__}")
    if not low <= int(value) <= _U32_MAX:
        raise InvalidArgumentError(2, f"{name} must be in {low} .. {_U32_MAX} (got {value})")
    return int(value)


def uint64(name: str, value: object) -> int:
    """value as a Python int in 0 .. 2^64 - 1 (checked as by uint32)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an int, not {type(value).__name__}")
    if not 0 <= int(value) < 2**64:
        raise InvalidArgumentError(2, f"{name} must be in 0 .. 2^64 - 1 (got {value})")
    return int(value)


def optional_uint32(name: str, value: object, low: int = 0) -> Optional[int]:
    """None (the library's default) or uint32(name, value, low)."""
    return None if value is None else uint32(name, value, low)


def uint32_list(name: str, value: Union[int, Sequence[int]], low: int = 0) -> List[int]:
    """One int or a sequence (list, tuple, 1-D array) of ints, each checked by
    uint32; a str or bytes is no sequence of ints."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be an int or a sequence of ints, not {type(value).__name__}")
    if isinstance(value, (int, np.integer)) or isinstance(value, (bool, np.bool_)):
        return [uint32(name, value, low)]
    try:
        items = list(value)  # type: ignore[arg-type]
    except TypeError:
        raise TypeError(f"{name} must be an int or a sequence of ints, not {type(value).__name__}") from None
    if not items:
        raise InvalidArgumentError(2, f"{name} is empty")
    return [uint32(name, v, low) for v in items]


def text(name: str, value: object) -> Optional[str]:
    """None or a str without NUL characters (C would stop reading at one)."""
    if value is None:
        return None
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a str or None, not {type(value).__name__}")
    if "\0" in value:
        raise InvalidArgumentError(2, f"{name} contains a NUL character")
    return value


def path(name: str, value: Union[str, "os.PathLike[str]", bytes]) -> str:
    """A file path as a str without NUL characters."""
    value = os.fsdecode(os.fspath(value))
    if "\0" in value:
        raise InvalidArgumentError(2, f"the {name} path contains a NUL character: {value!r}")
    if not value:
        raise InvalidArgumentError(2, f"the {name} path is empty")
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        raise InvalidArgumentError(2, f"the {name} path is not UTF-8 text: {value!r}") from None
    return value


def choice(name: str, value: object, names: Sequence[str]) -> Optional[str]:
    """None (the library's default) or one of names."""
    if value is None:
        return None
    if not isinstance(value, str) or value not in names:
        raise InvalidArgumentError(2, f"{name} must be one of {', '.join(repr(n) for n in names)}, not {value!r}")
    return value


def renamed(old: str, new: str, old_value: object, new_value: object, unset: object = None) -> object:
    """The value of a renamed keyword: new_value, or (with a DeprecationWarning
    naming the new name) old_value when only the old keyword was given. Both
    given: InvalidArgumentError. unset is the new keyword's default."""
    if old_value is None:
        return new_value
    if new_value is not unset and new_value != unset:
        raise InvalidArgumentError(2, f"give {new} or its deprecated old name {old}, not both")
    warn_renamed(old, new, stacklevel=4)
    return old_value


def warn_renamed(old: str, new: str, stacklevel: int = 3) -> None:
    """The one-line DeprecationWarning of a renamed keyword or attribute."""
    warnings.warn(f"{old} is deprecated, use {new}", DeprecationWarning, stacklevel=stacklevel)
