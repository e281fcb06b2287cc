"""The event file (.svpevt) of docs/EVENTS.md, written from numpy columns.
models/kernels/aer.h is the reader the VP and the tools use; this writer keeps
to the same rules so that every file it writes is one aer.h accepts."""
from __future__ import annotations

import numpy as np

MAGIC = b"SVPEVT1\n"
MAX_SENSOR = 2048
MAX_TIME_US = 1 << 32
NO_DISPARITY = 255
RECORD = np.dtype([("t", "<u8"), ("x", "<u2"), ("y", "<u2"), ("polarity", "u1"), ("eye", "u1"),
                   ("disparity", "u1"), ("reserved", "u1")])


class EventFileError(ValueError):
    """What makes the events unfit for the file, in words for the user."""


def processing_order(t: np.ndarray, eye: np.ndarray) -> np.ndarray:
    """The file's order: by time, left (0) before right (1) at equal times, each
    eye in its read-out order (a stable sort keeps the recording's order)."""
    return np.lexsort((np.arange(len(t)), eye, t))


def write(path: str, width: int, height: int, events: np.ndarray) -> None:
    """Writes RECORD rows, already in processing order and without ground truth."""
    if not (1 <= width <= MAX_SENSOR and 1 <= height <= MAX_SENSOR):
        raise EventFileError(f"sensor {width} x {height}: the event file holds 1..{MAX_SENSOR} a side")
    if len(events):
        if np.any(np.diff(events["t"].astype(np.int64)) < 0):
            raise EventFileError("time stamps decrease")
        if int(events["t"][-1]) >= MAX_TIME_US:
            raise EventFileError(f"the events span {int(events['t'][-1])} us, more than the 2^32 us "
                                 "(71.6 minutes) a stream word's time stamp holds: take a shorter window")
        if int(events["x"].max()) >= width or int(events["y"].max()) >= height:
            raise EventFileError(f"an event lies outside the {width} x {height} sensor")
    header = MAGIC + np.array([width, height], "<u2").tobytes() + np.array([0], "<u4").tobytes() + \
        np.array([len(events)], "<u8").tobytes()
    with open(path, "wb") as out:
        out.write(header)
        out.write(events.astype(RECORD, copy=False).tobytes())
