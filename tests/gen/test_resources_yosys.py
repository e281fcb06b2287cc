"""The catalog's resource formulas of the real datapaths against Yosys (issue 16 item 7)."""
import os
import shutil
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "bench"))
import rtl_resources  # noqa: E402


@pytest.mark.skipif(shutil.which("yosys") is None, reason="yosys not installed")
def test_resource_formulas_hold_against_yosys(tmp_path):
    """One point of every real datapath synthesised by Yosys (synth_xilinx, xcup) at
    test time: the catalog's LUT and FF within 20 %, BRAM18K and DSP exact
    (bench/rtl_resources.py; the full grid is in docs/PERFORMANCE.md)."""
    rows = rtl_resources.measure(rtl_resources.QUICK, jobs=2, workdir=str(tmp_path))
    assert sorted({r["type"] for r in rows}) == sorted(rtl_resources.QUICK)
    assert len(rows) == sum(len(g) for g in rtl_resources.QUICK.values())
    assert all(r["yosys"]["lut"] > 0 and r["yosys"]["ff"] > 0 for r in rows)
    bad = [f"{r['type']} {r['params']}: {v}" for r in rows for v in rtl_resources.violations(r)]
    assert not bad, "\n".join(bad)


def test_cells_are_counted_as_documented():
    """SRLs count one LUT site each, LUTRAM the sites it fills, RAMB36 two BRAM18K."""
    stat = """
     LUT1                            3
     LUT6                           10
     SRLC32E                         2
     SRL16E                          1
     RAM64M                          1
     RAM32X1D                        2
     FDRE                           20
     FDCE                            4
     RAMB18E2                        1
     RAMB36E2                        2
     DSP48E2                         3
"""
    got = rtl_resources.summarise(rtl_resources.cell_counts(stat))
    assert got == {"lut_logic": 13, "srl": 3, "lutram": 8, "lut": 24, "ff": 24, "bram18k": 5, "dsp": 3}
