"""Firmware that misbehaves (sw/apps/misbehave): each case ends in the model's
documented register answer or in a diagnostic naming component, address and PC,
never in a crash or a hang. Expected bits come from PG021 and the block catalog.
One ELF per config (misbehave: zu9eg, misbehave_census), the case its argument."""
import re
import subprocess
import sys

import pytest

from conftest import FIRMWARE, ROOT

sys.path.insert(0, str(ROOT))
from gen import catalog as catalog_mod  # noqa: E402

DEFAULT = "configs/zu9eg.yaml"
CENSUS = "configs/census_640x480.yaml"
# PG021 MM2S_DMASR bits.
HALTED, IDLE, INT_ERR, SLV_ERR, DEC_ERR, IOC_IRQ, ERR_IRQ = 1 << 0, 1 << 1, 1 << 4, 1 << 5, 1 << 6, 1 << 12, 1 << 14


def status(r, case):
    m = re.search(rf"misbehave: {case}: MM2S_DMASR 0x([0-9a-f]+)", r.out)
    assert m, r.out + r.err
    return int(m.group(1), 16)


@pytest.mark.parametrize("case", [
    "dma_length_zero",      # LENGTH 0
    "dma_length_too_big",   # 2^26 with a 26-bit length register: its low 26 bits, 0
])
def test_a_zero_length_starts_nothing_and_raises_no_error(stereovp, case):
    # PG021 direct register mode: LENGTH 0 is not a start and DMAIntErr stays 0; the
    # register is length_width bits wide, so a wider value keeps only its low bits.
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=[case])
    assert r.rc == 0, r.err
    assert status(r, case) & (HALTED | INT_ERR | SLV_ERR | DEC_ERR | ERR_IRQ | IOC_IRQ) == 0
    mm2s = r.report["components"]["dma0"]["mm2s"]
    assert mm2s["errors"] == 0 and mm2s["transfers"] == 0 and mm2s["bytes"] == 0


@pytest.mark.parametrize("case, error", [
    ("dma_source_mmio", SLV_ERR),      # a 256-byte burst into the UART's registers: SLVERR
    ("dma_source_unmapped", DEC_ERR),  # nothing at 0x90000000: DECERR
])
def test_dma_errors_halt_the_channel_with_the_pg021_error_bit(stereovp, case, error):
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=[case])
    assert r.rc == 0, r.err
    assert status(r, case) == HALTED | error | ERR_IRQ
    assert r.report["components"]["dma0"]["mm2s"]["errors"] == 1


def test_dma_length_written_while_busy_is_no_restart(stereovp):
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=["dma_restart_busy"])
    assert r.rc == 0, r.err
    m = re.search(r"MM2S_DMASR 0x([0-9a-f]+) S2MM_LENGTH (\d+) last byte (\d+)", r.out)
    assert m, r.out
    assert int(m.group(1), 16) == IDLE | IOC_IRQ
    # The 4096-byte transfer ran as started: all of it arrived, its last byte (4095 * 7) mod 256 too.
    assert int(m.group(2)) == 4096 and int(m.group(3)) == (4095 * 7) % 256
    assert r.report["components"]["dma0"]["mm2s"]["transfers"] == 1


def first_uart_gap():
    block = catalog_mod.load().get("cadence_uart")
    offsets = {reg.offset for w in block.register_windows() for reg in w.registers}
    return next(o for o in range(0, 0x1000, 4) if o not in offsets)


def test_a_write_to_every_uart_offset_stops_at_the_first_without_a_register(stereovp):
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=["every_uart_offset"])
    gap = first_uart_gap()
    assert r.rc == 125
    assert re.search(rf"bus error: decode error \(no register at this offset\) on a 4-byte write at "
                     rf"0x{0xff000000 + gap:x} \(uart0\.regs \+ 0x{gap:x}\) by the instruction at PC 0x[0-9a-f]+",
                     r.err), r.err
    assert r.report["end"] == "fault"


def instruction_at(pc):
    dump = subprocess.run(["aarch64-linux-gnu-objdump", "-d", f"--start-address=0x{pc:x}",
                           f"--stop-address=0x{pc + 4:x}", str(FIRMWARE / "misbehave.elf")],
                          capture_output=True, text=True, check=True).stdout
    return re.search(rf"^\s*{pc:x}:\s+[0-9a-f]+\s+(.*)$", dump, re.M).group(1)


