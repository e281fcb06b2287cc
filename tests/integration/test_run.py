"""stereovp run: firmware output, exit statuses and the report."""
import re
import resource
import subprocess

import pytest

from conftest import BIN, FIRMWARE, ROOT

DEFAULT = "configs/zu9eg.yaml"


def test_hello_prints_and_exits_zero(stereovp):
    r = stereovp("run", DEFAULT, firmware="hello")
    assert r.rc == 0, r.err
    # UART base and CPU clock come from the config, through soc.h.
    assert "Hello from stereovp on zu9eg (1200 MHz Cortex-A53, UART0 at 0xff000000)" in r.out
    assert "SystemC" not in r.out, "stdout carries UART output only"
    assert r.report["end"] == "exit" and r.report["exit_status"] == 0
    assert r.report["sim_time_s"] > 0
    wall = r.report["wall_time"]
    assert all(wall[k] > 0 for k in ("startup_s", "simulation_s", "shutdown_s"))
    # The named phases happen inside start-up, one after another.
    assert 0 < sum(wall["startup"].values()) <= wall["startup_s"]
    assert r.report["cpu"]["instructions"] > 1000
    assert r.report["cpu"]["mips"] > 0


def test_exit_code_is_the_firmwares(stereovp):
    r = stereovp("run", DEFAULT, firmware="exit_code")
    assert r.rc == 42


def test_bsp_memory_routines_on_the_target(stereovp):
    # sw/apps/mem_routines checks the BSP's memset/memcpy/memmove as built for
    # AArch64, on the ISS: lengths 0..144 x alignments 0..15, and per pair one
    # memset, 16 memcpy source alignments and 33 memmove shifts (-16..16).
    r = stereovp("run", DEFAULT, firmware="mem_routines")
    assert r.rc == 0, r.out + r.err
    assert f"mem_routines: {145 * 16 * (1 + 16 + 33)} cases PASS" in r.out


def test_sim_time_is_instructions_over_frequency(stereovp):
    # Without I/O waits, simulated time is instructions x CPI / f.
    r = stereovp("run", DEFAULT, "--set", "cpu.frequency=600MHz", "--set", "cpu.cpi=2.0", firmware="compute_loop",
                 argv=["--iterations", 2_000_000])
    assert r.rc == 0, r.err
    assert "compute_loop: 2000000 iterations" in r.out
    # The loop body is 6 instructions (sw/apps/compute_loop): the count follows the argument.
    assert 12_000_000 <= r.report["cpu"]["instructions"] < 12_000_000 + 100_000
    expected = r.report["cpu"]["instructions"] * 2.0 / 600e6
    assert abs(r.report["sim_time_s"] - expected) / expected < 0.02


def test_unmapped_access_stops_with_address_pc_line_and_registers(stereovp):
    r = stereovp("run", DEFAULT, firmware="unmapped")
    assert r.rc == 125
    # The exact load: the source line that dereferences the address, from the source itself.
    source = ROOT / "sw/apps/unmapped/main.c"
    line = next(i for i, text in enumerate(source.read_text().splitlines(), 1) if "*(volatile uint32_t *)" in text)
    m = re.search(r"unmapped access: 4-byte read at address 0x90000000 by the instruction at PC 0x([0-9a-f]+) "
                  r"\(main\+0x[0-9a-f]+ at \S*sw/apps/unmapped/main\.c:(\d+)\)", r.err)
    assert m, r.err
    assert int(m.group(2)) == line
    # The register dump names the same PC, and x1 holds the address (the firmware's only pointer).
    assert re.search(r"pc 0x0*%s " % m.group(1), r.err), r.err
    assert re.search(r"x\d+ 0x0000000090000000", r.err), r.err
    assert r.report["end"] == "fault"


def test_undefined_instruction_reaches_firmware_vectors(stereovp):
    r = stereovp("run", DEFAULT, firmware="undefined_instruction")
    assert r.rc == 134, "the BSP's exception handler exits with 134"
    assert "exception class 0x00" in r.out


