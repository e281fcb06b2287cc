"""cocotb support of the generated benches, copied into each output as tb/stereovp_tb.

regmodel: the catalog's register semantics (no cocotb needed); monitors: passive
AXI4-Lite and AXI4-Stream protocol checkers; regs_bench, block_bench, fifo_bench:
the tests the generated bench modules call; run.py (beside this package in the
output) builds and runs a bench with Icarus through cocotb's runner.
"""
import json
import os


def settings(model):
    """The bench's MODEL with run.py's `--set KEY=VALUE` overrides (STEREOVP_TB_SET)."""
    return {**model, **json.loads(os.environ.get("STEREOVP_TB_SET", "{}"))}
