"""stereovp run --gdb: Debian's gdb-multiarch, in batch mode, debugging real firmware."""
import re
import shutil
import subprocess
import time

import pytest

from conftest import BIN, FIRMWARE, ROOT

DEFAULT = "configs/zu9eg.yaml"
GDB = shutil.which("gdb-multiarch")
pytestmark = pytest.mark.skipif(GDB is None, reason="gdb-multiarch is not installed (run.sh installs it)")


class Vp:
    """stereovp with --gdb 0 (a free port, read back from stderr)."""

    def __init__(self, tmp_path, firmware, *extra):
        self.err_path = tmp_path / "vp.err"
        self.out_path = tmp_path / "vp.out"
        self.elf = FIRMWARE / f"{firmware}.elf"
        with open(self.err_path, "w") as err, open(self.out_path, "w") as out:
            self.proc = subprocess.Popen([str(BIN), "run", DEFAULT, "--firmware", str(self.elf), "--gdb", "0", *extra],
                                         cwd=ROOT, stdout=out, stderr=err, stdin=subprocess.DEVNULL)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            m = re.search(r"GDB server on 127\.0\.0\.1:(\d+)", self.err_path.read_text())
            if m:
                self.port = int(m.group(1))
                return
            assert self.proc.poll() is None, self.err_path.read_text()
            time.sleep(0.05)
        self.proc.kill()
        raise AssertionError("no GDB port line: " + self.err_path.read_text())

    def gdb(self, *commands, timeout=180):
        args = [GDB, "-q", "-nx", "-batch", "-ex", "set pagination off", "-ex", "set confirm off",
                "-ex", f"target remote 127.0.0.1:{self.port}"]
        for c in commands:
            args += ["-ex", c]
        args.append(str(self.elf))
        return subprocess.run(args, capture_output=True, text=True, timeout=timeout)

    def wait(self, timeout=120):
        rc = self.proc.wait(timeout=timeout)
        return rc, self.out_path.read_text(), self.err_path.read_text()


def line_of(path, text):
    return next(i for i, line in enumerate((ROOT / path).read_text().splitlines(), 1) if text in line)


def test_break_step_print_watch_dma_flag_and_exit_status(tmp_path):
    vp = Vp(tmp_path, "dma_loopback_irq", "--gdb-wait")
    main_c = "sw/apps/dma_loopback/main.c"
    g = vp.gdb("break main", "continue", "next", "info line *$pc", "print channel",
               "print/x $pc", "print $sp",
               "watch channel[1].done", "continue", "print channel[1].done",
               "delete", "continue")
    rc, out, err = vp.wait()
    log = g.stdout + g.stderr
    assert re.search(r"Breakpoint 1, main \(argc=1, argv=0x[0-9a-f]+", log), log
    # The breakpoint is on main's first statement; `next` moved to a later line of main.
    stopped_at = int(re.search(r"Breakpoint 1, main \(.*\) at \S+main\.c:(\d+)", log).group(1))
    after_next = int(re.search(r'Line (\d+) of "\S+main\.c" starts at address 0x[0-9a-f]+ <main\+', log).group(1))
    assert line_of(main_c, "int main(int argc, char **argv)") < stopped_at < after_next, log
    # BSS is zero before the first transfer.
    assert "{{done = false, errors = 0}, {done = false, errors = 0}}" in log, log
    # The stack pointer is the linker's stack top minus main's frame: inside the 64 KiB stack.
    sp = int(re.search(r"\$3 = \(void \*\) 0x([0-9a-f]+)", log).group(1), 16)
    symbols = subprocess.run(["aarch64-linux-gnu-nm", str(FIRMWARE / "dma_loopback_irq.elf")], capture_output=True,
                             text=True, check=True).stdout
    top, limit = (int(re.search(r"^([0-9a-f]+) \w %s$" % name, symbols, re.M).group(1), 16)
                  for name in ("__stack_top", "__stack_limit"))
    assert top - limit == 0x10000 and limit <= sp < top, log
    # The S2MM interrupt handler sets the flag: GDB reports the change.
    assert re.search(r"Hardware watchpoint 2: channel\[1\]\.done\s+Old value = false\s+New value = true", log), log
    assert "$4 = true" in log, log
    assert "exited normally" in log, log
    assert rc == 0, err
    assert "dma_loopback: PASS" in out or "MB/s" in out, out


def test_exit_status_reaches_gdb(tmp_path):
    vp = Vp(tmp_path, "exit_code", "--gdb-wait")
    g = vp.gdb("continue")
    rc, _, err = vp.wait()
    assert "exited with code 052" in g.stdout, g.stdout + g.stderr  # 42, printed in octal
    assert rc == 42, err


