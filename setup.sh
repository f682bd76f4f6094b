#!/usr/bin/env bash
# sdomain setup: install what is missing (Debian packages only), build, and then
#   ./setup.sh         run the tour (the main job)
#   ./setup.sh test    run the whole test suite: the release build's tests, then the same
#                      suite built with clang under AddressSanitizer + UBSan, then each
#                      fuzz target deterministically: the committed corpus replayed and a
#                      fixed-seed run of SDOMAIN_FUZZ_RUNS mutations (default 4000);
#                      SDOMAIN_SANITIZE=0 skips the sanitizer and fuzz stages. Exploratory
#                      fuzzing (random seeds, long runs) is tests/fuzz/campaign.sh, not CI.
#   ./setup.sh build   only install and build
# Idempotent: packages already installed are not touched, and the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

BUILD_DIR=${SDOMAIN_BUILD_DIR:-build}
JOBS=${SDOMAIN_JOBS:-2}

# Tools and libraries (a fresh Debian 12 may lack even g++ and cmake).
PACKAGES=(
  g++ make cmake ninja-build pkg-config git ca-certificates
  python3 python3-dev python3-sympy python3-numpy pybind11-dev
  python3-nbclient python3-nbformat python3-nbconvert python3-ipykernel python3-matplotlib jupyter-notebook
  libginac-dev libcln-dev libgmp-dev libeigen3-dev doctest-dev nlohmann-json3-dev
  libbenchmark-dev librsvg2-bin
  texlive-latex-base texlive-latex-recommended lmodern nodejs libjs-katex
  clang libclang-rt-14-dev llvm
)

missing_packages() {
  local p
  for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      echo "$p"
    fi
  done
}

install_missing() {
  local missing
  mapfile -t missing < <(missing_packages)
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
      echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
  fi
  cmake --build "$BUILD_DIR" -j "$JOBS"
  link_python_package
}

# `import sdomain` from any folder: a sdomain.pth naming this build's package folder, in the
# site-packages of Debian's python3 (/usr/local/lib/python3.X/dist-packages as root, the
# user's site-packages otherwise). A later setup of another clone points it there instead.
link_python_package() {
  local py=/usr/bin/python3 pkg="$PWD/$BUILD_DIR/python"
  [ -d "$pkg/sdomain" ] && [ -x "$py" ] || return 0
  local site
  if [ "$(id -u)" -eq 0 ]; then
    site=$("$py" -c 'import site; print(site.getsitepackages()[0])')
  else
    site=$("$py" -c 'import site; print(site.getusersitepackages())')
  fi
  mkdir -p "$site"
  if [ "$(cat "$site/sdomain.pth" 2>/dev/null)" != "$pkg" ]; then
    echo "$pkg" > "$site/sdomain.pth"
    echo "setup: import sdomain now finds $pkg (through $site/sdomain.pth)"
  fi
}

# The sanitizer build: clang, ASan + UBSan, and the libFuzzer targets. GiNaC/CLN leak a
# few bytes at start-up and on some exception paths; those are suppressed (tests/fuzz/lsan.supp).
SAN_DIR=${SDOMAIN_SAN_DIR:-build-asan}
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
sanitizer_build() {
  if [ ! -f "$SAN_DIR/CMakeCache.txt" ]; then
    CXX=clang++ cmake -S . -B "$SAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" \
      -DSDOMAIN_FUZZ=ON -DSDOMAIN_BUILD_PYTHON=OFF -DSDOMAIN_BUILD_BENCH=OFF
  fi
  cmake --build "$SAN_DIR" -j "$JOBS"
}

install_missing
build
case "${1:-tour}" in
  tour)  "$BUILD_DIR/sdomain" tour ;;
  test)
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
    if [ -d "$BUILD_DIR/python/sdomain" ]; then # the setup made the package importable anywhere
      (cd / && env -u PYTHONPATH /usr/bin/python3 -c \
        "import sdomain; print('setup: python3 in / imports', sdomain.__file__, '->', sdomain.tf('1/(s+1)').poles())")
    fi
    if [ "${SDOMAIN_SANITIZE:-1}" != 0 ]; then
      echo "setup: the test suite under AddressSanitizer + UBSan ($SAN_DIR)"
      sanitizer_build
      # the installed-package test links a consumer without the sanitizers; the typesetting
      # tests (KaTeX and pdflatex over every command's output: 9 of this run's 24 CPU-minutes
      # under the sanitizers) check layout, not memory: they run in the release build above; the
      # same renderers run under the sanitizers in cli.golden, cli.verify and the fuzzers
      ctest --test-dir "$SAN_DIR" --output-on-failure -j "$JOBS" -E '^(package\.|cli\.typeset_)'
      echo "setup: fuzzing (deterministic: the committed corpus, then ${SDOMAIN_FUZZ_RUNS:-4000} fixed-seed mutations per target)"
      tests/fuzz/run_fuzzers.sh "$SAN_DIR" "${SDOMAIN_FUZZ_RUNS:-4000}"
    fi
    ;;
  build) ;;
  *) echo "usage: ./setup.sh [tour|test|build]" >&2; exit 2 ;;
esac
