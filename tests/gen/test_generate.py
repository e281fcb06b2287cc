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
    assert headers == sorted([f"{b.namespace(w)}.h" for b in catalog for w in b.register_windows()] +
                             ["hls_control.h"])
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
    # zu9eg's two 16 MiB buffers sit at the top of its 2 GiB DDR, outside the firmware's region.
    assert f"DDR (rwx) : ORIGIN = 0x00000000, LENGTH = 0x{(2 << 30) - (32 << 20):X}" in text
    assert "OCM (rwx) : ORIGIN = 0xFFFC0000, LENGTH = 0x40000" in text
    assert f"__soc_buffer_src_base = 0x{(2 << 30) - (32 << 20):08X};" in text
    assert f"__soc_buffer_dst_base = 0x{(2 << 30) - (16 << 20):08X};" in text
    header = (zu9eg / "include" / "soc.h").read_text()
    assert f"#define SOC_BUFFER_DST_SIZE 0x{16 << 20:X}u" in header
    assert f"#define SOC_STACK_TOP 0x{(2 << 30) - (32 << 20):X}u" in header, "the stack ends below the buffers"


BUFFERS = """
platform: {name: buffers}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
buffers:
  a: {memory: ddr, size: 1MiB, align: 64KiB}
  pinned: {memory: ddr, size: 1MiB, base: PINNED}
  b: {memory: ddr, size: 3000}
"""


@pytest.mark.parametrize("pinned, a, b, region", [
    # Pinned at the very top: the others pack below it, last first: b (3000 B -> one 4 KiB-aligned
    # slot) at 0x3FF00000 - 0x1000; a (1 MiB) below b, rounded down to 64 KiB: 0x3FDFF000 -> 0x3FDF0000.
    (0x3FF00000, 0x3FDF0000, 0x3FEFF000, (0, 0x3FDF0000)),
    # Pinned low: b at the top (0x40000000 - 0x1000), a below it (0x3FEFF000 -> 0x3FEF0000); the
    # largest span free of buffers is above the pinned one, so the firmware's region starts there.
    (0x100000, 0x3FEF0000, 0x3FFFF000, (0x200000, 0x3FEF0000)),
])
def test_buffer_placement_and_the_firmware_region(tmp_path, pinned, a, b, region):
    cfg = tmp_path / "buffers.yaml"
    cfg.write_text(BUFFERS.replace("PINNED", hex(pinned)))
    r = run("-m", "gen", str(cfg), "-o", str(tmp_path / "out"))
    assert r.returncode == 0, r.stderr
    header = (tmp_path / "out" / "include" / "soc.h").read_text()
    for name, base in (("A", a), ("PINNED", pinned), ("B", b)):
        assert f"#define SOC_BUFFER_{name}_BASE 0x{base:X}u" in header
    ld = (tmp_path / "out" / "include" / "soc_memory.ld").read_text()
    assert f"DDR (rwx) : ORIGIN = 0x{region[0]:08X}, LENGTH = 0x{region[1] - region[0]:X}" in ld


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


def _parameter_points(block):
    """The defaults, then each integer parameter alone at its minimum and maximum."""
    from gen.values import bound
    points = [{}]
    for name, spec in block.params.items():
        if spec["type"] != "int" or name == "latency":
            continue
        for key in ("min", "max"):
            value = bound(spec, key)
            if value is not None:
                points.append({name: value})
    return points


def _python_view(block, point):
    """What the validator derives for one instance: every parameter, latency, ports, resources."""
    from gen import expr
    from gen.resources import estimate
    from gen.values import convert
    values = {}
    for name, spec in block.params.items():
        if name in point:
            values[name] = point[name]
        elif "default" in spec:
            values[name] = convert(spec, spec["default"])
        else:
            values[name] = None
    for name, spec in block.params.items():
        if "default_expr" in spec and name not in point:
            values[name] = expr.evaluate(spec["default_expr"], values)
    res = estimate(block, values)
    view = {"ports": {s.name: int(expr.evaluate(s.width, values)) for s in block.streams},
            "bram18k": res["bram18k"], **{k: res[k] for k in ("lut", "ff", "dsp") if k in res}}
    if block.kind == "hls":
        view["latency"] = values["latency"]
    return view


def test_cxx_model_headers_compute_what_the_validator_computes(cxx, tmp_path, catalog):
    """Every catalog formula, translated to C++, gives Python's value at every probed point."""
    import json
    cases, expected = [], []
    for block in catalog:
        for point in _parameter_points(block):
            cases.append((block, point))
            expected.append(_python_view(block, point))
    body = []
    for i, (block, point) in enumerate(cases):
        ns = f"stereovp::model::{block.type}"
        cfg = json.dumps(json.dumps(point))
        latency = f'v["latency"] = {ns}::latency(p);' if block.kind == "hls" else ""
        body.append(f"""  {{
    const auto p = {ns}::from_config(nlohmann::json::parse({cfg}));
    const auto r = {ns}::resources(p);
    nlohmann::json v;
    for (const auto& s : {ns}::stream_ports(p)) v["ports"][s.name] = s.width;
    if (v.is_null()) v["ports"] = nlohmann::json::object();
    v["bram18k"] = r.bram18k;
    if (r.lut) v["lut"] = *r.lut;
    if (r.ff) v["ff"] = *r.ff;
    if (r.dsp) v["dsp"] = *r.dsp;
    {latency}
    out.push_back(v);
  }}""")
    includes = "".join(f'#include "stereovp/model/{b.type}.h"\n' for b in catalog)
    src = tmp_path / "models.cpp"
    src.write_text(includes + "#include <iostream>\nint main() {\n  nlohmann::json out = nlohmann::json::array();\n" +
                   "\n".join(body) + "\n  std::cout << out.dump();\n}\n")
    exe = tmp_path / "models"
    subprocess.run(["g++", "-std=c++17", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O0",
                    f"-I{ROOT}", f"-I{cxx}", str(src), "-o", str(exe)], check=True)
    got = json.loads(subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout)
    for (block, point), want, have in zip(cases, expected, got):
        assert have == want, f"{block.type} at {point or 'defaults'}"


def test_soc_h_has_boolean_parameters_as_0_or_1(tmp_path):
    cfg = tmp_path / "rect.yaml"
    cfg.write_text("platform: {name: rect, description: t}\ncpu: {frequency: 1.2GHz}\n"
                   "interconnect: {ports: {hp0: {data_width: 128, clock: 250MHz}}}\n"
                   "components:\n  ddr: {type: ddr4, base: 0x0, size: 2GiB}\n"
                   "  rectmap: {type: rectify_map, base: 0xA0000000, wide: true}\n"
                   "  rectmap2: {type: rectify_map, base: 0xA0010000}\n")
    r = run("-m", "gen", str(cfg), "-o", str(tmp_path / "out"))
    assert r.returncode == 0, r.stderr
    text = (tmp_path / "out" / "include" / "soc.h").read_text()
    assert re.search(r"^#define SOC_RECTMAP_WIDE 1u ", text, re.M)
    assert re.search(r"^#define SOC_RECTMAP2_WIDE 0u ", text, re.M)