def test_max_time_stops_endless_loop(stereovp):
    r = stereovp("run", DEFAULT, "--max-time", "2ms", firmware="endless")
    assert r.rc == 124
    assert "--max-time" in r.err
    assert abs(r.report["sim_time_s"] - 0.002) < 1e-5


def test_uart_out_file(stereovp, tmp_path):
    out = tmp_path / "uart.txt"
    r = stereovp("run", DEFAULT, "--uart-out", out, firmware="hello")
    assert r.rc == 0
    assert "Hello from stereovp" in out.read_text()
    assert "Hello" not in r.out


def test_semihosting_calls(stereovp):
    r = stereovp("run", DEFAULT, firmware="semihost_calls")
    assert "WRITEC ok" in r.out and "WRITE0 ok" in r.out and "WRITE ok" in r.out
    assert "TICKFREQ 1000000000 Hz" in r.out
    # The app busy-waits 5 ms of simulated time and measures it with SYS_ELAPSED.
    assert "busy loop took 5000 us" in r.out
    assert r.rc == 23, "SYS_EXIT_EXTENDED carries the app's code"


def test_firmware_arguments_reach_main(stereovp):
    args = ["--width", "385", "two words", "", 'say "hi"', "c:\\dir\\", "tab\tin"]
    r = stereovp("run", DEFAULT, firmware="print_args", argv=args)
    assert r.rc == 0, r.err
    elf = FIRMWARE / "print_args.elf"
    expected = [f"argc = {len(args) + 1}", f"argv[0] = [{elf}]"] + [f"argv[{i + 1}] = [{a}]" for i, a in enumerate(args)]
    assert r.out.splitlines() == expected


def test_command_line_longer_than_the_firmware_buffer_stops_it(stereovp):
    r = stereovp("run", DEFAULT, firmware="print_args", argv=["x" * 5000])
    assert r.rc == 2, r.out + r.err
    assert "bsp: cannot get the command line: semihosting SYS_GET_CMDLINE failed " \
           "(longer than the firmware's 4096-byte buffer, BSP_CMDLINE_MAX?)" in r.out
    assert "argc" not in r.out, "main must not run"


def test_wfi_idles_the_host(stereovp):
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    r = stereovp("run", DEFAULT, firmware="timer_irq")
    used = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before
    assert r.rc == 0, r.out + r.err
    assert "timer_irq: PASS" in r.out
    # 18 ms of sleeps: a spinning core would execute 1.2 GHz x 18 ms = 21.6 M
    # instructions; an idle one a tiny fraction of that.
    assert r.report["sim_time_s"] >= 0.018
    assert r.report["cpu"]["instructions"] < 0.05 * 1.2e9 * 0.018
    assert used < 2.0


def test_dma_loopback_polling_and_interrupt(stereovp):
    for fw in ("dma_loopback_poll", "dma_loopback_irq"):
        r = stereovp("run", DEFAULT, firmware=fw)
        assert r.rc == 0, r.out + r.err
        assert "dma_loopback: PASS" in r.out
        assert r.report["components"]["dma0"]["mm2s"]["bytes"] == 4 * 262144, "the defaults: 4 x 256 KiB"


def test_a_depth_0_stream_runs_as_a_one_beat_channel(stereovp):
    # depth 0 is a wire in the generated RTL; the VP still hands over a beat at a time.
    r = stereovp("run", DEFAULT, "--set", "streams.0.depth=0", firmware="dma_loopback_poll",
                 argv=["--bytes", "0x1000", "--repeat=1"])
    assert r.rc == 0, r.out + r.err
    assert "dma_loopback: PASS" in r.out
    assert r.report["components"]["dma0"]["s2mm"]["bytes"] == 0x1000


def test_dma_loopback_takes_size_and_count_from_its_arguments(stereovp):
    r = stereovp("run", DEFAULT, firmware="dma_loopback_irq", argv=["--bytes", "0x10000", "--repeat=3"])
    assert r.rc == 0, r.out + r.err
    assert "dma_loopback (interrupt): 3 x 65536 bytes on dma0" in r.out
    assert r.report["components"]["dma0"]["s2mm"] == {"transfers": 3, "bytes": 3 * 65536, "errors": 0}


