#!/usr/bin/env python3
"""Calibration of the catalog's resource formulas against Yosys (issue 16 item 7).

Generates every block with a real RTL datapath over a parameter grid, runs
`yosys synth_xilinx -family xcup -flatten` on each point and prints Yosys's
figures beside the catalog estimate (gen/resources.py) and the error.

How the cells are counted (UltraScale+ CLB, UG574):
  LUT     LUT1..LUT6 cells (logic)
  SRL     SRL16E + SRLC32E + SRLC16E: shift registers, one LUT6 site each
  LUTRAM  distributed RAM in the LUT6 sites it occupies (RAM32M/RAM64M 4,
          RAM32M16/RAM64M8 8, RAMnX1D 2 per 64 bits, RAMnX1S 1 per 64 bits)
  LUT total = LUT + SRL + LUTRAM, what Vivado reports as "CLB LUTs" and what
          the catalog's `lut` formula estimates
  FF      FDRE + FDSE + FDCE + FDPE
  BRAM18K RAMB18E2 + 2 x RAMB36E2
  DSP     DSP48E2
Bounds: LUT total and FF within 20 % of Yosys, BRAM18K and DSP exact.

usage: bench/rtl_resources.py [--quick] [--jobs N] [--markdown] [--json FILE] [--reuse FILE]
                              [--type T ...]
Exit status 1 when a point is out of bounds, 2 on bad arguments or a missing yosys.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Dict, List

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from gen import catalog as catalog_mod  # noqa: E402
from gen.config import load_config  # noqa: E402
from gen.generators.rtl import skeleton_model  # noqa: E402
from gen.resources import estimate  # noqa: E402

# The parameters that change the logic of each datapath (pixel_bits and
# disparity_bits are fixed at 8 by the catalog); max_width sets the line
# buffers and the address widths. latency and ii stay at their defaults.
GRID: Dict[str, List[Dict[str, Any]]] = {
    "mean_filter": [{"window": w, "max_width": 640} for w in (3, 5, 7)],
    "census_transform": [{"window": w, "max_width": 640} for w in (3, 5, 7)]
    + [{"window": 7, "max_width": 64}, {"window": 7, "max_width": 1920}],
    "hamming_correlation": [{"max_disparity": d, "census_bits": b, "max_width": 640}
                            for d, b in ((7, 24), (15, 48))],
    "lr_check": [{"max_disparity": d, "max_width": 640} for d in (15, 63, 254)],
    "median_filter": [{"window": w, "max_width": 640} for w in (3, 5)],
}
# The smallest point of each block: what the ctest checks (a few minutes of Yosys).
QUICK: Dict[str, List[Dict[str, Any]]] = {t: g[:1] for t, g in GRID.items()}

LUTRAM_SITES = {"RAM32M": 4, "RAM64M": 4, "RAM32M16": 8, "RAM64M8": 8, "RAM32X1D": 2, "RAM64X1D": 2,
                "RAM128X1D": 4, "RAM256X1D": 8, "RAM32X1S": 1, "RAM64X1S": 1, "RAM128X1S": 2,
                "RAM256X1S": 4, "RAM512X1S": 8}
SRL_CELLS = ("SRL16E", "SRLC16E", "SRLC32E")
FF_CELLS = ("FDRE", "FDSE", "FDCE", "FDPE")
LUT_CELLS = tuple(f"LUT{i}" for i in range(1, 7))
TOLERANCE = 0.20


def config_text(points: Dict[str, List[Dict[str, Any]]]) -> str:
    """One config holding every grid point as an instance: one generator run,
    and the validator resolves each point's defaults (latency, ...)."""
    lines = ["platform: {name: rtl_resources, description: resource calibration grid}",
             "cpu: {frequency: 1.2GHz}",
             "interconnect: {ports: {hp0: {data_width: 128, clock: 250MHz}}}",
             "components:", "  ddr: {type: ddr4, base: 0x0, size: 2GiB}"]
    i = 0
    for block_type, grid in points.items():
        for p in grid:
            fields = {"type": block_type, "base": hex(0xA0000000 + i * 0x10000), "max_height": 1080, **p}
            lines.append(f"  p{i}: {{" + ", ".join(f"{k}: {v}" for k, v in fields.items()) + "}")
            i += 1
    return "\n".join(lines) + "\n"


