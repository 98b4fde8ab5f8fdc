#!/usr/bin/env bash
# GameComic's one entry point: installs what is missing, builds, then runs the demo or the tests.
#   ./run.sh demo      simulate the demo session and make its books under out/demo
#   ./run.sh test      run the whole test suite; `./run.sh test unit` (or e2e, fuzz) one kind
#   ./run.sh build     only build (build/gamecomic)
#   ./run.sh bench     build and run the benchmarks
#   ./run.sh sanitize  build with AddressSanitizer and UndefinedBehaviorSanitizer into
#                      build-sanitize/ and run the test suite there
#   ./run.sh cluster-test  start a one-node Slurm cluster here (as root), run the batch recipe
#                      of deploy/slurm on it and compare its books with a local batch
#   ./run.sh packages / runtime-packages  print the Debian packages to build / to run
set -euo pipefail
cd "$(dirname "$0")"

# The Debian 12 packages GameComic needs to build, run and test: the one list.
PACKAGES=(
  cmake ninja-build g++ pkg-config
  libtinyxml2-dev libpugixml-dev libtomlplusplus-dev libcli11-dev libfmt-dev
  libcairo2-dev libpango1.0-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-photo-dev
  libzip-dev libkainjow-mustache-dev libqpdf-dev libpng-dev libjpeg-dev libssl-dev
  libglm-dev libepoxy-dev libegl-dev libgl1-mesa-dri libegl-mesa0 libglu1-mesa-dev
  catch2 libbenchmark-dev
  freedoom fonts-comic-neue fonts-dejavu-core fonts-wqy-microhei fonts-noto-color-emoji
  icc-profiles-free libgs-common
  libxml2-utils qpdf poppler-utils ghostscript librsvg2-bin chromium nodejs calibre
  clang libclang-rt-14-dev clang-format time
  dpkg-dev patch libsdl2-dev libsdl2-mixer-dev dsda-doom
)

# What the installed program needs to run (deploy/Containerfile's runtime image).
RUNTIME_PACKAGES=(
  libtinyxml2-9 libpugixml1v5 libtomlplusplus3 libfmt9 libcairo2 libpango-1.0-0 libpangocairo-1.0-0 libfontconfig1
  libopencv-core406 libopencv-imgproc406 libopencv-imgcodecs406 libzip4 libqpdf29 libpng16-16
  libjpeg62-turbo libssl3 libglib2.0-0 libepoxy0 libegl1 libgl1-mesa-dri libegl-mesa0 libglu1-mesa
  freedoom fonts-comic-neue fonts-dejavu-core fonts-wqy-microhei fonts-noto-color-emoji
  icc-profiles-free libgs-common
  libsdl2-2.0-0 libsdl2-mixer-2.0-0 libsamplerate0
)