@pytest.mark.parametrize("case, diagnostic, mnemonic", [
    ("mmio_load_fault_then_print", r"bus error: decode error \(no register at this offset\) on a 4-byte read at "
                                   r"0xff000ffc \(uart0\.regs \+ 0xffc\)", "ldr"),
    ("mmio_store_fault_then_print", r"bus error: decode error \(no register at this offset\) on a 4-byte write at "
                                    r"0xff000ffc \(uart0\.regs \+ 0xffc\)", "str"),
    ("unmapped_store_then_print", r"unmapped access: 4-byte write at address 0x90000000", "str"),
])
def test_a_faulting_access_stops_the_run_before_the_next_instruction(stereovp, case, diagnostic, mnemonic):
    # The access and a '!' to the UART FIFO are one translated block; the stop
    # the access requests must take effect right after it, with its PC.
    assert 0xFFC not in {reg.offset for w in catalog_mod.load().get("cadence_uart").register_windows()
                         for reg in w.registers}
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=[case])
    assert r.rc == 125, r.err
    m = re.search(diagnostic + r" by the instruction at PC 0x([0-9a-f]+)", r.err)
    assert m, r.err
    assert instruction_at(int(m.group(1), 16)).startswith(mnemonic), r.err
    assert "!" not in r.out and "did not stop" not in r.out, r.out


def test_the_same_block_with_a_valid_store_prints(stereovp):
    # The control for the test above: without a fault the '!' reaches the UART.
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=["ram_store_then_print"])
    assert r.rc == 0, r.err
    assert "!\nmisbehave: the access did not stop the run" in r.out, r.out


def test_an_interrupt_never_cleared_is_taken_again_at_once(stereovp):
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=["irq_storm"], timeout=120)
    assert r.rc == 0, r.err
    assert "misbehave: irq_storm: 10000 entries" in r.out


def test_a_branch_to_nothing_stops_with_the_address(stereovp):
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=["pc_unmapped"])
    assert r.rc == 125
    assert "unmapped instruction fetch at address 0x90000000" in r.err


def test_a_branch_into_registers_names_the_device(stereovp):
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=["pc_mmio"])
    assert r.rc == 125
    assert "at PC 0xff000000, in uart0.regs (registers, not memory)" in r.err


def test_a_block_started_at_an_absurd_size_completes_at_once(stereovp):
    r = stereovp("run", CENSUS, firmware="misbehave_census", argv=["hls_absurd_size"])
    assert r.rc == 0, r.err
    m = re.search(r"misbehave: hls_absurd_size: CTRL 0x([0-9a-f]+) then 0x([0-9a-f]+)", r.out)
    assert m, r.out
    # ap_ctrl_hs (catalog): AP_START bit 0, AP_DONE bit 1 (clear on read), AP_IDLE bit 2,
    # AP_READY bit 3. Done at once, idle and ready again, ap_start taken; the next
    # read has ap_done cleared.
    assert int(m.group(1), 16) == 0b1110 and int(m.group(2), 16) == 0b1100
    mean = r.report["components"]["mean_left"]
    assert mean["rejected_starts"] == 1 and mean["frames"] == 0


def test_a_wfi_nothing_can_wake_is_a_hang_not_a_time_limit(stereovp):
    r = stereovp("run", DEFAULT, "--max-time", "5s", firmware="misbehave", argv=["wfi_forever"])
    assert r.rc == 125
    assert re.search(r"firmware hangs: WFI at PC 0x[0-9a-f]+ waits for an interrupt that nothing will raise", r.err)
    assert r.report["end"] == "hang"
    assert r.report["sim_time_s"] < 0.001, "found at once, not at --max-time"


def test_the_irq_storm_takes_its_entry_count_as_an_argument(stereovp):
    r = stereovp("run", DEFAULT, firmware="misbehave", argv=["irq_storm", "--entries", "37"])
    assert r.rc == 0, r.err
    assert "misbehave: irq_storm: 37 entries" in r.out


def test_a_block_started_at_a_legal_size_runs_its_frame_instead(stereovp):
    # 8 x 4 is within mean_left's max 640 x 480: accepted (no rejected start), the
    # block waits for its input; nothing feeds it, so ap_done never shows.
    r = stereovp("run", CENSUS, firmware="misbehave_census", argv=["hls_absurd_size", "--width", "8", "--height", "4"])
    assert r.rc == 0, r.err
    m = re.search(r"misbehave: hls_absurd_size: CTRL 0x([0-9a-f]+) then 0x([0-9a-f]+)", r.out)
    assert m, r.out
    assert not int(m.group(1), 16) & 0b10, "no ap_done without input"
    assert r.report["components"]["mean_left"]["rejected_starts"] == 0


@pytest.mark.parametrize("firmware, argv, shown", [
    ("misbehave", [], "cases: dma_length_zero"),
    ("misbehave", ["hls_absurd_size"], "unknown case 'hls_absurd_size'"),  # no HLS blocks in zu9eg
    ("misbehave_census", ["dma_length_zero"], "unknown case 'dma_length_zero'"),  # no dma0 there
    ("misbehave", ["irq_storm", "--entries", "0"], "--entries 0 is out of range 1..1000000"),
])
def test_an_unknown_case_or_bad_option_is_a_usage_error(stereovp, firmware, argv, shown):
    config = CENSUS if firmware == "misbehave_census" else DEFAULT
    r = stereovp("run", config, firmware=firmware, argv=argv)
    assert r.rc == 2, r.out + r.err
    assert shown in r.out and "usage:" in r.out
