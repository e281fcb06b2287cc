#!/usr/bin/env python3
"""Wall time per simulated 640x480 census frame: the whole VP (firmware, DMA,
interconnect, the seven HLS block models) beside the frame-level kernels alone
(CensusPipeline) on the same Aloe pair, in one run (docs/PERFORMANCE.md).

usage: bench/census_speed.py [BUILD_DIR] [--repeat N]
The VP figure is the difference of report.json's wall_time.simulation_s
(config validation and elaboration excluded) between a 20-frame and a 3-frame
census_stereo run (`-- --frames N`), per frame; best of N runs of each.
"""
import argparse
import json
import re
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALOE = Path("/usr/share/doc/opencv-doc/examples/data")


def vp_wall(vp, elf, tmp, frames, dumps=()):
    """report.json's wall_time.simulation_s and the frames run."""
    cmd = [str(vp), "run", str(ROOT / "configs/census_640x480.yaml"), "--firmware", str(elf),
           "--load", f"{ALOE / 'aloeL.jpg'}@left:640x480",
           "--load", f"{ALOE / 'aloeR.jpg'}@right:640x480", "--report", str(tmp / "report.json"), *dumps,
           "--", "--frames", str(frames)]
    subprocess.run(cmd, check=True, capture_output=True)
    report = json.loads((tmp / "report.json").read_text())
    return report["wall_time"]["simulation_s"], report["pipeline"]["frames"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    build = Path(a.build)
    vp = build / "platform/stereovp"
    ref = build / "tools/stereovp-census-reference"
    apps = build / "sw/apps"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        # The pixels the VP saw (its memory, dumped) go through the kernels alone.
        vp_wall(vp, apps / "census_stereo.elf", tmp, 1, ["--dump", f"left:640x480:png8@{tmp / 'left.png'}",
                                                         "--dump", f"right:640x480:png8@{tmp / 'right.png'}"])
        short, long_ = [], []
        kernels = []
        for _ in range(a.repeat):
            short.append(vp_wall(vp, apps / "census_stereo.elf", tmp, 3))
            long_.append(vp_wall(vp, apps / "census_stereo.elf", tmp, 20))
            out = subprocess.run([str(ref), str(tmp / "left.png"), str(tmp / "right.png"), str(tmp / "ref.png"),
                                  "--repeat", "20"], check=True, capture_output=True, text=True).stdout
            kernels.append(float(re.search(r"([\d.]+) ms per frame", out).group(1)))
    # By difference of a 3- and a 20-frame run: boot, first-touch page faults and buffer set-up cancel.
    (s_wall, s_frames), (l_wall, l_frames) = min(short), min(long_)
    vp_ms = (l_wall - s_wall) / (l_frames - s_frames) * 1e3
    kernels_ms = min(kernels)
    print(f"census 640x480, D=64, best of {a.repeat}: kernels alone (CensusPipeline) {kernels_ms:.2f} ms/frame; "
          f"whole VP {vp_ms:.2f} ms/frame (firmware, DMA, bus, 7 block models); "
          f"VP overhead {100 * (vp_ms / kernels_ms - 1):+.0f}%")


if __name__ == "__main__":
    main()