# The packages named (default: PACKAGES) that are not installed yet, installed.
install_missing_packages() {
  local wanted=("$@")
  [ ${#wanted[@]} -eq 0 ] && wanted=("${PACKAGES[@]}")
  local missing=()
  for package in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing missing packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Warnings are errors here and in CI (a user's own cmake build only warns). The Doom engine that
# `gamecomic import` plays demos in is built beside the program (engine/build.sh; once).
build() {
  local dir=$1
  shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S . -B "$dir" -G Ninja -DGAMECOMIC_WERROR=ON "$@"
  fi
  engine/build.sh "$dir"
  cmake --build "$dir" --parallel "$(nproc)"
}

# Every C++ file follows the repository's .clang-format (clang-format -i FILE fixes one).
check_format() {
  local files
  mapfile -t files < <(find src tests bench -name '*.cpp' -o -name '*.h' | sort)
  if ! clang-format --dry-run --Werror "${files[@]}" 2> build/format.log; then
    grep -E "^[^ ].*: (error|warning):" build/format.log | cut -d: -f1 | sort -u | sed 's/^/not formatted: /' >&2
    echo "run clang-format -i on them (see build/format.log)" >&2
    return 1
  fi
  echo "the code follows .clang-format (${#files[@]} files)"
}

# The fuzz targets of tests/fuzz as libFuzzer programs (clang), each run for $1 seconds on its
# corpus under build-fuzz/corpus (kept between runs, started from the seed inputs), with the
# random seed $2 (0: a new one each run). An input that crashes is saved under
# build-fuzz/crashes/<target>/: copy it to tests/fuzz/regressions/<target>/ once it is fixed,
# so the test suite keeps it.
fuzz() {
  local seconds=$1 seed=${2:-0}
  if [ ! -f build-fuzz/build.ninja ]; then
    CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DGAMECOMIC_FUZZ=ON -DGAMECOMIC_TESTS=OFF \
      -DGAMECOMIC_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
  fi
  cmake --build build-fuzz --parallel "$(nproc)" --target gamecomic_fuzzers
  build-fuzz/tests/fuzz/make_fuzz_seeds build-fuzz/tests/fuzz/seeds/wad
  local -A seeds=([log]=samples/logs [style_sheet]=styles [scenario]=samples/scenarios
                  [wad]=build-fuzz/tests/fuzz/seeds/wad [demo]=tests/fuzz/seeds/demo)
  local status=0
  for target in log style_sheet scenario wad demo; do
    local corpus=build-fuzz/corpus/$target crashes=build-fuzz/crashes/$target
    mkdir -p "$corpus" "$crashes"
    local dict=()
    [ -f "tests/fuzz/$target.dict" ] && dict=(-dict="tests/fuzz/$target.dict")
    echo "fuzz_$target: $seconds s"
    if ! UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=0 \
        "build-fuzz/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
        -max_len=65536 -seed="$seed" -print_final_stats=1 -artifact_prefix="$crashes/" "${dict[@]}" \
        "$corpus" "${seeds[$target]}" "tests/fuzz/regressions/$target" > "build-fuzz/fuzz_$target.log" 2>&1; then
      echo "fuzz_$target found an input that fails: see build-fuzz/fuzz_$target.log and $crashes" >&2
      tail -40 "build-fuzz/fuzz_$target.log" >&2
      status=1
    else
      grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "build-fuzz/fuzz_$target.log" | tr '\n' ' '
      echo
    fi
  done
  return $status
}

jobs=$(nproc)
command=${1:-}
case "$command" in
  build)
    install_missing_packages
    build build
    ;;
  test)
    install_missing_packages
    build build
    check_format
    # Every test is labelled unit, e2e or fuzz: none may be left out of the three.
    unlabelled=$(ctest --test-dir build -N -LE '^(unit|e2e|fuzz)$' | grep -c '^ *Test *#' || true)
    if [ "$unlabelled" -ne 0 ]; then
      ctest --test-dir build -N -LE '^(unit|e2e|fuzz)$' >&2
      echo "$unlabelled tests have no label unit, e2e or fuzz (tests/CMakeLists.txt)" >&2
      exit 1
    fi
    case "${2:-}" in
      unit|e2e|fuzz) ctest --test-dir build --output-on-failure --parallel "$jobs" -L "^$2\$" ;;
      "")
        ctest --test-dir build --output-on-failure --parallel "$jobs"
        fuzz 10 1  # a short fuzz run of each reader, the same each time; ./run.sh fuzz runs longer
        ;;
      *) echo "usage: ./run.sh test [unit|e2e|fuzz]" >&2; exit 2 ;;
    esac
    ;;
  fuzz)
    install_missing_packages
    fuzz "${2:-300}"
    ;;
  sanitize)
    install_missing_packages
    build build-sanitize -DGAMECOMIC_SANITIZE=ON -DGAMECOMIC_BENCH=OFF
    LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp" \
      ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs"
    ;;
  bench)
    install_missing_packages
    build build
    for benchmark in build/bench/bench_*; do
      [ -x "$benchmark" ] && "$benchmark"
    done
    bench/bench_book.sh build/gamecomic
    ;;
  cluster-test)
    install_missing_packages
    install_missing_packages slurm-wlm munge
    build build
    tests/cluster/slurm_test.sh build/gamecomic build/cluster-test
    ;;
  packages)
    echo "${PACKAGES[*]}"
    ;;
  runtime-packages)
    echo "${RUNTIME_PACKAGES[*]}"
    ;;
  demo)
    install_missing_packages
    build build
    build/gamecomic demo -o out/demo
    echo "The books are in out/demo: open out/demo/index.html, or out/demo/green-lod2/green-lod2.pdf."
    ;;
  *)
    echo "usage: ./run.sh demo|test|build|bench|sanitize|fuzz [SECONDS]|cluster-test|packages|runtime-packages" >&2
    exit 2
    ;;
esac
