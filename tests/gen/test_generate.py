"""python3 -m gen: C++ headers, soc.h / soc_memory.ld, compile checks, no partial output."""
import os
import re
import shutil
import subprocess

import pytest

from conftest import ROOT, run


@pytest.fixture(scope="module")
def zu9eg(tmp_path_factory):
    out = tmp_path_factory.mktemp("gen") / "zu9eg"
    r = run("-m", "gen", "configs/zu9eg.yaml", "-o", str(out))
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="module")
def cxx(tmp_path_factory):
    out = tmp_path_factory.mktemp("gen") / "cxx"
    r = run("-m", "gen", "--cxx-regs", str(out))
    assert r.returncode == 0, r.stderr
    return out


def test_cxx_headers_compile_and_agree(cxx, tmp_path, catalog):
    headers = sorted(os.listdir(cxx / "stereovp" / "regs"))
    assert headers == sorted(f"{b.namespace(w)}.h" for b in catalog for w in b.register_windows())
    src = tmp_path / "t.cpp"
    src.write_text("\n".join(f'#include "stereovp/regs/{h}"' for h in headers) + """
namespace r = stereovp::regs;
static_assert(r::cadence_uart::CR::offset == 0x00 && r::cadence_uart::CR::reset == 0x128);
static_assert(r::cadence_uart::CR::TXEN::shift == 4 && r::cadence_uart::CR::TXEN::mask == 0x10);
static_assert(r::gic400_distributor::IPRIORITYR::count == 48);
static_assert(r::gic400_cpu_interface::window_size == 0x2000);
static_assert(r::axi_dma::S2MM_DMASR::IOC_IRQ::mask == 0x1000);
static_assert(r::mean_filter::CTRL::AP_DONE::mask == 0x2);
static_assert(r::lr_check::DELTA::offset == 0x20);
static_assert(r::axi_dma::registers[1].w1c == 0x7000);   // MM2S_DMASR
static_assert(r::mean_filter::registers[0].rc == 0x2);   // CTRL.AP_DONE
int main() { return 0; }
""")
    subprocess.run(["g++", "-std=c++17", "-Wall", "-Wextra", "-Wpedantic", "-Werror",
                    f"-I{ROOT}", f"-I{cxx}", str(src), "-o", str(tmp_path / "t")], check=True)


C_OFFSETS = r"""
#include "soc.h"
typedef char check_uart_cr[(UART_CR_OFFSET == 0x00u && UART_CR_RESET_VALUE == 0x128u) ? 1 : -1];
typedef char check_uart_fifo[(UART_FIFO_OFFSET == 0x30u && UART_SR_TXFULL_MASK == 0x10u) ? 1 : -1];
typedef char check_gicd[(GICD_ISENABLER_OFFSET == 0x100u && GICD_ISENABLER_COUNT == 6u) ? 1 : -1];
typedef char check_gicc[(GICC_EOIR_OFFSET == 0x10u && GICC_IAR_INTID_MASK == 0x3FFu) ? 1 : -1];
typedef char check_dma[(AXIDMA_S2MM_LENGTH_OFFSET == 0x58u && AXIDMA_MM2S_DMACR_RS_MASK == 0x1u) ? 1 : -1];
typedef char check_hls[(MEAN_CTRL_AP_START_MASK == 0x1u && LRCHECK_DELTA_OFFSET == 0x20u) ? 1 : -1];
typedef char check_inst[(SOC_UART0_BASE == 0xFF000000u && SOC_DMA0_IRQ_MM2S == 121u) ? 1 : -1];
typedef char check_cpu[(SOC_CPU_FREQUENCY_HZ == 1200000000u && SOC_GIC_CPU_INTERFACE_BASE == 0xF9020000u) ? 1 : -1];
int main(void) { return (int)(SOC_DDR_SIZE >> 31) - 1; }
"""


@pytest.mark.parametrize("cc", ["gcc", "aarch64-linux-gnu-gcc"])
def test_soc_h_compiles_pedantic_c99(zu9eg, tmp_path, cc):
    if shutil.which(cc) is None:
        pytest.skip(f"{cc} not installed")
    src = tmp_path / "offsets.c"
    src.write_text(C_OFFSETS)
    exe = tmp_path / "offsets"
    native = cc == "gcc"   # the cross compiler has no C library here: compile only
    subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic",
                    f"-I{zu9eg / 'include'}", str(src), "-o", str(exe)] + ([] if native else ["-c"]),
                   check=True)
    if native:
        assert subprocess.run([str(exe)]).returncode == 0


