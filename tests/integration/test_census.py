"""census_stereo on configs/census_640x480.yaml: the VP's disparity map equals
the frame-level kernels bit for bit; timing figures; image options and bad input."""
import random
import re
import subprocess
from pathlib import Path

import pytest

from conftest import BIN, ROOT

CONFIG = "configs/census_640x480.yaml"
REFERENCE = BIN.parent.parent / "tools" / "stereovp-census-reference"
LEFT, RIGHT, OUT = 0x10000000, 0x11000000, 0x12000000  # sw/apps/census_stereo defaults
W, H = 96, 64  # census_stereo_small


def write_pgm(path, w, h, pixels):
    path.write_bytes(b"P5\n%d %d\n255\n" % (w, h) + bytes(pixels))


def read_pgm(path):
    data = path.read_bytes()
    magic, w, h, maxval, pixels = data.split(maxsplit=4)
    assert magic == b"P5" and maxval == b"255"
    return int(w), int(h), pixels


@pytest.fixture
def pair(tmp_path):
    """A textured left image and the right one seen 7 pixels further: disparity 7."""
    rng = random.Random(5)
    left = [rng.randrange(256) for _ in range(W * H)]
    right = [left[y * W + min(W - 1, x + 7)] for y in range(H) for x in range(W)]
    write_pgm(tmp_path / "left.pgm", W, H, left)
    write_pgm(tmp_path / "right.pgm", W, H, right)
    return tmp_path / "left.pgm", tmp_path / "right.pgm"


def run_small(stereovp, tmp_path, left, right, *extra):
    return stereovp("run", CONFIG, "--load", f"{left}@{LEFT:#x}", "--load", f"{right}@{RIGHT:#x}",
                    "--dump", f"{OUT:#x}:{W}x{H}:pgm8@{tmp_path / 'disparity.pgm'}", *extra,
                    firmware="census_stereo_small")


def test_disparity_equals_the_frame_kernels_bit_for_bit(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, *pair)
    assert r.rc == 0, r.err
    assert "census_stereo: PASS" in r.out
    ref = tmp_path / "reference.pgm"
    subprocess.run([str(REFERENCE), str(pair[0]), str(pair[1]), str(ref)], check=True, capture_output=True)
    got, want = read_pgm(tmp_path / "disparity.pgm"), read_pgm(ref)
    assert got[:2] == (W, H)
    assert got == want, "VP disparity differs from models/kernels census_pipeline"
    # Most of a textured shift-by-7 pair is found at 7 (left border and invalid pixels aside).
    assert got[2].count(7) > W * H * 0.6


def test_report_has_block_statistics_and_the_timing_physics(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, *pair)
    assert r.rc == 0, r.err
    blocks = r.report["components"]
    mean, census, median = blocks["mean_left"], blocks["census_left"], blocks["median"]
    for b in (mean, census, median, blocks["hamming"], blocks["lr_check"]):
        assert b["frames"] == 2 and b["busy_ps"] > 0 and b["width"] == W and b["height"] == H
        assert b["frame_cycles"] == W * H and b["tlast_early"] == 0 and b["tlast_missing"] == 0
    # (k-1) rows + (k-1)/2 pixels + depth (catalog latency: mean k+3, census k+2).
    assert mean["first_pixel_latency_cycles"] == 2 * W + 1 + 6
    assert census["first_pixel_latency_cycles"] == 6 * W + 3 + 9
    assert mean["first_pixel_latency_ps"] == mean["first_pixel_latency_cycles"] * 10000
    # 6 rows x 8 bits = 48 bits x 640 words: three 1024x18 RAMB18 (gen/resources.json says the same).
    assert census["line_buffers"][0]["rows"] == 6 and census["bram18k"] == 3
    assert mean["bram18k"] == 1
    p = r.report["pipeline"]
    assert p["accelerator_frame_s"] == pytest.approx(W * H / 100e6)
    fill = sum(blocks[b]["first_pixel_latency_cycles"]
               for b in ("mean_left", "census_left", "hamming", "lr_check", "median")) / 100e6
    assert p["fill_s"] == pytest.approx(fill)
    # The modelled hardware alone takes the analytic time to within a line.
    assert p["measured_frame_s"] == pytest.approx(p["accelerator_latency_s"], abs=W * 2 / 100e6)
    assert p["end_to_end_frame_s"] > p["measured_frame_s"]
    assert "pipeline 96x64: accelerator" in r.err


