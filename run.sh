#!/usr/bin/env bash
# stereovp set-up and entry point.
#   ./run.sh demo   install what is missing, build everything, run the demo
#   ./run.sh test   install what is missing, build everything, run all tests
set -euo pipefail
cd "$(dirname "$0")"

# Debian 12 packages stereovp needs; the README lists what each is for.
PACKAGES=(
  cmake ninja-build g++ pkg-config git patch
  libsystemc-dev libunicorn-dev libeigen3-dev libopencv-dev opencv-doc
  libdw-dev libcapstone-dev gdb-multiarch
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  gcc-aarch64-linux-gnu picolibc-aarch64-linux-gnu
  python3 python3-yaml python3-jinja2 python3-pytest python3-pip python3-numpy
  python3-matplotlib python3-dask python3-distributed
  verilator iverilog yosys libxml2-utils tcl
  clang libclang-rt-14-dev
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return
  echo "stereovp: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

# PyPI packages, pinned, into build/pydeps (pip --target works beside Debian's
# externally managed interpreter); tests/gen puts it on the PYTHONPATH of the
# subprocess that uses it. FuseSoC parses the generated .core files.
PYDEPS=(fusesoc==2.4.7)
# `stereovp import-events` reads aedat4 with aedat (numpy from Debian: --no-deps,
# its own folder, so nothing shadows Debian's packages in the tool's PYTHONPATH).
PYEVENTS=(aedat==2.3.0)
# The generated cocotb benches (tb/run.py; tests/gen/test_cocotb.py): cocotb 2.1,
# the newest release, runs with Debian's Icarus 11 and Python 3.11; --no-deps and
# their own folder, so pytest stays Debian's (cocotb needs pytest >= 6, Debian has 7).
PYCOCOTB=(cocotb==2.1.0 cocotbext-axi==0.1.28 cocotb-bus==0.3.0 find-libpython==0.5.1)
install_pydeps() {
  [ -d build/pydeps/fusesoc ] || python3 -m pip install --quiet --target build/pydeps "${PYDEPS[@]}"
  [ -d build/pycocotb/cocotbext ] || python3 -m pip install --quiet --no-deps --target build/pycocotb "${PYCOCOTB[@]}"
  [ -d build/pyevents/aedat ] || python3 -m pip install --quiet --no-deps --target build/pyevents "${PYEVENTS[@]}"
}

build() {
  # Debian's interpreter has the generator's packages (python3-yaml, -jinja2).
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
  cmake --build build -j 2
}

# The second build of `test` (docs/RELIABILITY.md): clang with AddressSanitizer,
# UndefinedBehaviorSanitizer and libFuzzer's coverage, the firmware ELFs of the
# first build, no benchmarks.
build_sanitized() {
  CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DSTEREOVP_FUZZ=ON -DSTEREOVP_BENCH=OFF \
    -DSTEREOVP_PREBUILT_FIRMWARE_DIR="$PWD/build/sw/apps"
  cmake --build build-asan -j 2
}

case "${1:-}" in
  demo)
    install_missing
    build
    install_pydeps
    # The census pipeline on Middlebury Aloe (from opencv-doc), 640x480.
    data=/usr/share/doc/opencv-doc/examples/data
    mkdir -p out
    build/platform/stereovp run configs/census_640x480.yaml --firmware build/sw/apps/census_stereo.elf \
      --load "$data/aloeL.jpg@left:640x480" --load "$data/aloeR.jpg@right:640x480" \
      --dump disparity:640x480:jet64@out/disparity.png \
      --report out/report.json --trace out/trace.json
    echo "stereovp: wrote out/disparity.png, out/report.json, out/trace.json"
    ;;
  test)
    install_missing
    build
    install_pydeps
    ctest --test-dir build --output-on-failure -j 2
    # The whole suite again, sanitized; the first ASan/UBSan report fails it.
    # Labels gen and sw run no C++ of ours (the generator, RTL tools, readelf).
    build_sanitized
    ctest --test-dir build-asan --output-on-failure -j 2 -LE 'fuzz|gen|sw'
    # About 60 s per harness of fuzzing (the long run: docs/RELIABILITY.md).
    ctest --test-dir build-asan --output-on-failure -j 2 -L fuzz
    ;;
  *)
    echo "usage: $0 demo|test" >&2
    exit 2
    ;;
esac
