"""`stereovp record-events` on tests/configs/dvs_capture.yaml (a dvs_stereo
source): the event file it writes is valid by docs/EVENTS.md (read here from
that document alone) and equals the recording the benchmark generates by
calling the kernels directly (build/bench/event_stereo --write), `stereovp eval`
scores the benchmark's network output against it as against the benchmark's
own file, and bad keys exit 2 naming the config's file:line:col."""
import re
import struct
import subprocess

import pytest

from conftest import BIN

CONFIG = "tests/configs/dvs_capture.yaml"
BENCH = BIN.parent.parent / "bench" / "event_stereo"
SECONDS = 0.02


def read_svpevt(path):
    """(width, height, flags, [(t, x, y, polarity, eye, gt)]) by docs/EVENTS.md."""
    data = path.read_bytes()
    assert data[:8] == b"SVPEVT1\n"
    width, height, flags, n = struct.unpack_from("<HHIQ", data, 8)
    assert len(data) == 24 + 16 * n
    events = [struct.unpack_from("<QHHBBBB", data, 24 + 16 * i) for i in range(n)]
    assert all(e[6] == 0 for e in events), "reserved byte"
    return width, height, flags, [e[:6] for e in events]


def check_valid(width, height, flags, events):
    assert flags == 1, "ground truth"
    assert events
    for i, (t, x, y, p, eye, gt) in enumerate(events):
        assert x < width and y < height and p in (0, 1) and eye in (0, 1), i
        assert eye == 0 or gt == 255, f"event {i}: a right event carries no ground truth"
    # Processing order: by time, left before right at equal times.
    keys = [(t, eye) for t, _, _, _, eye, _ in events]
    assert keys == sorted(keys)


@pytest.fixture(scope="module")
def bench_files(tmp_path_factory):
    """The benchmark's recordings and network outputs of both scenes, SECONDS long."""
    if not BENCH.exists():
        pytest.skip(f"{BENCH} not built")
    out = tmp_path_factory.mktemp("bench")
    subprocess.run([str(BENCH), "--scene", "both", "--seconds", str(SECONDS), "--write", str(out)], check=True,
                   capture_output=True, timeout=600)
    return out


# The benchmark's scenes as keys of the config's source: the seed's 250 x 250
# stereogram (seed 1, 12 M events/s), and Aloe at 160 x 139 (the defaults).
SCENES = {
    "rds": ["scene=rds", "width=250", "height=250", "seed=1", "readout_rate=12000000"],
    "aloe": ["scene=saccade", "width=0", "height=0", "readout_rate=12000000"],
}


def record(stereovp, path, keys, *extra):
    sets = []
    for k in keys:
        sets += ["--set", f"components.dvs.{k}"]
    return stereovp("record-events", CONFIG, *sets, "--set", f"components.dvs.duration={SECONDS}s", *extra,
                    "-o", path)


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_record_events_writes_the_generators_recording(stereovp, tmp_path, bench_files, scene):
    out = tmp_path / f"{scene}.svpevt"
    r = record(stereovp, out, SCENES[scene])
    assert r.rc == 0, r.err
    width, height, flags, events = read_svpevt(out)
    assert (width, height) == ((250, 250) if scene == "rds" else (160, 139))
    check_valid(width, height, flags, events)
    assert f"{len(events)} events" in r.err
    assert out.read_bytes() == (bench_files / f"{scene}.svpevt").read_bytes()
    # The network's output scores the same against either file.
    scores = [stereovp("eval", "--events", bench_files / f"{scene}_net.bin", "--gt-events", gt, report=False)
              for gt in (out, bench_files / f"{scene}.svpevt")]
    assert all(s.rc == 0 for s in scores), scores[0].err
    assert scores[0].out == scores[1].out and "PCM(1)" in scores[0].out


def test_record_events_of_the_configs_own_scene(stereovp, tmp_path):
    out = tmp_path / "dvs.svpevt"
    r = stereovp("record-events", CONFIG, "-c", "dvs", "-o", out)
    assert r.rc == 0, r.err
    width, height, flags, events = read_svpevt(out)
    assert (width, height) == (64, 48)
    check_valid(width, height, flags, events)
    # 30 ms at 100 Hz: updates at 10 and 20 ms, each flipping about 20% of
    # the 64 x 48 pixels per eye (a binomial count: within 5 sigma).
    updates = sorted({t // 10000 for t, *_ in events})
    assert updates == [1, 2]
    n = 2 * 2 * 64 * 48
    assert abs(len(events) - 0.2 * n) < 5 * (n * 0.2 * 0.8) ** 0.5
    # A scene file plays the recording back as it is.
    again = tmp_path / "again.svpevt"
    r = stereovp("record-events", CONFIG, "--set", "components.dvs.scene=file", "--set", f"components.dvs.file={out}",
                 "--set", "components.dvs.width=0", "--set", "components.dvs.height=0", "-o", again)
    assert r.rc == 0, r.err
    assert again.read_bytes() == out.read_bytes()


LOC = re.compile(r"dvs_capture\.yaml:\d+:\d+: error: components\.dvs\.")


@pytest.mark.parametrize("sets, key, words", [
    (["scene=file"], "file", "needs an event file"),
    (["scene=file", "file=/nonexistent.svpevt"], "file", "/nonexistent.svpevt"),
    (["scene=saccade", "left=/nonexistent.png"], "left", "/nonexistent.png"),
    (["scene=file", "file=tests/configs/dvs_capture.yaml"], "file", "dvs_capture.yaml"),
])
def test_bad_source_keys_exit_2_at_the_entry(stereovp, tmp_path, sets, key, words):
    args = []
    for s in sets:
        args += ["--set", f"components.dvs.{s}"]
    r = stereovp("record-events", CONFIG, *args, "-o", tmp_path / "x.svpevt")
    assert r.rc == 2, r.err
    assert LOC.search(r.err) and f"components.dvs.{key}: " in r.err and words in r.err, r.err
    assert not (tmp_path / "x.svpevt").exists()


BAD = """platform: {{name: bad_dvs}}
cpu: {{frequency: 1.2GHz}}
components:
  ddr: {{type: ddr4, base: 0x0, size: 2GiB}}
  dvs: {{type: dvs_stereo, base: 0xA0200000, {key}}}
"""


@pytest.mark.parametrize("key, words", [
    ("width: 4096", "dvs.yaml:5:52: error: components.dvs.width: '4096' is out of range 0..2048"),
    ("tick: 10ns", "dvs.yaml:5:51: error: components.dvs.tick: tick 10000 ps is below the 1 us resolution"),
    ("scene: video", "dvs.yaml:5:52: error: components.dvs.scene: expected one of rds, saccade, file"),
])
def test_bad_catalog_values_exit_2_with_file_line_col(stereovp, tmp_path, key, words):
    cfg = tmp_path / "dvs.yaml"
    cfg.write_text(BAD.format(key=key))
    r = stereovp("record-events", cfg, "-o", tmp_path / "x.svpevt")
    assert r.rc == 2, r.err
    assert words in r.err, r.err


def test_record_events_needs_a_dvs_source(stereovp, tmp_path):
    r = stereovp("record-events", "tests/configs/pipeline_small.yaml", "-o", tmp_path / "x.svpevt")
    assert r.rc == 2 and "no dvs_stereo component" in r.err
    r = stereovp("record-events", CONFIG, "-c", "dma_left", "-o", tmp_path / "x.svpevt")
    assert r.rc == 2 and "-c dma_left: not a dvs_stereo component" in r.err
