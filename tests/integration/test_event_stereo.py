"""The event-camera stereo SoCs end to end (configs/events_rds.yaml and
events_aloe.yaml): the event_stereo firmware runs the DVS pair into the
spiking network and the S2MM into DDR. The disparity events in DDR equal,
word for word, those of the plain network (build/bench/event_stereo --write:
the kernels called directly, no SystemC) on the same recording; the
firmware's counts agree with the recording `stereovp record-events` writes
for the same config; the seed's random-dot stereogram meets the issue's
PCM(1) >= 90%; a refused parameter and a too-small events buffer end as
documented."""
import re
import struct
import subprocess

import pytest

from conftest import BIN

BENCH = BIN.parent.parent / "bench" / "event_stereo"
DUMP = "4096x2048"  # the configs' 8 MiB events buffer as raw8
SECONDS = {"rds": 0.03, "aloe": 0.02}
CONFIGS = {"rds": "configs/events_rds.yaml", "aloe": "configs/events_aloe.yaml"}
FIRMWARE = {"rds": "event_stereo", "aloe": "event_stereo_aloe"}
# bench/event_stereo's Aloe network: theta_d 3072 (the block's reset value is the RDS's 1024).
ARGV = {"rds": [], "aloe": ["--dd-threshold", "3072"]}


def words_until_end(data):
    """The bytes of a disparity word stream up to and including END (docs/EVENTS.md)."""
    for i in range(0, len(data) - 7, 8):
        w = int.from_bytes(data[i:i + 8], "little")
        if w >> 63 and (w >> 54) & 0xFF == 0:
            return data[:i + 8]
    raise AssertionError("no END word in the dump")


def recording_events(path):
    """Left and right event counts and the last event's time (us) of an event file, by docs/EVENTS.md."""
    data = path.read_bytes()
    n = struct.unpack_from("<Q", data, 16)[0]
    eyes = [data[24 + 16 * i + 13] for i in range(n)]
    return eyes.count(0), eyes.count(1), struct.unpack_from("<Q", data, 24 + 16 * (n - 1))[0]


@pytest.fixture(scope="module")
def bench_files(tmp_path_factory):
    """The plain network's recordings and outputs of both scenes."""
    if not BENCH.exists():
        pytest.skip(f"{BENCH} not built")
    out = tmp_path_factory.mktemp("bench")
    for scene, seconds in SECONDS.items():
        subprocess.run([str(BENCH), "--scene", scene, "--seconds", str(seconds), "--write", str(out)], check=True,
                       capture_output=True, timeout=600)
    return out


def run_scene(stereovp, tmp_path, scene, extra_sets=(), argv=None, dump=True):
    sets = ["--set", f"components.dvs.duration={SECONDS[scene]}s", *extra_sets]
    dumps = ["--dump", f"events:{DUMP}:raw8@{tmp_path / 'events.bin'}"] if dump else []
    r = stereovp("run", CONFIGS[scene], *sets, *dumps, firmware=FIRMWARE[scene],
                 argv=ARGV[scene] if argv is None else argv, timeout=600)
    return r, sets


@pytest.mark.parametrize("scene", ["rds", "aloe"])
def test_vp_equals_the_plain_network(stereovp, tmp_path, bench_files, scene):
    r, sets = run_scene(stereovp, tmp_path, scene)
    assert r.rc == 0, r.out + r.err
    assert "event_stereo: PASS" in r.out
    vp = words_until_end((tmp_path / "events.bin").read_bytes())
    plain = (bench_files / f"{scene}_net.bin").read_bytes()
    assert vp[:-8] == plain[:-8]  # the disparity events, word for word

    rec = tmp_path / "rec.svpevt"
    rr = stereovp("record-events", CONFIGS[scene], *sets, "-o", rec, report=False)
    assert rr.rc == 0, rr.err
    assert rec.read_bytes() == (bench_files / f"{scene}.svpevt").read_bytes()
    left, right, last_us = recording_events(rec)
    # END carries the later of the inputs' ENDs: the recording's length, or just after its last
    # event when the read-out delayed that beyond it (the plain stream's END: its last output's time).
    assert int.from_bytes(vp[-8:], "little") == 1 << 63 | max(round(SECONDS[scene] * 1e6), last_us + 1)
    m = re.search(r"(\d+) left \+ (\d+) right events .* -> (\d+) processed, (\d+) dropped", r.out)
    assert m and [int(g) for g in m.groups()] == [left, right, left + right, 0]
    outputs = int(re.search(r"-> (\d+) disparity events", r.out).group(1))
    assert outputs * 8 + 8 == len(vp)

    # The block's report: what it measured within the bound its clock and lanes allow.
    snn = r.report["components"]["snn"]
    assert snn["events"] == left + right and snn["outputs"] == outputs


def test_rds_meets_the_pcm_target(stereovp, tmp_path):
    r, sets = run_scene(stereovp, tmp_path, "rds")
    assert r.rc == 0, r.out + r.err
    rec = tmp_path / "rec.svpevt"
    assert stereovp("record-events", CONFIGS["rds"], *sets, "-o", rec, report=False).rc == 0
    e = stereovp("eval", "--events", tmp_path / "events.bin", "--gt-events", rec, report=False)
    assert e.rc == 0, e.err
    pcm1 = float(re.search(r"PCM\(1\)\s+([\d.]+)%", e.out).group(1))
    assert pcm1 >= 90.0, e.out  # issue 12's target (the seed's network: 91.5% on its scenes)


def test_a_refused_parameter_exits_2(stereovp, tmp_path):
    # theta_c must lie in (w, 2w] = (256, 512]: the block refuses the start and says which register.
    r, _ = run_scene(stereovp, tmp_path, "rds", argv=["--cd-threshold", "600"])
    assert r.rc == 2, r.out + r.err
    assert "refused its start" in r.out
    assert "CD_THRESHOLD" in r.err


def test_a_full_events_buffer_is_reported(stereovp, tmp_path):
    # 4 KiB hold 512 words: the packet outgrows the S2MM's length (PG021: DMAIntErr, the channel halts).
    r, _ = run_scene(stereovp, tmp_path, "rds", argv=["--capacity", "4096"], dump=False)
    assert r.rc == 1, r.out + r.err
    assert "events S2MM error" in r.out and "longer than the 4096 bytes armed" in r.out
