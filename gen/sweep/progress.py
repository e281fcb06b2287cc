"""The sweep's progress line on stderr: done / failed / remaining and the ETA."""
from __future__ import annotations

import sys
import time


class Progress:
    def __init__(self, total: int, done: int, failed: int, resumed: int, stream=sys.stderr):
        """done: points with a row before any run (resumed ones and those the validator rejected)."""
        self.total, self.done, self.failed = total, done, failed
        self.ran_before = done
        self.stream = stream
        self.tty = stream.isatty()
        self.start = time.monotonic()
        self.last_print = 0.0
        if resumed:
            print(f"stereovp sweep: {resumed} points already done (resumed)", file=stream)

    def advance(self, failed: bool) -> None:
        self.done += 1
        self.failed += int(failed)
        now = time.monotonic()
        # A terminal gets a line redrawn in place; a log one line per second at most.
        if self.tty or now - self.last_print >= 1.0 or self.done == self.total:
            self.last_print = now
            self._print(now)

    def line(self, now: float) -> str:
        ran = self.done - self.ran_before
        remaining = self.total - self.done
        eta = "--" if ran == 0 else _clock((now - self.start) / ran * remaining)
        return (f"stereovp sweep: {self.done}/{self.total} done, {self.failed} failed, "
                f"{remaining} remaining, ETA {eta}")

    def _print(self, now: float) -> None:
        end = "" if self.tty else "\n"
        prefix = "\r\x1b[K" if self.tty else ""
        self.stream.write(prefix + self.line(now) + end)
        self.stream.flush()

    def finish(self) -> None:
        if self.tty and self.done > self.ran_before:
            self.stream.write("\n")
        elapsed = time.monotonic() - self.start
        ran = self.done - self.ran_before
        print(f"stereovp sweep: {ran} new points in {elapsed:.1f} s, {self.failed} of {self.total} "
              f"not ok (failed or invalid)", file=self.stream)


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"