def test_ctrl_c_interrupts_and_monitor_reports_time(tmp_path):
    # endless spins forever: only an interrupt can stop it; simulated time
    # must not move while GDB holds the core.
    vp = Vp(tmp_path, "endless", "--gdb-wait", "--max-time", "100s")
    g = subprocess.Popen([GDB, "-q", "-nx", "-batch", "-ex", "set pagination off", "-ex", "set confirm off",
                          "-ex", f"target remote 127.0.0.1:{vp.port}", "-ex", "continue",
                          "-ex", "monitor time", "-ex", "monitor time", "-ex", "monitor regs uart0",
                          "-ex", "info symbol $pc", "-ex", "kill", str(vp.elf)],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(3)
    g.send_signal(2)  # GDB forwards SIGINT to the target as Ctrl-C (0x03)
    log, _ = g.communicate(timeout=120)
    rc, _, err = vp.wait()
    assert "SIGINT" in log, log
    times = re.findall(r"simulated time .* \((\d+) ps\), (\d+) instructions", log)
    assert len(times) == 2 and times[0] == times[1], log
    assert int(times[0][1]) > 1_000_000, "it ran for 3 s of wall time before the interrupt"
    # The UART's control register as the firmware's uart_init left it: TX and RX enabled (CR = 0x14).
    assert re.search(r"uart0\.CR\s+0xff000000 = 0x00000014", log), log
    assert "in main" in log or "endless" in log, log
    assert rc == 137, err


def test_el3_system_registers_after_a_translation_fault(tmp_path):
    # el3_boot starts at EL3 and takes a translation fault on a load from a
    # hole in its own page tables; its handler steps ELR_EL3 past the load.
    # The architecture (ARM DDI 0487, D17.2.37 ESR_ELx) gives ESR_EL3: EC 0x25
    # (data abort, same EL), IL 1, DFSC 0b000110 (translation fault, level 2).
    vp = Vp(tmp_path, "el3_boot", "--gdb-wait", "--set", "cpu.start_el=3")
    g = vp.gdb("break expect_fault", "continue", "print/x $esr_el3", "print/x $far_el3",
               "print $elr_el3 - fault.elr", "print/x $scr_el3", "print $vbar_el3 == (long)&__vectors_start",
               "print/x $cpsr & 0xc", "info registers system", "delete", "continue")
    rc, out, err = vp.wait()
    log = g.stdout + g.stderr
    assert "Breakpoint 1, expect_fault" in log, log
    assert "$1 = 0x96000006" in log, log
    assert "$2 = 0x20000000" in log, log  # HOLE_VA in el3_boot/main.c
    assert "$3 = 4" in log, log
    assert "$4 = 0x436" in log, log  # SCR_EL3_AT_EL3 in sw/bsp/start.S
    assert "$5 = 1" in log, log
    assert "$6 = 0xc" in log, log  # PSTATE.EL = 3
    for name in ("elr_el1", "sctlr_el2", "hcr_el2", "sp_el1", "sctlr_el3", "ttbr0_el3", "tcr_el3", "mair_el3"):
        assert re.search(rf"^{name}\s+0x", log, re.M), (name, log)
    assert "el3_boot: PASS" in out, out
    assert rc == 0, err


def test_a_watched_acknowledge_read_reaches_the_gic_once(tmp_path):
    # A read watchpoint stops the core before the load, which runs again when
    # GDB steps over it. GICC_IAR (0xF902000C in zu9eg.yaml: cpu_interface +
    # 0x0C) acknowledges the interrupt it returns: were the stopped first
    # attempt to reach the GIC too, the handler would read the spurious ID
    # 1023, never end the DMA's interrupt, and the transfer's completion would
    # never be seen (the run would end at --max-time, not exit 0).
    vp = Vp(tmp_path, "dma_loopback_irq", "--gdb-wait", "--max-time", "2s")
    g = vp.gdb("rwatch *(unsigned int *)0xF902000C", "continue", "monitor regs dma0", "ignore 1 1000000", "continue")
    rc, out, err = vp.wait()
    log = g.stdout + g.stderr
    assert "Hardware read watchpoint 1: *(unsigned int *)0xF902000C" in log, log
    # GDB reads the register back after stepping over the load: a debug read
    # shows what the acknowledge returned, one of dma0's interrupts (121, 122).
    assert re.search(r"Value = 12[12]\b", log), log
    # Every register of the DMA answers a debug read; MM2S_DMACR's bit 1 reads 1
    # and IRQTHRESHOLD resets to 1 (PG021), whatever the firmware set.
    assert "(no debug read)" not in log, log
    dmacr = int(re.search(r"dma0\.MM2S_DMACR\s+0xa0000000 = 0x([0-9a-f]{8})", log).group(1), 16)
    assert dmacr & 0x2 and dmacr >> 16 & 0xFF == 1, log
    assert "exited normally" in log, log
    assert rc == 0, err
    assert "dma_loopback: PASS" in out or "MB/s" in out, out
