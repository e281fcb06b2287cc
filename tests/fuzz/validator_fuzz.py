#!/usr/bin/env python3
"""In-process mutation fuzzer of the config validator (gen.config.load_config).

Seeds: configs/*.yaml, tests/configs/*.yaml, tests/configs/bad/*.yaml and
tests/fuzz/corpus/validator/*. Each input is a seed mutated byte-wise and
YAML-wise (structure tokens, aliases, tags, numbers at the edges), sometimes
with a mutated --set override. The validator must answer every input with a
resolved config or a GenError (its diagnostics, FILE:LINE:COL) within
--timeout seconds; anything else is a failure: the input is saved under
--artifacts and the run exits 1.

    python3 tests/fuzz/validator_fuzz.py --seconds 60      # what ctest -L fuzz runs
    python3 tests/fuzz/validator_fuzz.py --runs 1000000    # the long run
    python3 tests/fuzz/validator_fuzz.py --replay          # the seeds once (ctest -L unit)
"""
from __future__ import annotations

import argparse
import glob
import json
import os
import random
import signal
import sys
import tempfile
import time
import traceback

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)

from gen import catalog as catalog_mod  # noqa: E402
from gen.config import load_config  # noqa: E402
from gen.errors import GenError  # noqa: E402

TOKENS = [b"&a ", b"*a", b"&b [*a, *a, *a, *a]", b"!!int ", b"!!float ", b"!!bool ", b"!!str ", b"!!timestamp ",
          b"!!binary ", b"!!set ", b"!!python/object:os.system ", b"{", b"}", b"[", b"]", b": ", b"- ", b"? ",
          b"\t", b"\n", b"  ", b"#", b"'", b'"', b"|", b">", b"~", b"null", b"<<: *a", b"---", b"...", b"%YAML 1.1",
          b".nan", b".inf", b"-.inf", b"1e999", b"-1", b"0x", b"0xFFFFFFFFFFFFFFFF", b"0x10000000000000000",
          b"18446744073709551616", b"9" * 5000, b"0x" + b"f" * 5000, b"1.5", b"0.1ps", b"GHz", b"MiB", b"TiB",
          b"MT/s", b"\xff", b"\xfe\xff", b"\x00", b"\xef\xbb\xbf", b"\\u0000", b"2024-01-01", b"yes", b"no",
          b"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[",
          b"type: ", b"base: ", b"streams:", b"from: ", b"to: ", b"components:", b"census_bits: ", b"window: "]
SET_KEYS = ["cpu.frequency", "cpu.cpi", "cpu.quantum", "components.ddr.base", "components.ddr.size",
            "components.dma0.max_burst", "streams[0].depth", "streams.0.to", "interconnect.ports.hp0.clock",
            "components.hamming.census_bits", "cpu", "", "a..b", "streams[99].x"]


class Timeout(Exception):
    pass


def seeds():
    files = sorted(glob.glob(os.path.join(ROOT, "configs", "*.yaml"))) + \
        sorted(glob.glob(os.path.join(ROOT, "tests", "configs", "*.yaml"))) + \
        sorted(glob.glob(os.path.join(ROOT, "tests", "configs", "bad", "*.yaml"))) + \
        sorted(glob.glob(os.path.join(ROOT, "tests", "fuzz", "corpus", "validator", "*")))
    return [open(f, "rb").read() for f in files]


