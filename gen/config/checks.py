"""Checks across the resolved config: address map, interrupts, references, streams.

Address rule (documented in docs/generator.md): every region's base must be
aligned to its size rounded up to a power of two, and at least to 4 KiB - the
natural alignment an AXI interconnect decoder needs.
"""
from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple

from ..errors import Errors, Loc, did_you_mean, join_path
from . import buffers

MIN_ALIGN = 4096
# The Cortex-A53 implements a 40-bit physical address space (ID_AA64MMFR0_EL1.PARange = 2).
PHYS_ADDRESS_LIMIT = 1 << 40


def hx(value: int) -> str:
    return f"0x{value:X}"


def natural_alignment(size: int) -> int:
    align = MIN_ALIGN
    while align < size:
        align <<= 1
    return align


class CrossChecker:
    def __init__(self, resolved: Dict[str, Any], locs: Dict[str, Loc], catalog: Any, errors: Errors):
        self.cfg, self.locs, self.catalog, self.errors = resolved, locs, catalog, errors
        self.components = {c["name"]: c for c in resolved.get("components") or []}

    def loc(self, path: str) -> Loc:
        while path not in self.locs and "." in path:
            path = path.rsplit(".", 1)[0]
        return self.locs.get(path, Loc("<config>", 1, 1))

    def run(self) -> None:
        self.regions()
        self.interrupts()
        self.references()
        self.streams()
        buffers.place(self.cfg, self.loc, self.errors)

    def regions(self) -> None:
        seen: List[Tuple[int, int, str]] = []
        for comp in self.components.values():
            for region in comp["regions"]:
                base, size = region["base"], region["size"]
                path = f"components.{comp['name']}.{region['base_key']}"
                label = comp["name"] if len(comp["regions"]) == 1 else f"{comp['name']}.{region['name']}"
                align = natural_alignment(size)
                if base + size > PHYS_ADDRESS_LIMIT:
                    self.errors.add(self.loc(path), path, f"region {label} [{hx(base)}, {hx(base + size)}) lies "
                                    f"beyond the Cortex-A53's 40-bit physical address space (which ends at "
                                    f"{hx(PHYS_ADDRESS_LIMIT)})")
                    continue
                if base % align:
                    self.errors.add(self.loc(path), path, f"base {hx(base)} is not aligned to {hx(align)} "
                                    f"(the {hx(size)}-byte region's size rounded up to a power of two, at least 4 KiB)")
                for obase, osize, olabel in seen:
                    if base < obase + osize and obase < base + size:
                        self.errors.add(self.loc(path), path,
                                        f"region {label} [{hx(base)}, {hx(base + size)}) overlaps "
                                        f"{olabel} [{hx(obase)}, {hx(obase + osize)})")
                seen.append((base, size, label))

    def interrupts(self) -> None:
        owners: Dict[int, str] = {}
        for comp in self.components.values():
            for _, param in self.catalog.get(comp['type']).interrupts:
                number = comp[param]
                if number is None:
                    continue
                path = f"components.{comp['name']}.{param}"
                if number in owners:
                    self.errors.add(self.loc(path), path, f"interrupt {number} is already used by {owners[number]}")
                else:
                    owners[number] = f"{comp['name']}.{param}"

    def references(self) -> None:
        ports = [p for p in (self.cfg.get("interconnect") or {}).get("ports", {}) if p != "_loc"]
        for comp in self.components.values():
            if "port" in comp and comp["port"] is not None:
                path = f"components.{comp['name']}.port"
                if comp["port"] not in ports:
                    hint = did_you_mean(comp["port"], ports) or (
                        f" (ports: {', '.join(ports)})" if ports else " (interconnect.ports is empty)")
                    self.errors.add(self.loc(path), path, f"unknown interconnect port '{comp['port']}'{hint}")
        cpu = self.cfg.get("cpu") or {}
        top = cpu.get("stack_top")
        if top is not None:
            memories = [n for n, c in self.components.items() if c["kind"] == "memory"]
            if top not in memories:
                self.errors.add(self.loc("cpu.stack_top"), "cpu.stack_top",
                                f"'{top}' is not a memory component{did_you_mean(top, memories)}")

    def streams(self) -> None:
        self.stream_ends()
        if not self.errors:
            self.stream_loops()

    def stream_ends(self) -> None:
        used: Dict[str, str] = {}
        for i, stream in enumerate(self.cfg.get("streams") or []):
            if stream is None:
                continue
            path = join_path("streams", i)
            ends = [self.endpoint(stream, path, key, want) for key, want in (("from", "out"), ("to", "in"))]
            for key, end in zip(("from", "to"), ends):
                if end and end[0] in used:
                    self.errors.add(self.loc(f"{path}.{key}"), f"{path}.{key}",
                                    f"port {end[0]} is already connected by {used[end[0]]}")
                elif end:
                    used[end[0]] = path
            if all(ends):
                (src, src_w), (dst, dst_w) = ends
                if src_w != dst_w:
                    self.errors.add(self.loc(f"{path}.to"), f"{path}.to",
                                    f"width mismatch: {src} is {src_w} bits, {dst} is {dst_w} bits")
                stream["width"] = src_w
                stream["from_instance"], stream["from_port"] = src.split(".", 1)
                stream["to_instance"], stream["to_port"] = dst.split(".", 1)
                self.stream_clock(stream, path)
                self.carried_values(stream, path)

    def stream_clock(self, stream: Dict[str, Any], path: str) -> None:
        """A link moves one beat per cycle of the slower of its two ends."""
        clocks = [self.components[stream[f"{end}_instance"]].get("clock") for end in ("from", "to")]
        known = [c for c in clocks if c]
        if not known:
            self.errors.add(self.loc(f"{path}.from"), path, "neither end of the stream has a clock")
            return
        stream["clock"] = min(known)

    def carried_values(self, stream: Dict[str, Any], path: str) -> None:
        """Ports declare what their data means (e.g. the disparity range); both ends must agree."""
        src = self.components[stream["from_instance"]]["stream_ports"][stream["from_port"]]
        dst = self.components[stream["to_instance"]]["stream_ports"][stream["to_port"]]
        for key in sorted(set(src.get("carries", {})) & set(dst.get("carries", {}))):
            if key == "_loc":
                continue
            have, want = src["carries"][key], dst["carries"][key]
            if have != want:
                self.errors.add(self.loc(f"{path}.to"), f"{path}.to",
                                f"{stream['from']} carries {key} {have} but {stream['to']} expects {want}")

    def stream_loops(self) -> None:
        """Streaming blocks take input before they emit output, so a loop of them never starts."""
        hls = {n for n, c in self.components.items() if c["kind"] == "hls"}
        edges: Dict[str, List[Tuple[str, int]]] = {}
        for i, stream in enumerate(self.cfg.get("streams") or []):
            a, b = stream.get("from_instance"), stream.get("to_instance")
            if a in hls and b in hls:
                edges.setdefault(a, []).append((b, i))
        loop = find_loop(edges)
        if loop:
            names, closing = loop
            path = join_path("streams", closing)
            self.errors.add(self.loc(path), path, "streams form a loop of blocks "
                            f"({' -> '.join(names)}); each waits for the other's output, so none ever starts")

    def endpoint(self, stream: Dict[str, Any], path: str, key: str, want: str) -> Optional[Tuple[str, int]]:
        text = stream.get(key)
        if text is None:
            return None
        kpath = f"{path}.{key}"
        loc = self.loc(kpath)
        if text.count(".") != 1:
            self.errors.add(loc, kpath, f"expected INSTANCE.PORT, got '{text}'")
            return None
        inst, port = text.split(".")
        comp = self.components.get(inst)
        if comp is None:
            self.errors.add(loc, kpath, f"unknown instance '{inst}'{did_you_mean(inst, self.components)}")
            return None
        ports = {k: v for k, v in comp["stream_ports"].items() if k != "_loc"}
        if port not in ports:
            hint = did_you_mean(port, ports) or (f" ({comp['type']} has {', '.join(ports)})" if ports
                                                 else f" ({comp['type']} has no stream ports)")
            self.errors.add(loc, kpath, f"{comp['type']} instance '{inst}' has no stream port '{port}'{hint}")
            return None
        if ports[port]["dir"] != want:
            role = "source" if key == "from" else "destination"
            self.errors.add(loc, kpath, f"direction mismatch: {text} is an '{ports[port]['dir']}' port, "
                            f"a stream {role} must be an '{want}' port")
            return None
        return text, ports[port]["width"]


def find_loop(edges: Dict[str, List[Tuple[str, int]]]) -> Optional[Tuple[List[str], int]]:
    """A cycle of the graph as (nodes, index of the closing edge), depth first and iterative
    (a config may have thousands of blocks), or None."""
    done: set = set()
    for start in sorted(edges):
        if start in done:
            continue
        trail, position = [start], {start: 0}
        pending = [iter(edges.get(start, []))]
        while pending:
            step = next(pending[-1], None)
            if step is None:
                finished = trail.pop()
                del position[finished]
                done.add(finished)
                pending.pop()
                continue
            succ, index = step
            if succ in position:
                return trail[position[succ]:] + [succ], index
            if succ not in done:
                position[succ] = len(trail)
                trail.append(succ)
                pending.append(iter(edges.get(succ, [])))
    return None
