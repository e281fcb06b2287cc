"""xf_stereo on configs/zu9eg_xf_{bm,sgbm}_1080p.yaml (the thesis system): the
VP's rectified pair and disparities equal the frame-level kernels bit for bit
(stereovp-xf-reference), the VP-rectified chessboards have their corners on
the same rows, the pipelined frame overlaps remap and matching, and bad input
exits 2 with a message. Small frames and a reduced disparity range (via
--set) keep the runs short; the 1080p figures are bench/xf_speed.py's."""
import re
import subprocess
from pathlib import Path

import pytest

from conftest import BIN, ROOT
from images import read_pgm, shifted_pair

BM = "configs/zu9eg_xf_bm_1080p.yaml"
SGBM = "configs/zu9eg_xf_sgbm_1080p.yaml"
REFERENCE = BIN.parent.parent / "tools" / "stereovp-xf-reference"
CHESSBOARDS = Path("/usr/share/doc/opencv-doc/examples/data")
W, H = 160, 96
NDISP, PU = 32, 16  # ii = 2 (StereoBM ndisp / PU), 4 (SGBM 2 ndisp / PU)
SMALL_BM = ["--set", f"components.bm.ndisp={NDISP}", "--set", f"components.bm.parallel_units={PU}"]
SMALL_SGBM = ["--set", f"components.sgbm.ndisp={NDISP}", "--set", f"components.sgbm.parallel_units={PU}"]

needs_chessboards = pytest.mark.skipif(not (CHESSBOARDS / "stereo_calib.xml").exists(),
                                       reason="opencv-doc's chessboard pairs are not installed")


def calibrate(stereovp, *args):
    r = stereovp("calibrate", *args, report=False)
    assert r.rc == 0, r.err + r.out
    return r


