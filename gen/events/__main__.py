"""python3 -m gen.events import-events REC.aedat4 -o OUT.svpevt: what `stereovp import-events` hands over to."""
from __future__ import annotations

import argparse
import sys

from ..cli import parse_args
from . import aedat4, svpevt


def _natural(text: str) -> int:
    value = int(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"'{text}' is negative")
    return value


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="stereovp", description="stereovp event recordings")
    sub = parser.add_subparsers(dest="command", required=True)
    imp = sub.add_parser("import-events", help="convert an aedat4 stereo recording to an event file (.svpevt)")
    imp.add_argument("recording", help="aedat4 file (DV / dv-processing) with the two eyes' event streams")
    imp.add_argument("-o", "--output", required=True, metavar="OUT", help="event file to write (docs/EVENTS.md)")
    imp.add_argument("--left", type=_natural, metavar="ID", help="stream id of the left eye (default: the first event stream)")
    imp.add_argument("--right", type=_natural, metavar="ID", help="stream id of the right eye (default: the second)")
    imp.add_argument("--start-us", type=_natural, default=0, metavar="T",
                     help="skip the first T microseconds after the first event (default 0)")
    imp.add_argument("--duration-us", type=_natural, metavar="T", help="keep T microseconds (default: all)")
    return parser


def main(argv=None) -> int:
    args, status = parse_args(_parser(), argv)
    if args is None:
        return status
    try:
        width, height, rows = aedat4.convert(args.recording, args.left, args.right, args.start_us, args.duration_us)
        svpevt.write(args.output, width, height, rows)
    except svpevt.EventFileError as exc:
        print(f"stereovp import-events: {args.recording}: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"stereovp import-events: {exc.filename or ''}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    left = int((rows["eye"] == 0).sum())
    print(f"stereovp import-events: wrote {args.output}: {width} x {height}, {left} left and "
          f"{len(rows) - left} right events over {int(rows['t'][-1]) + 1 if len(rows) else 0} us")
    return 0


if __name__ == "__main__":
    sys.exit(main())
