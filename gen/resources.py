"""Resource estimates from the catalog's formulas.

Line buffers: a block's k-1 image rows are stored in ONE memory of
``depth`` words (one word per image column) and ``rows * bits`` data bits, so a
single read returns the whole column the window generator needs and a single
write shifts it (simple dual-port: one read port, one write port).  That memory
is mapped onto Xilinx RAMB18 primitives using their aspect ratios
(16Kx1, 8Kx2, 4Kx4, 2Kx9, 1Kx18 and, in simple dual-port mode, 512x36); we
take the configuration that needs the fewest primitives.  A line buffer with
``count`` > 1 is that many identical memories (an HLS array partitioned into
one memory per row, per image, ...).  The Yosys test checks that synth_xilinx
infers exactly this count (a RAMB36 counts as two).
"""
from __future__ import annotations

from typing import Any, Dict, List, Tuple

from . import expr

# (depth, width) of the RAMB18 configurations.
RAMB18_SHAPES: Tuple[Tuple[int, int], ...] = (
    (16384, 1), (8192, 2), (4096, 4), (2048, 9), (1024, 18), (512, 36))


def ceil_div(a: int, b: int) -> int:
    return -(-a // b)


def bram18k_shape(rows: int, depth: int, bits: int) -> Tuple[int, Tuple[int, int]]:
    """(count, (depth, width)) of the cheapest RAMB18 tiling of one line buffer."""
    if rows <= 0 or depth <= 0 or bits <= 0:
        return 0, (0, 0)
    width = rows * bits
    best = min(((ceil_div(depth, d) * ceil_div(width, w), (d, w)) for d, w in RAMB18_SHAPES),
               key=lambda t: (t[0], t[1][1]))
    return best


def bram18k(rows: int, depth: int, bits: int) -> int:
    return bram18k_shape(rows, depth, bits)[0]


def estimate(block: Any, params: Dict[str, Any]) -> Dict[str, Any]:
    """Resource estimate of one instance: line buffers, BRAM18K, LUT/FF/DSP formulas."""
    buffers: List[Dict[str, Any]] = []
    for lb in block.line_buffers:
        rows = int(expr.evaluate(lb.rows, params))
        depth = int(expr.evaluate(lb.depth, params))
        bits = int(expr.evaluate(lb.bits, params))
        copies = max(0, int(expr.evaluate(lb.count, params)))
        each, shape = bram18k_shape(rows, depth, bits)
        buffers.append({"name": lb.name, "count": copies, "rows": rows, "depth": depth, "bits": bits,
                        "width": rows * bits, "bram18k": copies * each,
                        "primitive": f"{shape[0]}x{shape[1]}" if each else ""})
    result: Dict[str, Any] = {"line_buffers": buffers,
                              "bram18k": sum(b["bram18k"] for b in buffers)}
    for key in ("lut", "ff", "dsp"):
        if key in block.formulas:
            result[key] = int(expr.evaluate(block.formulas[key], params))
    return result
