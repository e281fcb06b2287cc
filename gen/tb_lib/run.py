"""Runs the cocotb benches of this output with Icarus Verilog.

    python3 tb/run.py                 every bench of tb/benches.json
    python3 tb/run.py NAME...         those benches (an instance, a register file, a FIFO)
    python3 tb/run.py --list          their names
    python3 tb/run.py NAME --set KEY=VALUE...   a bench with entries of its MODEL changed
                                      (VALUE as JSON: --set seed=7 --set m_half_ps=6821), and
                                      its HDL parameter KEY in capitals where it has one
                                      (--set depth=8 builds a FIFO with DEPTH 8)

Needs cocotb and cocotbext-axi (pip install cocotb cocotbext-axi; the versions
stereovp pins are in its run.sh) and iverilog/vvp. Builds into tb/sim_build/NAME (plus the overrides);
prints PASS or FAIL per bench and exits 0 only when every test of every bench passed.
"""
import json
import os
import sys
from pathlib import Path

HERE = os.path.dirname(os.path.abspath(__file__))


def run_bench(name, bench, overrides):
    from cocotb_tools.check_results import get_results
    from cocotb_tools.runner import get_runner
    root = os.path.dirname(HERE)
    tag = "".join(f"-{k}={v}" for k, v in sorted(overrides.items()))
    build = os.path.join(HERE, "sim_build", name + tag)
    params = {k: overrides.get(k.lower(), v) for k, v in bench["parameters"].items()}
    runner = get_runner("icarus")
    runner.build(sources=[os.path.join(root, f) for f in bench["sources"]], hdl_toplevel=bench["toplevel"],
                 parameters=params, build_dir=build, timescale=("1ns", "1ps"), always=True)
    xml = Path(build) / "results.xml"
    if xml.exists():
        xml.unlink()
    try:
        runner.test(test_module=bench["test_module"], hdl_toplevel=bench["toplevel"], build_dir=build,
                    test_dir=HERE, results_xml=xml, seed=bench.get("seed", 1),
                    extra_env={"STEREOVP_TB_SET": json.dumps(overrides), "PYTHONPATH": os.pathsep.join([HERE] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])})
    except SystemExit:
        pass
    if not xml.exists():
        return False
    tests, failed = get_results(xml)
    return tests > 0 and failed == 0


def main(argv):
    os.environ.pop("PYTEST_CURRENT_TEST", None)     # a runner under pytest would exit at a failure
    with open(os.path.join(HERE, "benches.json")) as fh:
        benches = json.load(fh)
    if argv == ["--list"]:
        print("\n".join(benches))
        return 0
    overrides = {}
    while "--set" in argv:
        i = argv.index("--set")
        key, eq, value = (argv[i + 1] if i + 1 < len(argv) else "").partition("=")
        try:
            overrides[key] = json.loads(value) if eq and key else None
        except ValueError:
            overrides[key] = None
        if overrides[key] is None:
            print(f"run.py: --set needs KEY=VALUE with a JSON value, got {argv[i + 1:i + 2]}", file=sys.stderr)
            return 2
        del argv[i:i + 2]
    unknown = [n for n in argv if n not in benches]
    if unknown:
        print(f"run.py: no bench {', '.join(unknown)} (--list shows them)", file=sys.stderr)
        return 2
    failed = [n for n in (argv or list(benches)) if not run_bench(n, benches[n], overrides)]
    for n in argv or benches:
        print(f"{'FAIL' if n in failed else 'PASS'} {n}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
