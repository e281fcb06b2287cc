"""xparameters.h (the config in the names of Xilinx's standalone drivers):
valid C, and every value equal to soc.h's for the same instance and to the YAML."""
import shutil
import subprocess

import pytest
import yaml

from conftest import ROOT, run


def generate(config, out):
    r = run("-m", "gen", config, "-o", str(out))
    assert r.returncode == 0, r.stderr
    return out / "include"


def asserts(components):
    """_Static_asserts tying each XPAR_ name to the soc.h macro of the same instance."""
    lines = ["XPAR_CPU_CORTEXA53_0_CPU_CLK_FREQ_HZ == SOC_CPU_FREQUENCY_HZ",
             "COUNTS_PER_SECOND == SOC_CPU_TIMER_FREQUENCY_HZ"]
    by_type = {}
    for name, c in components.items():
        by_type.setdefault(c["type"], []).append(name.upper())
    for i, n in enumerate(by_type.get("axi_dma", [])):
        lines += [f"XPAR_AXIDMA_{i}_BASEADDR == SOC_{n}_BASE",
                  f"XPAR_AXIDMA_{i}_HIGHADDR == SOC_{n}_BASE + SOC_{n}_SIZE - 1",
                  f"XPAR_AXIDMA_{i}_M_AXI_MM2S_DATA_WIDTH == SOC_{n}_DATA_WIDTH",
                  f"XPAR_AXIDMA_{i}_M_AXI_S2MM_DATA_WIDTH == SOC_{n}_DATA_WIDTH",
                  f"XPAR_AXI_DMA_{i}_MM2S_BURST_SIZE == SOC_{n}_MAX_BURST",
                  f"XPAR_AXIDMA_{i}_SG_LENGTH_WIDTH == SOC_{n}_LENGTH_WIDTH",
                  f"XPAR_FABRIC_AXIDMA_{i}_MM2S_INTROUT_VEC_ID == SOC_{n}_IRQ_MM2S",
                  f"XPAR_FABRIC_AXIDMA_{i}_S2MM_INTROUT_VEC_ID == SOC_{n}_IRQ_S2MM"]
    for i, n in enumerate(by_type.get("cadence_uart", [])):
        lines += [f"XPAR_XUARTPS_{i}_BASEADDR == SOC_{n}_BASE", f"XPAR_XUARTPS_{i}_INTR == SOC_{n}_IRQ",
                  f"XPAR_XUARTPS_{i}_UART_CLK_FREQ_HZ == SOC_{n}_REF_CLOCK"]
    for i, n in enumerate(by_type.get("gic400", [])):
        lines += [f"XPAR_SCUGIC_{i}_DIST_BASEADDR == SOC_{n}_BASE",
                  f"XPAR_SCUGIC_{i}_CPU_BASEADDR == SOC_{n}_CPU_INTERFACE_BASE"]
    counts = {"axi_dma": "XPAR_XAXIDMA_NUM_INSTANCES", "cadence_uart": "XPAR_XUARTPS_NUM_INSTANCES",
              "gic400": "XPAR_XSCUGIC_NUM_INSTANCES"}
    lines += [f"{macro} == {len(by_type[t])}" for t, macro in counts.items() if t in by_type]
    return "".join(f'_Static_assert({a}, "{a}");\n' for a in lines), len(lines)


@pytest.mark.parametrize("config", ["configs/zu9eg.yaml", "configs/census_640x480.yaml",
                                    "configs/zu9eg_xf_bm_1080p.yaml"])
def test_agrees_with_soc_h(config, tmp_path):
    if shutil.which("gcc") is None:
        pytest.skip("gcc not installed")
    include = generate(config, tmp_path / "out")
    with open(f"{ROOT}/{config}") as fh:
        components = yaml.safe_load(fh)["components"]
    body, n = asserts(components)
    assert n >= 10
    src = tmp_path / "check.c"
    src.write_text('#include "soc.h"\n#include "xparameters.h"\n' + body)
    subprocess.run(["gcc", "-std=c11", "-Wall", "-Werror", "-fsyntax-only", f"-I{include}", str(src)], check=True)


def test_values_are_the_yamls(tmp_path):
    # Literal numbers of configs/zu9eg.yaml, independent of both generators.
    text = (generate("configs/zu9eg.yaml", tmp_path / "out") / "xparameters.h").read_text()
    defines = dict(line.split()[1:3] for line in text.splitlines() if line.startswith("#define ") and len(line.split()) >= 3)
    assert defines["XPAR_AXIDMA_0_BASEADDR"] == "0xA0000000U"
    assert defines["XPAR_AXIDMA_0_HIGHADDR"] == "0xA000FFFFU"  # PG021's 64 KiB register window
    assert defines["XPAR_AXIDMA_0_SG_LENGTH_WIDTH"] == "26U"
    assert defines["XPAR_FABRIC_AXIDMA_0_S2MM_INTROUT_VEC_ID"] == "122U"
    assert defines["XPAR_SCUGIC_0_CPU_BASEADDR"] == "0xF9020000U"
    assert defines["XPAR_SCUGIC_0_DIST_BASEADDR"] == "0xF9010000U"
    assert defines["STDOUT_BASEADDRESS"] == "0xFF000000U"
    assert defines["XPAR_CPU_CORTEXA53_0_TIMESTAMP_CLK_FREQ"] == "100000000U"
    assert defines["XPAR_PSU_DDR_0_S_AXI_HIGHADDR"] == "0x7FFFFFFFU"
