#!/usr/bin/env python3
"""Accuracy of the refinement-class designs run on the VP, one frame each, on
Middlebury Aloe at 385x333 (x0.3, where D = 64 covers every disparity) and
640x480, with `stereovp eval`:
  adsw    the mini-census + segmentation-based ADSW design (seed 002,
          adsw_stereo on configs/adsw_640x480.yaml);
  crossb  the cross-based support-region design with tophat (seed 003,
          crossb_stereo on configs/crossb_640x480.yaml).
The contribution of each stage comes from the design's frame kernels on the
very images the VP read (tools/adsw_reference, tools/crossb_reference), and
OpenCV StereoBM/SGBM run on the same images in the same run
(bench/accuracy_aloe).

usage: bench/adsw_aloe.py [BUILD_DIR] [--out DIR] [--size WxH ...] [--design adsw|crossb ...]
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALOE = Path("/usr/share/doc/opencv-doc/examples/data")
DESIGNS = {
    "adsw": {
        "config": "configs/adsw_640x480.yaml", "firmware": "adsw_stereo", "reference": "stereovp-adsw-reference",
        "stages": [("matching only (WTA)", ["--stage", "match"]),
                   ("+ consistency, 3x3 vote, inpainting", ["--vote", "3"]),
                   ("+ consistency, 25x25 vote, inpainting", [])],
    },
    "crossb": {
        "config": "configs/crossb_640x480.yaml", "firmware": "crossb_stereo", "reference": "stereovp-crossb-reference",
        "stages": [("mini-census, fixed 31x31 window (tau 255), WTA",
                    ["--stage", "match", "--tau", "255", "--tophat-weight", "0"]),
                   ("mini-census, cross regions, WTA", ["--stage", "match", "--tophat-weight", "0"]),
                   ("+ tophat census (weight 1), WTA", ["--stage", "match"]),
                   ("+ consistency, region voting, inpainting", [])],
    },
}


def evaluate(vp, disparity):
    return subprocess.run([str(vp), "eval", "--disparity", str(disparity), "--gt", str(ALOE / "aloeGT.png")],
                          check=True, capture_output=True, text=True).stdout.strip()


def one_size(build, out, design, w, h):
    spec = DESIGNS[design]
    vp = build / "platform/stereovp"
    tag = f"{design}_{w}x{h}"
    size = f"{w}x{h}"
    subprocess.run([str(vp), "run", str(ROOT / spec["config"]),
                    "--firmware", str(build / f"sw/apps/{spec['firmware']}.elf"),
                    "--load", f"{ALOE / 'aloeL.jpg'}@left:{size}", "--load", f"{ALOE / 'aloeR.jpg'}@right:{size}",
                    "--dump", f"left:{size}:pgm8@{out / f'left_{tag}.pgm'}",
                    "--dump", f"right:{size}:pgm8@{out / f'right_{tag}.pgm'}",
                    "--dump", f"disparity:{size}:png8@{out / f'disparity_{tag}.png'}",
                    "--dump", f"disparity:{size}:jet64@{out / f'disparity_colour_{tag}.png'}",
                    "--report", str(out / f"report_{tag}.json"),
                    "--", "--width", str(w), "--height", str(h), "--frames", "1"],
                   check=True, capture_output=True)
    report = json.loads((out / f"report_{tag}.json").read_text())
    fps = report["pipeline"]["measured"]["fps"]
    print(f"VP {spec['firmware']}, Aloe {size}, D = 64: {evaluate(vp, out / f'disparity_{tag}.png')}; "
          f"one frame {fps:.1f} fps at 100 MHz")
    print(f"ablation (frame kernels on the VP's input images, Aloe {size}):")
    for i, (name, options) in enumerate(spec["stages"]):
        stage = out / f"stage_{tag}_{i}.png"
        subprocess.run([str(build / "tools" / spec["reference"]), str(out / f"left_{tag}.pgm"),
                        str(out / f"right_{tag}.pgm"), str(stage), *options], check=True, capture_output=True)
        print(f"  {name:48s} {evaluate(vp, stage)}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--out", help="keep the maps and reports here")
    ap.add_argument("--size", action="append", help="WxH (default 385x333 and 640x480)")
    ap.add_argument("--design", action="append", choices=sorted(DESIGNS), help="default: every design")
    a = ap.parse_args()
    build = Path(a.build)
    out = Path(a.out) if a.out else Path(tempfile.mkdtemp())
    out.mkdir(parents=True, exist_ok=True)
    sizes = [tuple(map(int, s.split("x"))) for s in (a.size or ["385x333", "640x480"])]
    for design in a.design or list(DESIGNS):
        for w, h in sizes:
            one_size(build, out, design, w, h)
    peers = subprocess.run([str(build / "bench/accuracy_aloe"), *[x for w, h in sizes for x in ("--size", f"{w}x{h}")]],
                           check=True, capture_output=True, text=True).stdout
    print(peers.strip())


if __name__ == "__main__":
    main()
