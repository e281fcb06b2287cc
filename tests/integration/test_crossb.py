"""crossb_stereo on configs/crossb_640x480.yaml (the cross-based support-region
design with tophat of seed 003): the VP's disparity map equals the frame-level
kernels bit for bit (tools/crossb_reference.cpp), run-time options and --set
synthesis knobs reach the blocks, the frame time follows the matcher's and the
refinement's ii of ceil((D + 1) / Pdis), and bad arguments exit 2."""

import pytest

from conftest import BIN
from images import read_pgm8, shifted_pair
from test_census import reference

CONFIG = "configs/crossb_640x480.yaml"
REFERENCE = BIN.parent.parent / "tools" / "stereovp-crossb-reference"
W, H = 96, 64
SMALL = ["--width", W, "--height", H, "--frames", 2]
SHIFT = 7


@pytest.fixture
def pair(tmp_path):
    """A textured left image and the right one seen SHIFT pixels further: disparity SHIFT."""
    return shifted_pair(tmp_path, W, H, SHIFT, seed=11)


def run_small(stereovp, tmp_path, pair, argv=(), options=()):
    return stereovp("run", CONFIG, *options, "--load", f"{pair[0]}@left", "--load", f"{pair[1]}@right",
                    "--dump", f"disparity:{W}x{H}:pgm8@{tmp_path / 'disparity.pgm'}",
                    firmware="crossb_stereo", argv=SMALL + list(argv))


def test_disparity_equals_the_frame_kernels_bit_for_bit(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, pair)
    assert r.rc == 0, r.err
    assert "crossb_stereo: PASS" in r.out
    got = read_pgm8(tmp_path / "disparity.pgm")
    assert got == reference(tmp_path, pair, tool=REFERENCE)
    # A uniform shift of a random texture: every pixel whose regions see the
    # shifted texture is SHIFT, the left border is inpainted from its right.
    assert got[2].count(SHIFT) > W * H * 0.9
    # 65 candidates on 13 units: ii 5 in the matcher and the refinement sets the frame.
    assert r.report["pipeline"]["analytic"]["stage_frame_s"] == pytest.approx(W * H * 5 / 100e6)


def test_runtime_options_reach_the_blocks(stereovp, tmp_path, pair):
    options = ["--max-disparity", 4, "--tau", 7, "--tophat-weight", 0, "--delta", 1]
    r = run_small(stereovp, tmp_path, pair, argv=options)
    assert r.rc == 0, r.err
    assert "--max-disparity 4 --tau 7 --tophat-weight 0 --delta 1" in r.out
    got = read_pgm8(tmp_path / "disparity.pgm")
    assert got == reference(tmp_path, pair, *options, tool=REFERENCE)
    assert max(got[2]) <= 4 and got[2].count(SHIFT) == 0, "a shift of 7 is out of range"


def test_synthesis_knobs_set_the_regions_and_the_frame_time(stereovp, tmp_path, pair):
    knobs = ["--set", "components.pre_left.tophat_radius=1", "--set", "components.pre_right.tophat_radius=1",
             "--set", "components.match.max_arm=4", "--set", "components.refine.max_arm=4",
             "--set", "components.match.parallel_disparities=65", "--set", "components.refine.parallel_disparities=33"]
    r = run_small(stereovp, tmp_path, pair, options=knobs)
    assert r.rc == 0, r.err
    got = read_pgm8(tmp_path / "disparity.pgm")
    assert got == reference(tmp_path, pair, "--tophat-radius", 1, "--max-arm", 4, tool=REFERENCE)
    # The matcher at ii 1, the refinement's 65 bins on 33 units at ii 2.
    assert r.report["pipeline"]["analytic"]["stage_frame_s"] == pytest.approx(W * H * 2 / 100e6)


@pytest.mark.parametrize("option, message", [
    (["--set", "components.match.max_arm=32"], "components.match.max_arm"),
    (["--set", "components.pre_left.tophat_radius=0"], "components.pre_left.tophat_radius"),
    (["--set", "components.match.parallel_disparities=66"],
     "parallel_disparities 66 exceeds the 65 disparity candidates"),
    (["--set", "components.refine.ii=2"], "ii 2 is below the 5 cycles per pixel that 13 units need"),
])
def test_bad_knobs_exit_2_with_a_message(stereovp, option, message):
    r = stereovp("run", CONFIG, *option, firmware="crossb_stereo", report=False)
    assert r.rc == 2, r.err
    assert message in r.err


@pytest.mark.parametrize("argv, message", [
    (["--tau", 0], "crossb_stereo.elf: --tau 0 is out of range 1..255"),
    (["--tophat-weight", 4], "crossb_stereo.elf: --tophat-weight 4 is out of range 0..3"),
    (["--max-disparity", 65], "crossb_stereo.elf: --max-disparity 65 is out of range 0..64"),
])
def test_bad_arguments_print_the_usage_and_exit_2(stereovp, argv, message):
    r = stereovp("run", CONFIG, firmware="crossb_stereo", argv=argv)
    assert r.rc == 2
    assert message in r.out
    assert "usage: crossb_stereo.elf [--width N] [--height N] [--frames N] [--max-disparity N] [--tau N]" in r.out
    assert "frame 0" not in r.out