def test_640x480_accelerator_is_about_325_fps(stereovp, tmp_path):
    aloe = Path("/usr/share/doc/opencv-doc/examples/data")
    if not (aloe / "aloeL.jpg").exists():
        pytest.skip("opencv-doc's Aloe images are not installed")
    r = stereovp("run", CONFIG, "--load", f"{aloe / 'aloeL.jpg'}@{LEFT:#x}:640x480",
                 "--load", f"{aloe / 'aloeR.jpg'}@{RIGHT:#x}:640x480",
                 "--dump", f"{OUT:#x}:640x480:jet64@{tmp_path / 'disparity.png'}", firmware="census_stereo")
    assert r.rc == 0, r.err
    p = r.report["pipeline"]
    assert p["fps"] == pytest.approx(100e6 / (640 * 480))  # 325.5
    assert 300 < p["single_frame_fps"] < 325
    assert p["measured_frame_s"] == pytest.approx(p["accelerator_latency_s"], rel=0.01)
    assert (tmp_path / "disparity.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("option, message", [
    (["--load", "no/such.png@0x10000000"], "no/such.png: cannot read the file as an image"),
    (["--load", "LEFT@0x7fffff00"], "overflows ddr.mem, which ends at 0x80000000"),
    (["--load", "LEFT@0xa0000000"], "is in dma_left.regs, which is not a memory"),
    (["--load", "LEFT@0x10000000:64y48"], "is not a size WIDTHxHEIGHT"),
    (["--load", "LEFT"], "expected FILE@ADDR[:WxH]"),
    (["--dump", "0x12000000:96x64:tiff@x.tif"], "unknown format 'tiff' (known: png8, pgm8, raw8, jet, jetN (e.g. jet64))"),
    (["--dump", "0x12000000:96x64@x.png"], "expected ADDR:WxH:FORMAT@FILE"),
    (["--dump", "0xf0000000:96x64:png8@x.png"], "is not in any memory region"),
    (["--dump", "0x12000000:96x64:png8@no/such/dir/x.png"], "no/such/dir/x.png: cannot open the file for writing"),
    (["--set", "components.census_left.window=6"], "window"),
    (["--set", "components.lr_check.max_disparity=255"], "does not fit 8 output bits"),
])
def test_bad_image_options_and_parameters_exit_2_with_a_message(stereovp, pair, option, message):
    option = [str(pair[0]) + o[4:] if o.startswith("LEFT") else o for o in option]
    r = stereovp("run", CONFIG, *option, firmware="census_stereo_small", report=False)
    assert r.rc == 2, r.err
    assert message in r.err


def test_an_image_of_another_size_is_flagged(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, *pair)
    assert "is 96x64 but the pipeline is configured for 640x480" in r.err


def test_eval_subcommand_prints_bad_pixels_and_density(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, *pair)
    assert r.rc == 0, r.err
    e = stereovp("eval", "--disparity", tmp_path / "disparity.pgm", "--gt", tmp_path / "disparity.pgm",
                 "--invalid", "65", report=False)
    assert e.rc == 0, e.err
    # Against itself only the invalid (D+1) pixels are bad: bad-1 = bad-2 = 100 - density.
    m = re.match(r"bad-1 +([\d.]+)%  bad-2 +([\d.]+)%  density +([\d.]+)%", e.out)
    assert m, e.out
    bad1, bad2, density = map(float, m.groups())
    assert bad1 == bad2 and bad1 + density == pytest.approx(100, abs=0.02)
    bad = stereovp("eval", "--disparity", tmp_path / "missing.png", "--gt", tmp_path / "disparity.pgm", report=False)
    assert bad.rc == 2 and "cannot read" in bad.err


def test_a_slower_block_sets_the_frame_time_and_back_pressures_upstream(stereovp, tmp_path, pair):
    # 13 Hamming units for 65 candidates: II 5 (the validator requires ii >= 65/13).
    r = run_small(stereovp, tmp_path, *pair, "--set", "components.hamming.parallel_units=13",
                  "--set", "components.hamming.ii=5")
    assert r.rc == 0, r.err
    p, blocks = r.report["pipeline"], r.report["components"]
    assert p["accelerator_frame_s"] == pytest.approx(W * H * 5 / 100e6)
    assert p["measured_frame_s"] == pytest.approx(p["accelerator_latency_s"], rel=0.02)
    frame_ps = 2 * W * H * 10000  # two frames at II 1
    assert blocks["census_left"]["stall_out_ps"] > frame_ps, "upstream waits for the slow block"
    # Its input stall is only the wait for the DMAs to start, not the back-pressure.
    assert blocks["census_left"]["stall_in_ps"] < blocks["census_left"]["stall_out_ps"] / 4
    assert blocks["lr_check"]["stall_in_ps"] > frame_ps, "downstream starves"


def test_runs_are_deterministic(stereovp, tmp_path, pair):
    def strip(report):
        report.pop("wall_time_s")
        report.pop("cpu_time_s")  # host measurements, like the wall time
        report["cpu"].pop("mips")
        return report
    first = run_small(stereovp, tmp_path, *pair)
    image = (tmp_path / "disparity.pgm").read_bytes()
    second = run_small(stereovp, tmp_path, *pair)
    assert first.rc == second.rc == 0
    assert (tmp_path / "disparity.pgm").read_bytes() == image
    assert strip(first.report) == strip(second.report)