def mutate(rng: random.Random, data: bytes, pool) -> bytes:
    b = bytearray(data)
    for _ in range(1 if rng.random() < 0.7 else rng.randint(2, 6)):
        choice = rng.randrange(8)
        pos = rng.randint(0, len(b))
        if choice == 0 and b:                       # flip a bit
            i = rng.randrange(len(b))
            b[i] ^= 1 << rng.randrange(8)
        elif choice == 1:                           # random bytes
            b[pos:pos] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
        elif choice == 2 and b:                     # delete a range
            del b[pos:pos + rng.randint(1, 64)]
        elif choice == 3:                           # a YAML token
            b[pos:pos] = rng.choice(TOKENS)
        elif choice == 4 and b:                     # duplicate a chunk
            i = rng.randrange(len(b))
            b[pos:pos] = b[i:i + rng.randint(1, 200)]
        elif choice == 5:                           # a line of another seed
            lines = rng.choice(pool).split(b"\n")
            b[pos:pos] = rng.choice(lines) + b"\n"
        elif choice == 6:                           # replace a number by an edge value
            digits = [i for i, c in enumerate(b) if 48 <= c <= 57]
            if digits:
                i = rng.choice(digits)
                b[i:i + 1] = rng.choice([b"0", b"-1", b"18446744073709551616", b".nan", b"4096", b"1e999", b"65"])
        elif b:                                     # swap two lines
            lines = bytes(b).split(b"\n")
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
            b = bytearray(b"\n".join(lines))
    return bytes(b[:1 << 20])


def random_set(rng: random.Random) -> str:
    value = rng.choice([b"1GHz", b".nan", b"-1", b"0x10000000000000000", b"[1, 2]", b"{a: 1}", b"!!int x",
                        b"&a [*a]", b"", b"\xff", b"1e999", b"hp9"]).decode("utf-8", "replace")
    return f"{rng.choice(SET_KEYS)}={value}"


def check_one(data: bytes, sets, path: str, catalog, timeout: float) -> str:
    """'ok', 'rejected', or raises for a failure."""
    with open(path, "wb") as fh:
        fh.write(data)
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        resolved = load_config(path, sets, catalog=catalog)
        json.dumps(resolved, allow_nan=False)   # what the VP parses
        return "ok"
    except GenError as exc:
        if not exc.diagnostics:
            raise AssertionError("GenError without a diagnostic")
        for d in exc.diagnostics:
            if not str(d).startswith(f"{path}:") and not str(d).startswith("--set ") and d.loc.file != path:
                raise AssertionError(f"diagnostic without the file's location: {d}")
        return "rejected"
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=0, help="stop after this long")
    parser.add_argument("--runs", type=int, default=0, help="stop after this many inputs")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds one input may take")
    parser.add_argument("--artifacts", default=os.path.join(tempfile.gettempdir(), "stereovp-validator-fuzz"))
    parser.add_argument("--replay", action="store_true", help="check every seed once, unmutated")
    args = parser.parse_args()
    if not (args.seconds or args.runs or args.replay):
        parser.error("give --seconds, --runs or --replay")

    def on_alarm(*_):
        raise Timeout()
    signal.signal(signal.SIGALRM, on_alarm)
    catalog = catalog_mod.load()
    pool = seeds()
    rng = random.Random(args.seed)
    counts = {"ok": 0, "rejected": 0}
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="validator-fuzz-") as tmp:
        path = os.path.join(tmp, "input.yaml")
        n = 0
        while True:
            if args.replay:
                if n == len(pool):
                    break
                data, sets = pool[n], []
            else:
                if (args.runs and n >= args.runs) or (args.seconds and time.monotonic() - start >= args.seconds):
                    break
                data = mutate(rng, rng.choice(pool), pool)
                sets = [random_set(rng)] if rng.random() < 0.2 else []
            n += 1
            try:
                counts[check_one(data, sets, path, catalog, args.timeout)] += 1
            except Exception as exc:   # noqa: BLE001 - any other exception is the bug we look for
                os.makedirs(args.artifacts, exist_ok=True)
                saved = os.path.join(args.artifacts, f"failure-{n}.yaml")
                with open(saved, "wb") as fh:
                    fh.write(data)
                kind = "timeout" if isinstance(exc, Timeout) else type(exc).__name__
                print(f"validator: FAILURE ({kind}) on input {n}, saved to {saved}, --set {sets}", file=sys.stderr)
                traceback.print_exc()
                return 1
    elapsed = time.monotonic() - start
    print(f"validator: {n} inputs in {elapsed:.1f} s ({n / max(elapsed, 1e-9):.0f}/s): "
          f"{counts['ok']} accepted, {counts['rejected']} rejected with diagnostics, 0 failures")
    return 0


if __name__ == "__main__":
    sys.exit(main())