def generate(points, workdir: str, catalog) -> List[Dict[str, Any]]:
    """The resolved instances of the grid, their RTL generated under workdir/out."""
    cfg = os.path.join(workdir, "grid.yaml")
    with open(cfg, "w") as f:
        f.write(config_text(points))
    out = os.path.join(workdir, "out")
    r = subprocess.run([sys.executable, "-m", "gen", cfg, "-o", out], cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"generator failed:\n{r.stderr}")
    config = load_config(cfg, catalog=catalog)
    return [c for c in config["components"] if c["kind"] == "hls"]


def cell_counts(stat: str) -> Dict[str, int]:
    """Cell name -> count from Yosys's `stat` (the top module, flattened)."""
    counts: Dict[str, int] = {}
    for m in re.finditer(r"^\s+(\w+)\s+(\d+)\s*$", stat, re.M):
        counts[m[1]] = counts.get(m[1], 0) + int(m[2])
    return counts


def summarise(counts: Dict[str, int]) -> Dict[str, int]:
    lut = sum(counts.get(c, 0) for c in LUT_CELLS)
    srl = sum(counts.get(c, 0) for c in SRL_CELLS)
    lutram = sum(n * counts.get(c, 0) for c, n in LUTRAM_SITES.items())
    return {"lut_logic": lut, "srl": srl, "lutram": lutram, "lut": lut + srl + lutram,
            "ff": sum(counts.get(c, 0) for c in FF_CELLS),
            "bram18k": counts.get("RAMB18E2", 0) + 2 * counts.get("RAMB36E2", 0),
            "dsp": counts.get("DSP48E2", 0)}


def synthesise(files: List[str], module: str, params: Dict[str, Any], workdir: str) -> Dict[str, int]:
    chparam = " ".join(f"-set {k.upper()} {v}" for k, v in params.items())
    stat = os.path.join(workdir, "stat.txt")
    script = (f"read_verilog {' '.join(files)}; chparam {chparam} {module}; "
              f"synth_xilinx -family xcup -flatten -top {module}; tee -q -o {stat} stat")
    subprocess.run(["yosys", "-q", "-p", script], check=True, capture_output=True, text=True,
                   timeout=1800, cwd=workdir)
    with open(stat) as f:
        return summarise(cell_counts(f.read()))


def block_files(outdir: str, module: str) -> List[str]:
    """The generated files one block needs: itself, its register file, the shared helpers."""
    rtl = os.path.join(outdir, "rtl")
    with open(os.path.join(rtl, "files.f")) as f:
        names = f.read().split()
    keep = [n for n in names if n.startswith("stereovp_") or n == f"{module}.v"
            or (n.startswith(module) and n.endswith("_regs.v"))]
    return [os.path.join(rtl, n) for n in keep]


def measure(points, jobs: int = 2, workdir: str = "", known=None) -> List[Dict[str, Any]]:
    """One row per grid point: its parameters, Yosys's figures and the estimate.
    `known` (rows of an earlier --json) supplies Yosys's figures of the points it
    holds instead of synthesising them again: the estimate is always recomputed."""
    catalog = catalog_mod.load()
    saved = {(r["type"], tuple(sorted(r["params"].items()))): r["yosys"] for r in (known or [])}
    with tempfile.TemporaryDirectory(dir=workdir or None) as tmp:
        comps = generate(points, tmp, catalog)
        outdir = os.path.join(tmp, "out")

        def one(comp):
            block = catalog.get(comp["type"])
            params = {p["param"]: comp[p["param"]] for p in skeleton_model(block)["params"]}
            shown = {k: comp[k] for k in points[comp["type"]][0]}
            got = saved.get((comp["type"], tuple(sorted(shown.items()))))
            if got is None:
                work = os.path.join(tmp, comp["name"])
                os.mkdir(work)
                got = synthesise(block_files(outdir, comp["type"]), comp["type"], params, work)
            return {"type": comp["type"], "params": shown, "yosys": got, "estimate": estimate(block, comp)}

        with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
            return list(pool.map(one, comps))


