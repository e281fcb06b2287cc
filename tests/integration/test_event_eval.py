"""`stereovp eval --events` on files written here from docs/EVENTS.md alone
(an independent writer of the event file and the stream words), PCM worked
out by hand."""
import struct


def recording(path, width, height, events):
    """events: (t_us, x, y, polarity, eye, gt) with ground truth."""
    data = b"SVPEVT1\n" + struct.pack("<HHIQ", width, height, 1, len(events))
    for t, x, y, p, eye, gt in events:
        data += struct.pack("<QHHBBBB", t, x, y, p, eye, gt, 0)
    path.write_bytes(data)


def disparity_words(path, events, tail=b""):
    """events: (t_us, x, y, d, polarity); END at the last time, then `tail`."""
    words = [t | x << 32 | y << 43 | d << 54 | p << 62 for t, x, y, d, p in events]
    words.append(1 << 63 | events[-1][0])
    path.write_bytes(b"".join(struct.pack("<Q", w) for w in words) + tail)


def test_pcm_of_a_dump_against_a_recording(stereovp, tmp_path):
    # GT: pixel (3, 1) has d = 4 from t = 10, d = 7 from t = 100; (5, 0) d = 2.
    recording(tmp_path / "rec.svpevt", 8, 2, [(10, 3, 1, 1, 0, 4), (10, 0, 1, 1, 1, 255), (20, 5, 0, 0, 0, 2),
                                              (100, 3, 1, 0, 0, 7)])
    # errors: 0, 1, 3 (7 vs 4 at t = 50), 2 (5 vs 7 at t = 120), 0; one event with no GT (6, 0)
    disparity_words(tmp_path / "out.bin", [(15, 3, 1, 4, 1), (30, 5, 0, 3, 0), (50, 3, 1, 7, 0), (120, 3, 1, 5, 0),
                                           (130, 5, 0, 2, 1), (130, 6, 0, 1, 1)], tail=b"\xff" * 16)
    r = stereovp("eval", "--events", tmp_path / "out.bin", "--gt-events", tmp_path / "rec.svpevt", report=False)
    assert r.rc == 0, r.err
    assert r.out.strip() == ("PCM(1)  60.00%  PCM(2)  80.00%  PCM(3) 100.00%  mean error 1.20 px  "
                             "(5 of 6 events with ground truth)")


def test_a_dump_without_end_is_refused(stereovp, tmp_path):
    (tmp_path / "out.bin").write_bytes(struct.pack("<Q", 5 | 3 << 32))
    recording(tmp_path / "rec.svpevt", 8, 2, [(10, 3, 1, 1, 0, 4)])
    r = stereovp("eval", "--events", tmp_path / "out.bin", "--gt-events", tmp_path / "rec.svpevt", report=False)
    assert r.rc == 2
    assert "out.bin: no END word" in r.err
