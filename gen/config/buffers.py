"""Named DDR buffers (`buffers:`): placement and checks.

A buffer names `memory` (a memory component), a `size` and an `align`
(default 4 KiB); `base` is optional. Buffers without a base are placed in
file order, packed at the top of their memory, each aligned, below every
buffer with a fixed base they would overlap: the highest addresses go to the
last buffer. The firmware's linker region of a memory is its largest span free
of buffers (the lowest such span on a tie), so code, data, heap and stack
never reach a buffer; that is the span from the memory's base to its lowest
buffer unless bases were fixed elsewhere.
"""
from __future__ import annotations

from typing import Any, Callable, Dict, List, Tuple

from ..errors import Errors, Loc, did_you_mean
from ..units import format_quantity

Span = Tuple[int, int]   # [start, end)


def hx(value: int) -> str:
    return f"0x{value:X}"


def size_text(value: int) -> str:
    return format_quantity("size", value)


def buffer_items(cfg: Dict[str, Any]) -> List[Tuple[str, Dict[str, Any]]]:
    return [(n, b) for n, b in (cfg.get("buffers") or {}).items() if not n.startswith("_") and b is not None]


def memory_span(comp: Dict[str, Any]) -> Span:
    region = comp["regions"][0]
    return region["base"], region["base"] + region["size"]


def overlaps(a: Span, b: Span) -> bool:
    return a[0] < b[1] and b[0] < a[1]


def place(cfg: Dict[str, Any], loc: Callable[[str], Loc], errors: Errors) -> None:
    """Checks every buffer and fills in the base of those without one."""
    memories = {c["name"]: c for c in cfg.get("components") or [] if c["kind"] == "memory"}
    placed: List[Tuple[str, Span]] = []
    pending: List[Tuple[str, Dict[str, Any]]] = []
    for name, buf in buffer_items(cfg):
        path = f"buffers.{name}"
        if buf["memory"] not in memories:
            errors.add(loc(f"{path}.memory"), f"{path}.memory",
                       f"'{buf['memory']}' is not a memory component{did_you_mean(buf['memory'], memories)}")
            continue
        lo, hi = memory_span(memories[buf["memory"]])
        if buf["size"] > hi - lo:
            errors.add(loc(f"{path}.size"), f"{path}.size", f"{size_text(buf['size'])} does not fit {buf['memory']} "
                       f"({size_text(hi - lo)})")
        elif buf["base"] is None:
            pending.append((name, buf))
        elif _check_fixed(name, buf, (lo, hi), placed, loc, errors):
            placed.append((name, (buf["base"], buf["base"] + buf["size"])))
    for name, buf in reversed(pending):
        _allocate(name, buf, memory_span(memories[buf["memory"]]), placed, loc, errors)


def _check_fixed(name: str, buf: Dict[str, Any], memory: Span, placed: List[Tuple[str, Span]],
                 loc: Callable[[str], Loc], errors: Errors) -> bool:
    path = f"buffers.{name}.base"
    span = (buf["base"], buf["base"] + buf["size"])
    if buf["base"] % buf["align"]:
        errors.add(loc(path), path, f"base {hx(buf['base'])} is not aligned to {hx(buf['align'])} (align)")
        return False
    if span[0] < memory[0] or span[1] > memory[1]:
        errors.add(loc(path), path, f"buffer {name} [{hx(span[0])}, {hx(span[1])}) is outside {buf['memory']} "
                   f"[{hx(memory[0])}, {hx(memory[1])})")
        return False
    for other, ospan in placed:
        if overlaps(span, ospan):
            errors.add(loc(path), path, f"buffer {name} [{hx(span[0])}, {hx(span[1])}) overlaps buffer {other} "
                       f"[{hx(ospan[0])}, {hx(ospan[1])})")
            return False
    return True


def _allocate(name: str, buf: Dict[str, Any], memory: Span, placed: List[Tuple[str, Span]],
              loc: Callable[[str], Loc], errors: Errors) -> None:
    top = memory[1]
    while True:
        base = (top - buf["size"]) // buf["align"] * buf["align"]
        if base < memory[0]:
            path = f"buffers.{name}.size"
            errors.add(loc(path), path, f"no free {hx(buf['align'])}-aligned span of {size_text(buf['size'])} left in "
                       f"{buf['memory']} [{hx(memory[0])}, {hx(memory[1])}) for buffer {name}")
            return
        span = (base, base + buf["size"])
        blocking = [s for _, s in placed if overlaps(span, s)]
        if not blocking:
            break
        top = min(s[0] for s in blocking)
    buf["base"] = base
    placed.append((name, span))


def linker_region(cfg: Dict[str, Any], memory: Dict[str, Any]) -> Span:
    """The part of `memory` the firmware may use: its largest span free of buffers."""
    lo, hi = memory_span(memory)
    taken = sorted((b["base"], b["base"] + b["size"]) for _, b in buffer_items(cfg) if b["memory"] == memory["name"])
    gaps, start = [], lo
    for s, e in taken:
        gaps.append((start, s))
        start = max(start, e)
    gaps.append((start, hi))
    return max(gaps, key=lambda g: (g[1] - g[0], -g[0]))


def buffers_of(cfg: Dict[str, Any]) -> List[Dict[str, Any]]:
    """name, memory, base, size, align of every buffer, in file order (for the generators)."""
    return [{"name": n, **{k: b[k] for k in ("memory", "base", "size", "align")}} for n, b in buffer_items(cfg)]


__all__ = ["place", "linker_region", "buffers_of"]