def test_soc_h_contract_names(zu9eg):
    text = (zu9eg / "include" / "soc.h").read_text()
    for name in ("SOC_DDR_BASE", "SOC_DDR_SIZE", "SOC_UART0_IRQ", "SOC_DMA0_IRQ_S2MM",
                 "SOC_DMA0_DATA_WIDTH", "SOC_CPU_FREQUENCY_HZ", "GICD_IPRIORITYR_STRIDE",
                 "AXIDMA_MM2S_DMASR_ERR_IRQ_SHIFT"):
        assert re.search(rf"^#define {name} ", text, re.M), name


def test_linker_memory(zu9eg):
    text = (zu9eg / "include" / "soc_memory.ld").read_text()
    assert "DDR (rwx) : ORIGIN = 0x00000000, LENGTH = 0x80000000" in text
    assert "OCM (rwx) : ORIGIN = 0xFFFC0000, LENGTH = 0x40000" in text


def test_bad_config_leaves_no_output(tmp_path):
    out = tmp_path / "out"
    r = run("-m", "gen", "tests/configs/bad/overlap.yaml", "-o", str(out))
    assert r.returncode == 2
    assert "overlaps ddr" in r.stderr
    assert not out.exists()
    assert os.listdir(tmp_path) == []          # no staging directory left either


def test_bad_config_keeps_previous_output(zu9eg, tmp_path):
    out = tmp_path / "keep"
    shutil.copytree(zu9eg, out)
    before = sorted(os.listdir(out / "include"))
    r = run("-m", "gen", "configs/zu9eg.yaml", "-o", str(out), "--set", "cpu.frequency=fast")
    assert r.returncode == 2
    assert sorted(os.listdir(out / "include")) == before


def test_usage_error_exit_2():
    r = run("-m", "gen")
    assert r.returncode == 2


def test_refuses_to_replace_a_foreign_directory(tmp_path):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "precious.txt").write_text("keep me")
    r = run("-m", "gen", "--cxx-regs", str(out))
    assert r.returncode == 2
    assert "refusing to replace it" in r.stderr
    assert (out / "precious.txt").read_text() == "keep me"
    assert sorted(os.listdir(tmp_path)) == ["mine"]


def test_regenerating_replaces_previous_output(tmp_path):
    out = tmp_path / "cxx"
    assert run("-m", "gen", "--cxx-regs", str(out)).returncode == 0
    (out / "stale.h").write_text("")
    assert run("-m", "gen", "--cxx-regs", str(out)).returncode == 0
    assert not (out / "stale.h").exists()


def test_accepts_directories_pre_created_by_the_build(tmp_path):
    """Ninja creates the parent directories of declared outputs before running gen."""
    out = tmp_path / "cxx"
    (out / "stereovp" / "regs").mkdir(parents=True)
    r = run("-m", "gen", "--cxx-regs", str(out))
    assert r.returncode == 0, r.stderr
    assert (out / "stereovp" / "regs" / "axi_dma.h").exists()


def test_refuses_to_replace_a_regular_file(tmp_path):
    out = tmp_path / "notes.txt"
    out.write_text("keep me")
    r = run("-m", "gen", "configs/zu9eg.yaml", "-o", str(out))
    assert r.returncode == 2
    assert r.stderr.splitlines() == [f"{out}:1:1: error: output path exists and is not a directory; refusing to replace it"]
    assert out.read_text() == "keep me"
    assert sorted(os.listdir(tmp_path)) == ["notes.txt"]


def test_a_parent_that_is_a_file(tmp_path):
    (tmp_path / "file").write_text("")
    out = tmp_path / "file" / "sub" / "out"
    r = run("-m", "gen", "--cxx-regs", str(out))
    assert r.returncode == 2
    assert r.stderr.splitlines() == [f"{out}:1:1: error: cannot create the output directory: "
                                     f"{tmp_path / 'file'} is not a directory"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes anywhere")
def test_an_unwritable_parent(tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        r = run("-m", "gen", "--cxx-regs", str(locked / "out"))
    finally:
        locked.chmod(0o700)
    assert r.returncode == 2
    assert "cannot create the output directory: Permission denied" in r.stderr
    assert "Traceback" not in r.stderr


def test_an_unwritable_place_as_root_too():
    # /proc refuses new entries even to root.
    r = run("-m", "gen", "--cxx-regs", "/proc/stereovp-gen-test")
    assert r.returncode == 2
    assert r.stderr.startswith("/proc/stereovp-gen-test:1:1: error: cannot create the output directory: ")
    assert "Traceback" not in r.stderr