@pytest.mark.parametrize("argv, message", [
    (["--bytes", "6"], "dma_loopback: --bytes 6 is not a whole number of 32-bit words"),
    (["--bytes", str(32 << 20)], "dma_loopback_poll.elf: --bytes 33554432 is out of range 4..16777216"),
    (["--repeat"], "dma_loopback_poll.elf: --repeat needs a number, got 'nothing'"),
    (["--repeat", "two"], "dma_loopback_poll.elf: --repeat needs a number, got 'two'"),
    (["--frobnicate", "1"], "dma_loopback_poll.elf: unknown argument '--frobnicate'"),
])
def test_bad_firmware_arguments_print_the_usage_and_exit_2(stereovp, argv, message):
    r = stereovp("run", DEFAULT, firmware="dma_loopback_poll", argv=argv)
    assert r.rc == 2, r.out
    assert message in r.out
    if "not a whole number" not in message:
        assert "usage: dma_loopback_poll.elf [--bytes N] [--repeat N] [--verify-all N]" in r.out
    assert r.report["end"] == "exit", "the firmware's own exit, not the VP's bad input"


def test_firmware_help_lists_ranges_and_defaults(stereovp):
    r = stereovp("run", "configs/census_640x480.yaml", firmware="census_stereo", argv=["--help"])
    assert r.rc == 0
    assert "  --max-disparity  largest disparity searched (invalid = D+1) (0..64, default 64)" in r.out
    assert "  --width          frame width in pixels (1..640, default 640)" in r.out


def test_dma_contention_splits_ddr_evenly(stereovp):
    r = stereovp("run", "configs/zu9eg_contention.yaml", firmware="dma_contention")
    assert r.rc == 0, r.out + r.err
    rates = [float(m) for m in re.findall(r"dma_contention: dma\d: .* ([0-9.]+) MB/s", r.out)]
    assert len(rates) == 2
    assert abs(rates[0] - rates[1]) / max(rates) < 0.05


def test_same_inputs_same_report(stereovp):
    a = stereovp("run", DEFAULT, firmware="dma_loopback_irq")
    b = stereovp("run", DEFAULT, firmware="dma_loopback_irq")
    for r in (a, b):
        r.report.pop("wall_time")
        r.report.pop("cpu_time_s")  # a host measurement, like the wall time
        r.report["cpu"].pop("mips")
    assert a.out == b.out
    assert a.report == b.report


