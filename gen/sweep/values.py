"""Parameter values as numbers, for ranges, distributions and expressions.

A value keeps its text for --set (`150MHz` goes to the validator as written);
expressions and ranges see its number in the base unit (150000000), the one
the resolved config holds, so `clock >= 150000000` compares Hz.
"""
from __future__ import annotations

from typing import Any, Optional

from ..units import UNITS, parse_quantity


def as_number(value: Any) -> Optional[Any]:
    """int / float as they are; '150MHz', '4KiB', '1us', '0x10' resolved; else None."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return value
    if not isinstance(value, str):
        return None
    for kind in UNITS:
        try:
            return parse_quantity(kind, value)
        except ValueError:
            continue
    return None


def env_value(value: Any) -> Any:
    """What an expression sees: the number if the value is one, else the value (a string)."""
    number = as_number(value)
    return value if number is None else number


def set_text(value: Any) -> str:
    """The --set VALUE text: as YAML would read it back."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)
