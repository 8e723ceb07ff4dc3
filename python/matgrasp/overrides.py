"""Options objects with some fields replaced by keyword arguments: ``solve_ik(chain, T,
timeout=0.05)`` for ``solve_ik(chain, T, options=IKOptions(timeout=0.05))``, so a call names
only what it changes while the defaults keep one home (the options class)."""

from __future__ import annotations

import dataclasses
from typing import Any, Optional, Type, TypeVar

T = TypeVar("T")


def with_overrides(cls: Type[T], options: Optional[T], overrides: dict[str, Any]) -> T:
    """``options`` (default ``cls()``) with the fields named in ``overrides`` replaced. Raises
    TypeError for options of another class or a name that is not a field of ``cls``."""
    base = cls() if options is None else options
    if not isinstance(base, cls):
        raise TypeError(f"options: expected a {cls.__name__}, got {type(base).__name__}")
    names = [f.name for f in dataclasses.fields(cls)]  # type: ignore[arg-type]
    unknown = sorted(set(overrides) - set(names))
    if unknown:
        raise TypeError(f"unknown {cls.__name__} field(s) {', '.join(unknown)}; it has {', '.join(names)}")
    return dataclasses.replace(base, **overrides) if overrides else base  # type: ignore[type-var]
