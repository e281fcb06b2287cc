"""stereovp import-events: aedat4 stereo recordings (written by iniVation's
dv-processing, tests/integration/data/make_aedat4.py) to the event file of
docs/EVENTS.md, checked byte by byte against the formulas the recordings were
written from."""
import struct

import pytest

from conftest import BIN, ROOT

DATA = ROOT / "tests/integration/data"
ORIGIN = 1_600_000_000_000_000
W, H = 64, 48

pytestmark = pytest.mark.skipif(not (BIN.parent.parent / "pyevents" / "aedat").is_dir(),
                                reason="aedat (PyPI) is not installed beside this stereovp (run.sh installs it)")


def recorded(eye, count=200):
    """make_aedat4.py's events of one eye: (t, x, y, on)."""
    return [(ORIGIN + 37 * i + (0 if eye == 0 or i % 5 == 0 else 11), (7 * i + 5 * eye) % W, (3 * i + eye) % H,
             (i + eye) % 3 == 0) for i in range(count)]


def expected(start=0, duration=None):
    """Processing order: by time, left before right at equal times, each eye in its order."""
    rows = [(t - ORIGIN, eye, i, x, y, on) for eye in (0, 1) for i, (t, x, y, on) in enumerate(recorded(eye))]
    rows.sort(key=lambda r: (r[0], r[1], r[2]))
    end = float("inf") if duration is None else start + duration
    return [(t - start, x, y, int(on), eye) for t, eye, _, x, y, on in rows if start <= t < end]


def read(path):
    data = path.read_bytes()
    assert data[:8] == b"SVPEVT1\n"
    width, height, flags, count = struct.unpack_from("<HHIQ", data, 8)
    assert len(data) == 24 + 16 * count
    events = []
    for k in range(count):
        t, x, y, pol, eye, gt, reserved = struct.unpack_from("<QHHBBBB", data, 24 + 16 * k)
        assert (gt, reserved) == (255, 0)
        events.append((t, x, y, pol, eye))
    return (width, height, flags), events


def test_a_stereo_recording_becomes_an_event_file(stereovp, tmp_path):
    out = tmp_path / "rec.svpevt"
    r = stereovp("import-events", DATA / "stereo_64x48.aedat4", "-o", out)
    assert r.rc == 0, r.err
    header, events = read(out)
    assert header == (W, H, 0)
    assert events == expected()
    assert "200 left and 200 right events" in r.out


def test_a_window_and_named_streams(stereovp, tmp_path):
    """--right 0 --left 1 swaps the eyes; the window keeps [1000, 3000) us and restarts at 0."""
    out = tmp_path / "win.svpevt"
    r = stereovp("import-events", DATA / "stereo_64x48.aedat4", "-o", out, "--start-us", "1000", "--duration-us", "2000")
    assert r.rc == 0, r.err
    assert read(out)[1] == expected(1000, 2000)
    r = stereovp("import-events", DATA / "stereo_64x48.aedat4", "-o", out, "--left", "1", "--right", "0")
    assert r.rc == 0, r.err
    swapped = read(out)[1]
    assert sorted((t, x, y, p, 1 - e) for t, x, y, p, e in swapped) == sorted(expected())
    assert [e for *_, e in swapped[:2]] == [0, 1] and swapped[0][0] == swapped[1][0] == 0


@pytest.mark.parametrize("args,message", [
    (["mono_64x48.aedat4"], "1 event stream(s) (0): a stereo recording has two"),
    (["stereo_64x48.aedat4", "--left", "0", "--right", "5"], "--right 5: no event stream with that id"),
    (["stereo_64x48.aedat4", "--left", "0"], "--left and --right go together"),
    (["stereo_64x48.aedat4", "--left", "1", "--right", "1"], "--left and --right are both stream 1"),
    (["make_aedat4.py"], "not an aedat4 recording"),
])
def test_bad_recordings_are_refused(stereovp, tmp_path, args, message):
    out = tmp_path / "x.svpevt"
    r = stereovp("import-events", DATA / args[0], "-o", out, *args[1:])
    assert r.rc == 2 and message in r.err, r.err
    assert not out.exists()


def test_bad_flags_and_paths(stereovp, tmp_path):
    r = stereovp("import-events", DATA / "stereo_64x48.aedat4", "-o", tmp_path / "x", "--start-us", "-5")
    assert r.rc == 2 and "'-5' is negative" in r.err
    r = stereovp("import-events", DATA / "stereo_64x48.aedat4", "-o", tmp_path / "no" / "dir" / "x.svpevt")
    assert r.rc == 2 and "No such file or directory" in r.err
    r = stereovp("import-events", tmp_path / "missing.aedat4", "-o", tmp_path / "x")
    assert r.rc == 2 and "missing.aedat4" in r.err
