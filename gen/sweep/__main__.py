"""python3 -m gen.sweep sweep SPEC -o DIR | plot DIR: what `stereovp sweep` and `stereovp plot` hand over to."""
from __future__ import annotations

import argparse
import os
import sys

from ..cli import parse_args
from ..errors import GenError


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="stereovp", description="stereovp design-space exploration")
    sub = parser.add_subparsers(dest="command", required=True)
    sweep = sub.add_parser("sweep", help="run a sweep spec's points, one table row per point")
    sweep.add_argument("spec", help="sweep spec (YAML)")
    sweep.add_argument("-o", "--output", required=True, metavar="DIR",
                       help="results directory (results.csv, results.parquet, points/); finished points are kept")
    sweep.add_argument("-j", "--workers", type=int, default=os.cpu_count() or 1, metavar="N",
                       help="local parallel runs (default: the number of cores)")
    sweep.add_argument("--dask", metavar="SCHEDULER",
                       help="run the points on a dask.distributed cluster, e.g. tcp://10.0.0.5:8786")
    plot = sub.add_parser("plot", help="Pareto fronts and sensitivities of a sweep's results")
    plot.add_argument("directory", metavar="DIR", help="a `stereovp sweep` results directory")
    plot.add_argument("-o", "--output", metavar="OUT", help="where the plots go (default: DIR/plots)")
    return parser


def main(argv=None) -> int:
    args, status = parse_args(_parser(), argv)
    if args is None:
        return status
    from .runner import SetupError
    try:
        if args.command == "sweep":
            if args.workers < 1:
                print(f"stereovp sweep: -j {args.workers}: need at least 1 worker", file=sys.stderr)
                return 2
            from . import runner
            return runner.run(args.spec, args.output, args.workers, args.dask, [])
        from . import plot
        return plot.run(args.directory, args.output)
    except GenError as exc:
        for diag in exc.diagnostics:
            print(diag, file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"stereovp {args.command}: {exc.filename or ''}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except SetupError as exc:
        print(f"stereovp {args.command}: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"stereovp {args.command}: interrupted; finished points are kept", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
