"""python3 -m gen CONFIG -o OUTDIR | python3 -m gen --cxx-regs OUTDIR

Exit status 0 on success, 2 on any bad input (config or catalog); on error
nothing is written (outputs are staged and moved into place at the end).
"""
from __future__ import annotations

import argparse
import sys
from typing import List, Optional

from . import catalog as catalog_mod
from .config import load_config
from .errors import GenError
from .generators import CONFIG_GENERATORS, CatalogHashHeader, CxxModel, CxxRegs, OutputDir, make_env


def generate_cxx(outdir: str) -> List[str]:
    cat = catalog_mod.load()
    env = make_env()
    # Unchanged headers keep their timestamps, so a catalog edit recompiles only its users.
    with OutputDir(outdir, keep_unchanged=True) as out:
        for gen in (CxxRegs(cat, env), CxxModel(cat, env), CatalogHashHeader(cat, env)):
            gen.generate(None, out)
    return out.files


def generate_soc(config_path: str, outdir: str, sets: Optional[List[str]] = None) -> List[str]:
    cat = catalog_mod.load()
    config = load_config(config_path, sets or [], catalog=cat)
    env = make_env()
    gens = [g(cat, env) for g in CONFIG_GENERATORS]
    for g in gens:          # every check before the first byte is written
        g.validate(config)
    with OutputDir(outdir) as out:
        for g in gens:
            g.generate(config, out)
    return out.files


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m gen",
                                     description="Generate RTL, soc.h, C++ register definitions and docs.")
    parser.add_argument("config", nargs="?", help="SoC YAML file")
    parser.add_argument("-o", "--output", metavar="OUTDIR", help="output directory for CONFIG")
    parser.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY.PATH=VALUE",
                        help="override a config value (validated like the file)")
    parser.add_argument("--cxx-regs", metavar="OUTDIR",
                        help="write the C++ register and model headers of every catalog type (no config)")
    args = parser.parse_args(argv)
    if not args.cxx_regs and not (args.config and args.output):
        parser.print_usage(sys.stderr)
        print("error: give CONFIG -o OUTDIR, or --cxx-regs OUTDIR", file=sys.stderr)
        return 2
    try:
        if args.cxx_regs:
            generate_cxx(args.cxx_regs)
        if args.config:
            if not args.output:
                print("error: CONFIG needs -o OUTDIR", file=sys.stderr)
                return 2
            generate_soc(args.config, args.output, args.sets)
    except GenError as exc:
        for diag in exc.diagnostics:
            print(diag, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
