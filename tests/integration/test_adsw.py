"""adsw_stereo on configs/adsw_640x480.yaml (the mini-census + segmentation-based
ADSW design of seed 002): the VP's disparity map equals the frame-level kernels
bit for bit (tools/adsw_reference.cpp), run-time options reach the blocks, the
frame time follows the matcher's ii of Pdis x Prow, and bad arguments exit 2."""

import pytest

from conftest import BIN
from images import read_pgm8, shifted_pair
from test_census import reference

CONFIG = "configs/adsw_640x480.yaml"
REFERENCE = BIN.parent.parent / "tools" / "stereovp-adsw-reference"
W, H = 96, 64
SMALL = ["--width", W, "--height", H, "--frames", 2]
SHIFT = 7


@pytest.fixture
def pair(tmp_path):
    """A textured left image and the right one seen SHIFT pixels further: disparity SHIFT."""
    return shifted_pair(tmp_path, W, H, SHIFT, seed=11)


def run_small(stereovp, tmp_path, pair, argv=()):
    return stereovp("run", CONFIG, "--load", f"{pair[0]}@left", "--load", f"{pair[1]}@right",
                    "--dump", f"disparity:{W}x{H}:pgm8@{tmp_path / 'disparity.pgm'}",
                    firmware="adsw_stereo", argv=SMALL + list(argv))


def test_disparity_equals_the_frame_kernels_bit_for_bit(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, pair)
    assert r.rc == 0, r.err
    assert "adsw_stereo: PASS" in r.out
    got = read_pgm8(tmp_path / "disparity.pgm")
    assert got == reference(tmp_path, pair, tool=REFERENCE)
    # A uniform shift of a random texture: every pixel whose windows see the
    # shifted texture is SHIFT, the left border is inpainted from its right.
    assert got[2].count(SHIFT) > W * H * 0.9
    # The matcher's 65 candidates in 5 passes of 13 units: ii 5 sets the frame.
    assert r.report["pipeline"]["analytic"]["stage_frame_s"] == pytest.approx(W * H * 5 / 100e6)


def test_runtime_options_reach_the_blocks(stereovp, tmp_path, pair):
    options = ["--max-disparity", 4, "--weight-limit", 1, "--spatial-shift", 0, "--mad-low", 1, "--mad-high", 2,
               "--delta", 1, "--seg-tolerance", 0, "--min-votes", 30]
    r = run_small(stereovp, tmp_path, pair, argv=options)
    assert r.rc == 0, r.err
    assert "--max-disparity 4 --weight-limit 1 --spatial-shift 0" in r.out
    got = read_pgm8(tmp_path / "disparity.pgm")
    assert got == reference(tmp_path, pair, *options, tool=REFERENCE)
    assert max(got[2]) <= 4 and got[2].count(SHIFT) == 0, "a shift of 7 is out of range"


@pytest.mark.parametrize("argv, message", [
    (["--weight-limit", 7], "adsw_stereo.elf: --weight-limit 7 is out of range 1..6"),
    (["--max-disparity", 65], "adsw_stereo.elf: --max-disparity 65 is out of range 0..64"),
    (["--min-votes", 626], "adsw_stereo.elf: --min-votes 626 is out of range 1..625"),
])
def test_bad_arguments_print_the_usage_and_exit_2(stereovp, argv, message):
    r = stereovp("run", CONFIG, firmware="adsw_stereo", argv=argv)
    assert r.rc == 2
    assert message in r.out
    assert "usage: adsw_stereo.elf [--width N] [--height N] [--frames N] [--mad-low N] [--mad-high N]" in r.out
    assert "frame 0" not in r.out
