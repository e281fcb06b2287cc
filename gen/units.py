"""Parsing of values with units into integers of a fixed base unit.

Every quantity resolves to an integer (bytes, Hz, picoseconds, transfers/s) so
that the VP and the generator never round differently.  Plain integers are
taken as the base unit.  A ValueError carries the message shown to the user.
"""
from __future__ import annotations

import functools
import re
from fractions import Fraction
from typing import Dict, Tuple

# kind -> (base unit name, example, {suffix: multiplier})
UNITS: Dict[str, Tuple[str, str, Dict[str, int]]] = {
    "size": ("bytes", "256KiB", {"B": 1, "KiB": 1 << 10, "MiB": 1 << 20,
                                  "GiB": 1 << 30, "TiB": 1 << 40}),
    "frequency": ("Hz", "150MHz", {"Hz": 1, "kHz": 10**3, "MHz": 10**6, "GHz": 10**9}),
    "time": ("ps", "60ns", {"ps": 1, "ns": 10**3, "us": 10**6, "ms": 10**9, "s": 10**12}),
    "transfer_rate": ("transfers/s", "2400MT/s", {"T/s": 1, "kT/s": 10**3, "MT/s": 10**6,
                                                  "GT/s": 10**9}),
}

_NUM_RE = re.compile(r"^\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)\s*([A-Za-z/]+)\s*$")


def parse_int(value: object) -> int:
    """An integer from YAML: int (not bool) or a decimal/hex/binary string."""
    if isinstance(value, bool):
        raise ValueError("expected an integer, got a boolean")
    if isinstance(value, int):
        return value
    if isinstance(value, str):
        text = value.strip().replace("_", "")
        try:
            return int(text, 0)
        except ValueError:
            pass
    raise ValueError(f"expected an integer, got {describe(value)}")


def parse_quantity(kind: str, value: object) -> int:
    """Resolve '2GiB', '1.2GHz', '1us', '2400MT/s' or a plain integer."""
    if isinstance(value, bool) or value is None:
        raise ValueError(f"{_expected(kind)}, got {describe(value)}")
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        raise ValueError(f"{_expected(kind)}, got {describe(value)} (add a unit)")
    return _parse_quantity_text(kind, str(value))


def _expected(kind: str) -> str:
    base, example, _ = UNITS[kind]
    return f"expected a {kind.replace('_', ' ')} such as '{example}' or an integer in {base}"


# A sweep validates every point against the same catalog ranges and config
# texts: each text is parsed once (a failure raises and is not kept).
@functools.lru_cache(maxsize=4096)
def _parse_quantity_text(kind: str, text: str) -> int:
    base, _, suffixes = UNITS[kind]
    try:
        return parse_int(text)
    except ValueError:
        pass
    match = _NUM_RE.match(text)
    if not match:
        raise ValueError(f"{_expected(kind)}, got {describe(text)}")
    number, unit = match.groups()
    if unit not in suffixes:
        units = ", ".join(suffixes)
        raise ValueError(f"unknown unit '{unit}' for a {kind.replace('_', ' ')} (use {units})")
    try:
        scaled = Fraction(number) * suffixes[unit]
    except ValueError:   # more digits than Python converts (int_max_str_digits)
        raise ValueError(f"{_expected(kind)}, got {describe(text)}") from None
    if scaled.denominator != 1:
        raise ValueError(f"{text} is not a whole number of {base}")
    return int(scaled)


def describe(value: object) -> str:
    """How a YAML value is shown in a message: its text, quoted."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return "'true'" if value else "'false'"
    if isinstance(value, (list, dict)):
        return "a list" if isinstance(value, list) else "a map"
    try:
        text = str(value)
    except ValueError:   # an int past int_max_str_digits (hex literals have no such limit)
        return f"an integer of {value.bit_length()} bits"
    return f"'{text[:MAX_SHOWN]}...'" if len(text) > MAX_SHOWN else f"'{text}'"


MAX_SHOWN = 60   # a message quotes at most this much of a value


def format_quantity(kind: str, value: int) -> str:
    """Human form of a resolved quantity, for docs and messages (largest exact unit)."""
    if kind not in UNITS:
        return hex(value) if value >= 4096 else str(value)
    _, _, suffixes = UNITS[kind]
    for suffix, mult in sorted(suffixes.items(), key=lambda kv: -kv[1]):
        if value and value % mult == 0:
            return f"{value // mult}{suffix}"
    return f"{value}{min(suffixes.items(), key=lambda kv: kv[1])[0]}"
