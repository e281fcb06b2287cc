"""python3 -m gen.config CONFIG [--set KEY.PATH=VALUE ...]: print resolved JSON or errors (exit 2)."""
from __future__ import annotations

import argparse
import json
import sys

from ..errors import GenError
from ..catalog_hash import catalog_hash
from . import load_config


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m gen.config",
                                     description="Validate a stereovp SoC config and print it resolved as JSON.")
    parser.add_argument("config", help="SoC YAML file")
    parser.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY.PATH=VALUE",
                        help="override a value (validated like the file); repeatable")
    args = parser.parse_args(argv)
    try:
        resolved = load_config(args.config, args.sets)
    except GenError as exc:
        for diag in exc.diagnostics:
            print(diag, file=sys.stderr)
        return 2
    resolved["_catalog_hash"] = catalog_hash()
    json.dump(resolved, sys.stdout, indent=2, allow_nan=False)  # the VP parses strict JSON
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
