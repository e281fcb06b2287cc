"""Writes the aedat4 recordings test_import_events.py converts, with iniVation's
own writer (dv-processing, PyPI; not needed to run the tests):
    pip install --target /tmp/dv dv-processing==2.1.1 --no-deps
    PYTHONPATH=/tmp/dv python3 tests/integration/data/make_aedat4.py
The events are the formulas of events() below, which the test repeats."""
import os

import dv_processing as dv

HERE = os.path.dirname(os.path.abspath(__file__))
ORIGIN = 1_600_000_000_000_000   # DV stamps in microseconds since the epoch
SIZE = (64, 48)


def events(eye, count=200):
    """(t, x, y, on) of one eye; every fifth right event at the time of a left one."""
    for i in range(count):
        t = ORIGIN + 37 * i + (0 if eye == 0 or i % 5 == 0 else 11)
        yield t, (7 * i + 5 * eye) % SIZE[0], (3 * i + eye) % SIZE[1], (i + eye) % 3 == 0


def store(items):
    s = dv.EventStore()
    for t, x, y, on in items:
        s.push_back(t, x, y, on)
    return s


def stereo():
    left = dv.io.MonoCameraWriter.EventOnlyConfig("DVXplorer_left", SIZE)
    right = dv.io.MonoCameraWriter.EventOnlyConfig("DVXplorer_right", SIZE)
    writer = dv.io.StereoCameraWriter(os.path.join(HERE, "stereo_64x48.aedat4"), left, right)
    for eye, out in ((0, writer.left), (1, writer.right)):
        items = list(events(eye))
        for k in range(0, len(items), 50):   # four packets per eye
            out.writeEvents(store(items[k:k + 50]))


def mono():
    writer = dv.io.MonoCameraWriter(os.path.join(HERE, "mono_64x48.aedat4"),
                                    dv.io.MonoCameraWriter.EventOnlyConfig("DVXplorer", SIZE))
    writer.writeEvents(store(events(0, 20)))


if __name__ == "__main__":
    stereo()
    mono()
