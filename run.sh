#!/usr/bin/env bash
# GameComic's one entry point: installs what is missing, builds, then runs the demo or the tests.
#   ./run.sh demo      simulate the demo session and make its books under out/demo
#   ./run.sh test      run the whole test suite
#   ./run.sh build     only build (build/gamecomic)
#   ./run.sh bench     build and run the benchmarks
#   ./run.sh sanitize  build with AddressSanitizer and UndefinedBehaviorSanitizer into
#                      build-sanitize/ and run the test suite there
set -euo pipefail
cd "$(dirname "$0")"

# The Debian 12 packages GameComic needs to build, run and test: the one list.
PACKAGES=(
  cmake ninja-build g++ pkg-config
  libtinyxml2-dev libtomlplusplus-dev libcli11-dev libfmt-dev
  libcairo2-dev libpango1.0-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-photo-dev
  libzip-dev libkainjow-mustache-dev libqpdf-dev libpng-dev libjpeg-dev
  libglm-dev libepoxy-dev libegl-dev libgl1-mesa-dri libegl-mesa0 libglu1-mesa-dev
  catch2 libbenchmark-dev
  freedoom fonts-comic-neue fonts-dejavu-core fonts-wqy-microhei
  libxml2-utils qpdf poppler-utils librsvg2-bin chromium nodejs
)

install_missing_packages() {
  local missing=()
  for package in "${PACKAGES[@]}"; do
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

build() {
  local dir=$1
  shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S . -B "$dir" -G Ninja "$@"
  fi
  cmake --build "$dir" --parallel "$(nproc)"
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
    ctest --test-dir build --output-on-failure --parallel "$jobs"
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
    ;;
  demo)
    install_missing_packages
    build build
    build/gamecomic demo -o out/demo
    echo "The books are in out/demo: open out/demo/index.html, or out/demo/green-lod2/green-lod2.pdf."
    ;;
  *)
    echo "usage: ./run.sh demo|test|build|bench|sanitize" >&2
    exit 2
    ;;
esac