def test_uart_lines_reach_a_pipe_while_the_run_goes_on():
    # endless prints one line and spins until --max-time: with stdout a pipe,
    # the line must arrive while the VP still runs, not at its end.
    proc = subprocess.Popen([str(BIN), "run", DEFAULT, "--firmware", str(FIRMWARE / "endless.elf"), "--max-time", "100s"],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        line = proc.stdout.readline()
        still_running = proc.poll() is None
    finally:
        proc.kill()
        proc.wait()
    assert line.strip(), "no line before the run ended"
    assert still_running, "the first line only arrived when the run was over"


def test_trace_mmio_names_catalog_registers(stereovp, tmp_path):
    trace = tmp_path / "mmio.txt"
    r = stereovp("run", DEFAULT, "--trace-mmio", trace, firmware="hello")
    assert r.rc == 0, r.err
    lines = [l.split() for l in trace.read_text().splitlines() if not l.startswith("#")]
    # Every character the UART printed is one CPU write to its TX FIFO (offset 0x30).
    fifo = [l for l in lines if l[1] == "cpu" and l[2] == "W" and l[6] == "uart0.FIFO"]
    assert [int(l[3], 16) for l in fifo[:1]] == [0xFF000030], lines[:5]
    assert "".join(chr(int(l[5], 16)) for l in fifo) == r.out
    times = [float(l[0]) for l in lines]
    assert times == sorted(times) and times[0] > 0
    assert any(l[6] == "uart0.SR" and l[2] == "R" for l in lines), "TX polling reads the status register"


def test_trace_insn_window_from_main_to_exit(stereovp, tmp_path):
    trace = tmp_path / "insn.txt"
    r = stereovp("run", DEFAULT, "--trace-insn", trace, "--trace-insn-start", "main", "--trace-insn-stop", "exit",
                 firmware="exit_code")
    assert r.rc == 42, r.err
    text = trace.read_text().splitlines()
    assert text[1] == "main:", text[:3]
    first = text[2].split()
    assert int(first[1], 16) == _symbol_address("exit_code", "main")
    last = text[-1].split()
    assert int(last[1], 16) == _symbol_address("exit_code", "exit"), "the stop PC is the last one recorded"
    assert "exit:" in text
    # exit_code's main is `exit(42)` after a printf: the window holds its mov #42.
    assert any(re.search(r"movz?\s+w0, #0x2a", t) for t in text), "\n".join(text[:40])
    assert float(last[0]) >= float(first[0])


def test_trace_insn_bad_window_is_bad_input(stereovp, tmp_path):
    r = stereovp("run", DEFAULT, "--trace-insn", tmp_path / "t.txt", "--trace-insn-start", "no_such_function",
                 firmware="hello")
    assert r.rc == 2
    assert "--trace-insn-start no_such_function: no symbol 'no_such_function' in the firmware ELF" in r.err


def test_firmware_for_another_config_warns(stereovp):
    ok = stereovp("run", DEFAULT, firmware="hello")
    assert "was built for SoC config" not in ok.err
    other = stereovp("run", "configs/zu9eg_contention.yaml", firmware="hello")
    assert other.rc == 0
    assert re.search(r"warning: \S+hello\.elf was built for SoC config [0-9a-f]{12} but "
                     r"configs/zu9eg_contention\.yaml resolves to [0-9a-f]{12}", other.err), other.err
    changed = stereovp("run", DEFAULT, "--set", "cpu.frequency=800MHz", firmware="hello")
    assert "with the --set overrides" in changed.err


def _symbol_address(firmware, name):
    nm = subprocess.run(["aarch64-linux-gnu-nm", str(FIRMWARE / f"{firmware}.elf")], capture_output=True,
                        text=True, check=True).stdout
    return int(re.search(r"^([0-9a-f]+) T %s$" % name, nm, re.M).group(1), 16)


def test_el3_boot_mmu_interrupts_and_faults_at_el3(stereovp):
    # cpu.start_el = 3: the core leaves reset at EL3, as a ZynqMP standalone
    # application does; the app builds tables, turns on the MMU and caches,
    # takes an SGI and the timer at EL3 and checks two faults' ESR/FAR against
    # the Arm ARM encodings (data abort, same EL: translation level 2 on a
    # load, permission level 2 with WnR on a store).
    r = stereovp("run", DEFAULT, "--set", "cpu.start_el=3", firmware="el3_boot")
    assert r.rc == 0, r.out + r.err
    assert "el3_boot: PASS" in r.out
    assert "ESR_EL3 0x96000006 FAR_EL3 0x20000000" in r.out
    assert "ESR_EL3 0x9600004e FAR_EL3 0x20200040" in r.out
    assert "FAILED" not in r.out


def test_el3_firmware_started_at_el1_says_so(stereovp):
    r = stereovp("run", DEFAULT, firmware="el3_boot")
    assert r.rc == 135, "BSP_EXIT_WRONG_EL"
    assert "BSP built for EL3 entered below EL3" in r.out


def test_el1_firmware_boots_from_el3_too(stereovp):
    # The default BSP drops from EL3 to EL1 itself, as it would after a reset at EL3.
    r = stereovp("run", DEFAULT, "--set", "cpu.start_el=3", firmware="timer_irq")
    assert r.rc == 0, r.out + r.err
    assert "timer_irq: PASS" in r.out
