"""What the Python subcommands of `stereovp` share."""
from __future__ import annotations

import argparse
from typing import Optional, Sequence, Tuple


def parse_args(parser: argparse.ArgumentParser,
               argv: Optional[Sequence[str]]) -> Tuple[Optional[argparse.Namespace], int]:
    """(args, 0), or (None, status) once argparse has printed usage (2) or --help (0):
    the subcommand returns the status instead of argparse exiting for it."""
    try:
        return parser.parse_args(argv), 0
    except SystemExit as exc:
        return None, int(exc.code or 0)