def error(est: int, got: int) -> float:
    return (est - got) / got if got else (0.0 if est == 0 else float("inf"))


def violations(row: Dict[str, Any]) -> List[str]:
    """What of one row breaks the bounds (empty: within)."""
    y, e = row["yosys"], row["estimate"]
    bad = [f"{k} estimate {e.get(k, 0)} vs yosys {y[k]} ({100 * error(e.get(k, 0), y[k]):+.1f} %)"
           for k in ("lut", "ff") if abs(error(e.get(k, 0), y[k])) > TOLERANCE]
    bad += [f"{k} estimate {e.get(k, 0)} vs yosys {y[k]}" for k in ("bram18k", "dsp") if e.get(k, 0) != y[k]]
    return bad


def table(rows: List[Dict[str, Any]], markdown: bool) -> str:
    head = ["block", "point", "LUT", "SRL", "LUTRAM", "LUT total", "est", "err", "FF", "est", "err",
            "BRAM18K", "est", "DSP", "est"]
    body = []
    for r in rows:
        y, e = r["yosys"], r["estimate"]
        body.append([r["type"], " ".join(f"{k}={v}" for k, v in r["params"].items()),
                     y["lut_logic"], y["srl"], y["lutram"], y["lut"], e.get("lut", 0),
                     f"{100 * error(e.get('lut', 0), y['lut']):+.1f}%",
                     y["ff"], e.get("ff", 0), f"{100 * error(e.get('ff', 0), y['ff']):+.1f}%",
                     y["bram18k"], e["bram18k"], y["dsp"], e.get("dsp", 0)])
    if markdown:
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(str(c) for c in b) + " |" for b in body]
        return "\n".join(lines)
    widths = [max(len(str(x)) for x in col) for col in zip(head, *body)]
    return "\n".join("  ".join(str(c).rjust(w) for c, w in zip(line, widths)) for line in [head, *body])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="one point per block (what ctest checks)")
    ap.add_argument("--jobs", type=int, default=2, help="Yosys runs in parallel (default 2)")
    ap.add_argument("--markdown", action="store_true", help="print the table as Markdown")
    ap.add_argument("--type", action="append", default=[], help="only this block type (repeatable)")
    ap.add_argument("--json", metavar="FILE", help="also write the rows (parameters, figures) as JSON")
    ap.add_argument("--reuse", metavar="FILE", help="Yosys figures of the points an earlier --json holds "
                    "(same RTL and Yosys: the figures are deterministic); the estimates are recomputed")
    a = ap.parse_args()
    if shutil.which("yosys") is None:
        print("rtl_resources: yosys not found on PATH", file=sys.stderr)
        return 2
    points = QUICK if a.quick else GRID
    unknown = [t for t in a.type if t not in points]
    if unknown:
        print(f"rtl_resources: --type {unknown[0]}: not a real datapath ({', '.join(points)})", file=sys.stderr)
        return 2
    if a.type:
        points = {t: points[t] for t in a.type}
    known = None
    if a.reuse:
        try:
            with open(a.reuse) as f:
                known = json.load(f)
        except (OSError, ValueError) as exc:
            print(f"rtl_resources: --reuse {a.reuse}: {exc}", file=sys.stderr)
            return 2
    rows = measure(points, a.jobs, known=known)
    print(table(rows, a.markdown))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    bad = [(r, v) for r in rows for v in violations(r)]
    for r, v in bad:
        print(f"OUT OF BOUNDS {r['type']} {r['params']}: {v}")
    print(f"{len(rows)} points, {len(rows) - len({id(r) for r, _ in bad})} within bounds "
          f"(LUT total and FF within {100 * TOLERANCE:.0f} %, BRAM18K and DSP exact)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
