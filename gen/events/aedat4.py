"""Reads the two event streams of an aedat4 recording with the `aedat` package
(PyPI, neuromorphicsystems; run.sh installs it into build/pyevents) and turns
them into the event file's rows: times relative to the first event, each eye's
events in read-out order, both merged in processing order."""
from __future__ import annotations

from typing import Dict, List, Optional, Tuple

import numpy as np

from . import svpevt


def _decoder(path: str):
    try:
        import aedat
    except ImportError:
        raise svpevt.EventFileError("reading aedat4 needs the PyPI package aedat (pip install --no-deps "
                                    "aedat==2.3.0; run.sh installs it into build/pyevents)") from None
    try:
        return aedat.Decoder(path)
    except Exception as exc:   # aedat reports every malformed file as a plain exception
        raise svpevt.EventFileError(f"not an aedat4 recording ({exc})") from None


def _event_streams(decoder) -> Dict[int, Tuple[int, int]]:
    return {sid: (s["width"], s["height"]) for sid, s in sorted(decoder.id_to_stream().items())
            if s.get("type") == "events"}


def _pick(streams: Dict[int, Tuple[int, int]], left: Optional[int], right: Optional[int]) -> Tuple[int, int]:
    ids = list(streams)
    if left is None and right is None:
        if len(ids) != 2:
            raise svpevt.EventFileError(f"{len(ids)} event stream(s) ({', '.join(map(str, ids)) or 'none'}): "
                                        "a stereo recording has two; name them with --left ID --right ID")
        return ids[0], ids[1]
    if left is None or right is None:
        raise svpevt.EventFileError("--left and --right go together")
    for flag, sid in (("--left", left), ("--right", right)):
        if sid not in streams:
            raise svpevt.EventFileError(f"{flag} {sid}: no event stream with that id "
                                        f"(event streams: {', '.join(map(str, ids)) or 'none'})")
    if left == right:
        raise svpevt.EventFileError(f"--left and --right are both stream {left}")
    return left, right


def convert(path: str, left: Optional[int] = None, right: Optional[int] = None,
            start_us: int = 0, duration_us: Optional[int] = None) -> Tuple[int, int, np.ndarray]:
    """(width, height, rows) of the recording's window [first + start_us, + duration_us)."""
    decoder = _decoder(path)
    streams = _event_streams(decoder)
    ids = _pick(streams, left, right)
    if streams[ids[0]] != streams[ids[1]]:
        raise svpevt.EventFileError(f"the eyes' sensors differ: {streams[ids[0]]} and {streams[ids[1]]}")
    chunks: Dict[int, List[np.ndarray]] = {ids[0]: [], ids[1]: []}
    try:
        for packet in decoder:
            if packet["stream_id"] in chunks and "events" in packet:
                chunks[packet["stream_id"]].append(packet["events"])
    except Exception as exc:
        raise svpevt.EventFileError(f"a damaged packet ({exc})") from None
    eyes = [np.concatenate(chunks[sid]) if chunks[sid] else np.zeros(0, _empty_dtype()) for sid in ids]
    t = np.concatenate([e["t"] for e in eyes]).astype(np.int64)
    origin = int(t.min()) if len(t) else 0
    rows = np.zeros(len(t), svpevt.RECORD)
    rows["t"] = t - origin
    rows["x"] = np.concatenate([e["x"] for e in eyes])
    rows["y"] = np.concatenate([e["y"] for e in eyes])
    rows["polarity"] = np.concatenate([e["on"] for e in eyes])
    rows["eye"] = np.repeat([0, 1], [len(e) for e in eyes])
    rows["disparity"] = svpevt.NO_DISPARITY
    rows = rows[svpevt.processing_order(rows["t"], rows["eye"])]
    end = None if duration_us is None else start_us + duration_us
    keep = (rows["t"] >= start_us) & (True if end is None else rows["t"] < end)
    rows = rows[keep]
    rows["t"] -= start_us
    width, height = streams[ids[0]]
    return width, height, rows


def _empty_dtype() -> np.dtype:
    return np.dtype([("t", "<u8"), ("x", "<u2"), ("y", "<u2"), ("on", "?")])
