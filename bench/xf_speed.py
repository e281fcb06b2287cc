#!/usr/bin/env python3
"""Wall time per simulated 1920x1080, 160-disparity frame of the thesis system
(configs/zu9eg_xf_{bm,sgbm}_1080p.yaml, firmware xf_stereo: the remap pair of
frame n+1 overlapped with the matcher on frame n) beside OpenCV's StereoBM /
StereoSGBM on the same rectified pair, one thread, in one run
(docs/PERFORMANCE.md, README).

usage: bench/xf_speed.py [BUILD_DIR] [--repeat N] [--algo bm|sgbm|both]
The VP figure is the difference of report.json's wall_time.simulation_s
between a 4-frame and a 1-frame run, per frame (the maps, boot and the first
remap pair cancel); best of N runs of each. Inputs: Aloe (opencv-doc)
resized to 1080p by the VP's --load, an identity calibration (the remap
blocks do the same work for any maps). OpenCV runs on the pair the VP
rectified (its rect_l0/rect_r0 buffers, dumped), best of N.
"""
import argparse
import json
import re
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALOE = Path("/usr/share/doc/opencv-doc/examples/data")
W, H = 1920, 1080
TARGET = {"bm": 1.5, "sgbm": 1.0}  # the VP's wall per frame over OpenCV's


def vp_run(vp, build, algo, tmp, frames, dumps=()):
    """(wall_time.simulation_s, the firmware's mean frame period in us)."""
    config = ROOT / f"configs/zu9eg_xf_{algo}_1080p.yaml"
    cmd = [str(vp), "run", str(config), "--firmware", str(build / f"sw/apps/xf_stereo_{algo}.elf"),
           "--load", f"{tmp / 'identity.bin'}@calib",
           "--load", f"{ALOE / 'aloeL.jpg'}@left:{W}x{H}", "--load", f"{ALOE / 'aloeR.jpg'}@right:{W}x{H}",
           "--report", str(tmp / "report.json"), "--max-time", "60s", *dumps, "--", "--algo", algo,
           "--frames", str(frames)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    report = json.loads((tmp / "report.json").read_text())
    period = int(re.search(r"mean frame period (\d+) us", out).group(1))
    return report["wall_time"]["simulation_s"], period


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--algo", choices=["bm", "sgbm", "both"], default="both")
    a = ap.parse_args()
    build = Path(a.build)
    vp = build / "platform/stereovp"
    peer = build / "bench/xf_peer"
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        subprocess.run([str(vp), "calibrate", "--identity", f"{W}x{H}", "--params", str(tmp / "identity.bin")],
                       check=True, capture_output=True)
        for algo in ["bm", "sgbm"] if a.algo == "both" else [a.algo]:
            # The pair the VP rectified goes to OpenCV.
            vp_run(vp, build, algo, tmp, 1, ["--dump", f"rect_l0:{W}x{H}:png8@{tmp / 'l.png'}",
                                             "--dump", f"rect_r0:{W}x{H}:png8@{tmp / 'r.png'}"])
            short = min(vp_run(vp, build, algo, tmp, 1) for _ in range(a.repeat))
            long_ = min(vp_run(vp, build, algo, tmp, 4) for _ in range(a.repeat))
            vp_ms = (long_[0] - short[0]) / 3 * 1e3
            out = subprocess.run([str(peer), str(tmp / "l.png"), str(tmp / "r.png"), "--algo", algo,
                                  "--ndisp", "160", "--repeat", str(a.repeat)],
                                 check=True, capture_output=True, text=True).stdout
            cv_ms = float(re.search(r"([\d.]+) ms per frame", out).group(1))
            ratio = vp_ms / cv_ms
            ok = ratio <= TARGET[algo]
            failed |= not ok
            name = "StereoBM" if algo == "bm" else "SemiGlobalBM"
            print(f"{name} 1920x1080, 160 disparities, best of {a.repeat}: VP {vp_ms:.0f} ms wall per simulated frame "
                  f"(matcher + overlapped remap pair, firmware, 13 DMA channels; simulated period "
                  f"{long_[1] / 1e3:.2f} ms); OpenCV {cv_ms:.0f} ms; {ratio:.2f}x "
                  f"(target <= {TARGET[algo]}x: {'met' if ok else 'MISSED'})")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
