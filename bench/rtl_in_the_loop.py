#!/usr/bin/env python3
"""Wall-time cost of RTL in the loop: census_stereo on configs/census_640x480.yaml
with the seven blocks as TLM models and as their Verilated RTL (`--set
components.<block>.implementation=rtl`), side by side in one run
(docs/PERFORMANCE.md "RTL in the loop").

usage: bench/rtl_in_the_loop.py [BUILD_DIR] [--size WxH] [--repeat N] [--frames F]
Prints report.json's wall_time.simulation_s (elaboration excluded) of each,
best of N, and their ratio, and the pipeline's measured frame time of each
(F >= 3: start to start, as the demo's; 1: the first frame, first ap_start to
last beat); both runs must give the same disparity map.
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALOE = Path("/usr/share/doc/opencv-doc/examples/data")
BLOCKS = ["mean_left", "mean_right", "census_left", "census_right", "hamming", "lr_check", "median"]


def run(vp, elf, tmp, size, frames, rtl):
    sets = [a for b in BLOCKS for a in ("--set", f"components.{b}.implementation=rtl")] if rtl else []
    out = tmp / ("rtl.raw" if rtl else "tlm.raw")
    w, h = size.split("x")
    cmd = [str(vp), "run", str(ROOT / "configs/census_640x480.yaml"), *sets, "--firmware", str(elf),
           "--load", f"{ALOE / 'aloeL.jpg'}@left:{size}", "--load", f"{ALOE / 'aloeR.jpg'}@right:{size}",
           "--dump", f"disparity:{size}:raw8@{out}", "--report", str(tmp / "report.json"),
           "--", "--width", w, "--height", h, "--frames", str(frames)]
    subprocess.run(cmd, check=True, capture_output=True)
    report = json.loads((tmp / "report.json").read_text())
    return report["wall_time"]["simulation_s"], report["pipeline"]["measured"]["frame_s"], out.read_bytes()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--frames", type=int, default=1)
    a = ap.parse_args()
    build = Path(a.build)
    vp, elf = build / "platform/stereovp", build / "sw/apps/census_stereo.elf"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        tlm, rtl = [], []
        for _ in range(a.repeat):
            tlm.append(run(vp, elf, tmp, a.size, a.frames, False))
            rtl.append(run(vp, elf, tmp, a.size, a.frames, True))
    (t_wall, t_frame, t_map), (r_wall, r_frame, r_map) = min(tlm), min(rtl)
    assert t_map == r_map, "the RTL and TLM runs gave different disparity maps"
    print(f"census {a.size}, {a.frames} frame(s), best of {a.repeat}: TLM models {t_wall:.3f} s, "
          f"Verilated RTL {r_wall:.3f} s of wall time (simulation); RTL/TLM = {r_wall / t_wall:.1f}x; "
          f"simulated frame {t_frame * 1e3:.6f} ms (TLM) / {r_frame * 1e3:.6f} ms (RTL), "
          f"TLM - RTL {(t_frame - r_frame) * 1e9:.1f} ns; maps identical")


if __name__ == "__main__":
    main()