@pytest.fixture(scope="module")
def chessboard_calibration(tmp_path_factory):
    """The calibration block of opencv-doc's 13 chessboard pairs (640x480)."""
    out = tmp_path_factory.mktemp("calibration")
    proc = subprocess.run([str(BIN), "calibrate", "--list", str(CHESSBOARDS / "stereo_calib.xml"), "--board", "9x6",
                           "--params", str(out / "calib.bin")], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr + proc.stdout
    rows = re.search(r"win_rows >= (\d+)", proc.stdout)
    assert rows, proc.stdout
    return out / "calib.bin", int(rows.group(1))


@pytest.fixture
def pair(tmp_path):
    """A textured left image and the right one seen 7 pixels further: disparity 7."""
    return shifted_pair(tmp_path, W, H, 7, seed=10)


def run_xf(stereovp, tmp_path, config, calib, pair, extra=(), argv=(), frames=2):
    """The firmware on W x H frames; dumps both halves of the rectified double buffer and the disparities."""
    algo = "bm" if config == BM else "sgbm"
    disparity_format = "pgm16" if algo == "bm" else "pgm8"
    dumps = [f"rect_{side}{half}:{W}x{H}:pgm8@{tmp_path / f'rect_{side}{half}.pgm'}"
             for side in "lr" for half in "01"]
    dumps.append(f"disparity:{W}x{H}:{disparity_format}@{tmp_path / 'disparity.pgm'}")
    if algo == "bm":
        dumps.append(f"disparity:{W}x{H}:raw16@{tmp_path / 'disparity.raw'}")
    args = ["run", config, *(SMALL_BM if algo == "bm" else SMALL_SGBM), *extra]
    if calib:
        args += ["--load", f"{calib}@calib"]
    args += ["--load", f"{pair[0]}@left", "--load", f"{pair[1]}@right"]
    for d in dumps:
        args += ["--dump", d]
    return stereovp(*args, firmware=f"xf_stereo_{algo}",
                    argv=["--algo", algo, "--width", W, "--height", H, "--frames", frames, *argv])


def reference(tmp_path, pair, calib, algo, *options):
    out = tmp_path / "reference"
    out.mkdir()
    args = [REFERENCE, pair[0], pair[1], calib, out, "--algo", algo, "--ndisp", NDISP, "--format", "pgm", *options]
    subprocess.run([str(a) for a in args], check=True, capture_output=True)
    return {name: read_pgm(out / f"{name}.pgm") for name in ("rect_left", "rect_right", "disparity")}


def assert_equals_reference(tmp_path, want, algo):
    for side, name in (("l", "rect_left"), ("r", "rect_right")):
        for half in "01":  # frame 0 was rectified into half 0, frame 1 into half 1: the same pair
            assert read_pgm(tmp_path / f"rect_{side}{half}.pgm") == want[name], f"rect_{side}{half} != {name}"
    got = read_pgm(tmp_path / "disparity.pgm")
    assert got[:3] == want["disparity"][:3]
    assert got == want["disparity"], f"VP {algo} disparity differs from models/kernels"
    return got


def values(image):
    w, h, maxval, data = image
    if maxval < 256:
        return list(data)
    return [data[2 * i] << 8 | data[2 * i + 1] for i in range(w * h)]


@needs_chessboards
@pytest.mark.parametrize("config", [BM, SGBM])
def test_rectified_pair_and_disparity_equal_the_kernels_bit_for_bit(stereovp, tmp_path, pair, config,
                                                                     chessboard_calibration):
    """A real calibration (distortion and rotation, both cameras): rectify_map, remap and the matcher."""
    calib = chessboard_calibration[0]
    algo = "bm" if config == BM else "sgbm"
    r = run_xf(stereovp, tmp_path, config, calib, pair)
    assert r.rc == 0, r.out + r.err
    assert "xf_stereo: PASS" in r.out
    assert_equals_reference(tmp_path, reference(tmp_path, pair, calib, algo), algo)


@pytest.mark.parametrize("config", [BM, SGBM])
def test_identity_calibration_finds_the_shift(stereovp, tmp_path, pair, config):
    """Rectified already (Middlebury's case): identity maps copy the pair, the matcher finds disparity 7."""
    calib = tmp_path / "identity.bin"
    calibrate(stereovp, "--identity", f"{W}x{H}", "--params", calib)
    algo = "bm" if config == BM else "sgbm"
    r = run_xf(stereovp, tmp_path, config, calib, pair)
    assert r.rc == 0, r.out + r.err
    want = reference(tmp_path, pair, calib, algo)
    got = assert_equals_reference(tmp_path, want, algo)
    assert read_pgm(tmp_path / "rect_l0.pgm")[3] == read_pgm(pair[0])[3], "identity maps must copy the image"
    if algo == "bm":  # raw16: the words as in memory, little-endian; pgm16 stores them big-endian
        raw = (tmp_path / "disparity.raw").read_bytes()
        assert raw == bytes(b for i in range(0, len(got[3]), 2) for b in (got[3][i + 1], got[3][i]))
    d, one_px = values(got), 16 if algo == "bm" else 1  # StereoBM: Q12.4, sub-pixel
    # Away from the borders no matcher can fill: r rows top and bottom, NDISP - 1 + r columns on the
    # left (no full disparity range), 7 + r on the right (the right image's clamped last columns).
    r = 7  # StereoBM window 15; SGBM's 5 x 5 census needs less
    interior = [d[y * W + x] for y in range(r, H - r) for x in range(NDISP - 1 + r, W - 7 - r)]
    near = sum(abs(v - 7 * one_px) <= one_px for v in interior) / len(interior)
    assert near >= 0.99, f"only {near:.1%} of the interior within 1 px of disparity 7"


@needs_chessboards
def test_rectified_chessboards_have_their_corners_on_the_same_rows(stereovp, tmp_path, chessboard_calibration):
    """The VP's rectify_map and remap blocks on a chessboard pair of the calibration set, 640x480."""
    calib, win_rows = chessboard_calibration
    win_rows += win_rows % 2
    pair = CHESSBOARDS / "left01.jpg", CHESSBOARDS / "right01.jpg"
    r = stereovp("run", BM, *SMALL_BM, "--set", f"components.remap_l.win_rows={win_rows}",
                 "--set", f"components.remap_r.win_rows={win_rows}",
                 "--load", f"{calib}@calib", "--load", f"{pair[0]}@left", "--load", f"{pair[1]}@right",
                 "--dump", f"rect_l0:640x480:pgm8@{tmp_path / 'l.pgm'}",
                 "--dump", f"rect_r0:640x480:pgm8@{tmp_path / 'r.pgm'}",
                 firmware="xf_stereo_bm", argv=["--frames", 1])
    assert r.rc == 0, r.out + r.err
    assert "calibration 640x480" in r.out
    check = calibrate(stereovp, "--check-rows", tmp_path / "l.pgm", tmp_path / "r.pgm", "--board", "9x6")
    mean = float(re.search(r"mean ([0-9.]+)", check.out).group(1))
    worst = float(re.search(r"max ([0-9.]+)", check.out).group(1))
    assert mean < 0.3 and worst < 1.5, check.out


def frame_times(out):
    """Per pipelined frame: (matcher us, remap pair us or None, period us)."""
    pattern = r"frame (\d+): matcher (\d+) us(?:, remap pair \(frame \d+\) (\d+) us)?, period (\d+) us"
    return [(int(m[1]), int(m[2]) if m[2] else None, int(m[3])) for m in re.findall(pattern, out)]


def test_pipelined_frames_overlap_remap_and_matching(stereovp, tmp_path, pair):
    calib = tmp_path / "identity.bin"
    calibrate(stereovp, "--identity", f"{W}x{H}", "--params", calib)
    r = run_xf(stereovp, tmp_path, BM, calib, pair, frames=3)
    assert r.rc == 0, r.out + r.err
    times = frame_times(r.out)
    assert len(times) == 3, r.out
    alone = int(re.search(r"remap pair \(frame 0, alone\): (\d+) us", r.out).group(1))
    # StereoBM: a frame every W x H x ii cycles at 150 MHz after its (window-1) rows of lag.
    matcher_us = W * H * (NDISP // PU) / 150.0
    remap_us = (H + 64 // 2) * W / 150.0  # remap: the frame and win_rows/2 rows of map delay
    assert alone == pytest.approx(remap_us, rel=0.25)
    for n, (matcher, remap, period) in enumerate(times):
        assert matcher == pytest.approx(matcher_us, rel=0.25)
        if n < 2:  # overlapped: the period is the longer of the two, not their sum
            assert remap == pytest.approx(remap_us, rel=0.25)
            assert period < matcher + remap
            assert period == pytest.approx(max(matcher, remap), rel=0.1)
        else:
            assert remap is None and period == pytest.approx(matcher, rel=0.1)
    blocks = r.report["components"]
    assert blocks["bm"]["frames"] == 3 and blocks["remap_l"]["frames"] == 3 and blocks["remap_r"]["frames"] == 3
    assert blocks["rectmap"]["frames"] == 2  # one per camera
    total = r.report["resources"]
    assert set(total["components"]) == {"rectmap", "remap_l", "remap_r", "bm"}
    assert total["lut"] == sum(blocks[b]["resources"]["lut"] for b in total["components"])


@pytest.mark.parametrize("argv, message", [
    (["--algo", "sgbm"], "xf_stereo: --algo sgbm: this SoC has no sgbm block"),
    (["--algo", "census"], "xf_stereo: --algo census: expected bm or sgbm"),
    (["--width", 4000], "--width"),
])
def test_bad_arguments_exit_2(stereovp, tmp_path, pair, argv, message):
    calib = tmp_path / "identity.bin"
    calibrate(stereovp, "--identity", f"{W}x{H}", "--params", calib)
    r = stereovp("run", BM, "--load", f"{calib}@calib", firmware="xf_stereo_bm", argv=argv)
    assert r.rc == 2, r.out + r.err
    assert message in r.out


def test_without_a_calibration_block_exits_2(stereovp, tmp_path, pair):
    r = run_xf(stereovp, tmp_path, BM, None, pair)
    assert r.rc == 2, r.out + r.err
    assert "buffer calib holds no calibration block" in r.out


def test_a_bin_file_with_a_size_is_refused(stereovp, tmp_path):
    calib = tmp_path / "identity.bin"
    calibrate(stereovp, "--identity", f"{W}x{H}", "--params", calib)
    r = stereovp("run", BM, "--load", f"{calib}@calib:{W}x{H}", firmware="xf_stereo_bm")
    assert r.rc == 2
    assert "a .bin file is stored as it is: no :WxH" in r.err
