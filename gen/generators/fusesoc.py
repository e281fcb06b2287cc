"""FuseSoC CAPI2 cores (fusesoc/*.core).

One core per hls instance, named stereovp:<platform>:<instance>:1.0, with the
block's RTL, the instance's parameter values as the core's defaults and three
targets: `lint` (Verilator -Wall), `sim` (edalize's sim flow: Icarus runs the
instance's cocotb bench, tb/<instance>_test.py, the one tb/run.py runs) and
`synth` (Vivado, ZU9EG); one core stereovp:<platform>:pl_top:1.0 with the whole
RTL and the clock constraints. File paths are relative to the core file, so the
output directory can be moved as a whole (`fusesoc --cores-root OUTDIR/fusesoc`).
"""
from __future__ import annotations

from typing import Any, Dict, List, Optional

import yaml

from .base import Generator, OutputDir
from .cocotb_benches import PACKAGE, bench_pymodule, package_files
from .pl_top import top_model
from .rtl import block_modules, verilog_params

VERSION = "1.0"
# The Zynq UltraScale+ of the platforms (ZCU102's ZU9EG); an FPGA engineer
# targeting another device overrides the Vivado part in the target or the Tcl.
PART = "xczu9eg-ffvb1156-2-e"


def core_name(config: Dict[str, Any], name: str) -> str:
    return f"stereovp:{config['platform']['name']}:{name}:{VERSION}"


def hls_instances(config: Dict[str, Any]) -> List[Dict[str, Any]]:
    return [c for c in config["components"] if c["kind"] == "hls"]


def _files(modules: List[str]) -> List[str]:
    return [f"../rtl/{m}.v" for m in modules]


def _lint_synth_targets(top: str, params: List[str], xdc: bool) -> Dict[str, Any]:
    synth: Dict[str, Any] = {"default_tool": "vivado", "filesets": ["rtl"] + (["constraints"] if xdc else []),
                             "toplevel": top, "tools": {"vivado": {"part": PART}}}
    lint: Dict[str, Any] = {"default_tool": "verilator", "filesets": ["rtl"], "toplevel": top,
                            "tools": {"verilator": {"mode": "lint-only", "verilator_options": ["-Wall"]}}}
    if params:
        synth["parameters"], lint["parameters"] = list(params), list(params)
    return {"lint": lint, "synth": synth}


def _dump(core: Dict[str, Any]) -> str:
    return "CAPI=2:\n" + yaml.safe_dump(core, sort_keys=False, default_flow_style=False, width=100)


def bench_files(inst: str) -> List[Dict[str, Dict[str, str]]]:
    """The instance's cocotb bench module and the package it imports, copied into
    the work root: edalize runs vvp there, and cocotb imports from its directory."""
    names = [f"{bench_pymodule(inst)}.py"] + [f"{PACKAGE}/{f}" for f in package_files()]
    return [{f"../tb/{n}": {"copyto": n}} for n in names]


# edalize 0.6.8's sim flow sets cocotb's test module, libpython and interpreter but
# not GPI_USERS, without which cocotb 2.1's VPI library exits at once; vvp exits 0
# whatever the tests' verdict, which cocotb writes to results.xml.
SIM_NOTE = ("cocotb bench {bench} under Icarus. Needs cocotb-config on PATH and "
            "GPI_USERS=\"$(cocotb-config --libpython);$(cocotb-config --pygpi-entry-point)\"; "
            "the verdict is results.xml in the work root: python3 -m cocotb_tools.check_results "
            "build/<core>/sim/results.xml exits 0 only if every test passed")


def sim_target(top: str, inst: str, params: List[str]) -> Dict[str, Any]:
    """edalize's sim flow with cocotb: the DUT itself is the toplevel, at the core's
    parameters, under the timescale tb/run.py gives cocotb's runner (1ns/1ps)."""
    target: Dict[str, Any] = {"description": SIM_NOTE.format(bench=f"tb/{bench_pymodule(inst)}.py"),
                              "flow": "sim", "filesets": ["rtl", "tb"], "toplevel": top,
                              "flow_options": {"tool": "icarus", "cocotb_module": bench_pymodule(inst),
                                               "timescale": "1ns/1ps", "iverilog_options": ["-g2005"]}}
    if params:
        target["parameters"] = list(params)
    return target


def block_core(config: Dict[str, Any], block, comp: Dict[str, Any]) -> str:
    params = {p["name"]: {"datatype": "int", "default": int(comp[p["param"]]), "paramtype": "vlogparam",
                          "description": p["description"] or p["param"]}
              for p in verilog_params(block)}
    targets = {"default": {"filesets": ["rtl"], "toplevel": block.type}}
    targets.update(_lint_synth_targets(block.type, list(params), xdc=False))
    targets["sim"] = sim_target(block.type, comp["name"], list(params))
    core = {"name": core_name(config, comp["name"]),
            "description": f"{comp['name']}: {block.type} of {config['platform']['name']} ({block.description})",
            "filesets": {"rtl": {"files": _files(block_modules(block)), "file_type": "verilogSource"},
                         "tb": {"files": bench_files(comp["name"]), "file_type": "user"}},
            "parameters": params, "targets": targets}
    return _dump(core)


def top_core(config: Dict[str, Any], rtl_files: List[str], clocks: List[str]) -> str:
    targets = {"default": {"filesets": ["rtl"], "toplevel": "pl_top"}}
    targets.update(_lint_synth_targets("pl_top", [], xdc=True))
    core = {"name": core_name(config, "pl_top"),
            "description": f"pl_top of {config['platform']['name']}: every hls instance, their streams "
                           f"(FIFOs, asynchronous between clocks), one AXI4-Lite slave per clock domain; "
                           f"clock pins {', '.join(clocks) or 'none'} (constraints/clocks.xdc)",
            "filesets": {"rtl": {"files": [f"../rtl/{f}" for f in rtl_files], "file_type": "verilogSource"},
                         "constraints": {"files": ["../constraints/clocks.xdc"], "file_type": "xdc"}},
            "targets": targets}
    return _dump(core)


class FuseSoc(Generator):
    """Runs after Rtl: pl_top's file list is rtl/files.f in the order Rtl wrote it."""

    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        assert config is not None
        rtl_files = [f[len("rtl/"):] for f in out.files if f.startswith("rtl/") and f.endswith(".v")]
        for comp in hls_instances(config):
            block = self.catalog.get(comp["type"])
            out.write(f"fusesoc/{comp['name']}.core", block_core(config, block, comp))
        clocks = [d["clk"] for d in top_model(config, self.catalog)["domains"]]
        out.write("fusesoc/pl_top.core", top_core(config, rtl_files, clocks))
