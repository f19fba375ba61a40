#!/usr/bin/env bash
# MATRVO Sandbox set-up: installs the missing Debian packages, configures and builds, then runs
# the requested job.
#   ./setup.sh run    build, then run the main job on the shipped default (see README)
#   ./setup.sh test   build, then run every test with ctest
#   ./setup.sh build  build only
#   ./setup.sh deps   install the missing packages only
#   ./setup.sh packages | programs   print the Debian packages / the programs the tests call
# Environment: BUILD_DIR (default build), JOBS (default: number of cores), CMAKE_ARGS.
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-build}
case "$mode" in
  run | test | build | deps | packages | programs) ;;
  *) echo "usage: ./setup.sh [run|test|build|deps|packages|programs]" >&2; exit 2 ;;
esac
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}

# Every Debian package the build, the tests and the tools use; the one list (.ci/run checks it
# against the headers the compiler actually read and the programs the tests call).
packages=(cmake g++ ninja-build pkg-config libbox2d-dev libeigen3-dev libcgal-dev libsdl2-dev
          libimgui-dev libosmesa6-dev libgtest-dev libgmock-dev libbenchmark-dev libnanoflann-dev
          nlohmann-json3-dev libstb-dev libcli11-dev fonts-dejavu-core
          xvfb xauth xdotool clang libclang-rt-14-dev
          python3-dev pybind11-dev python3-numpy ffmpeg libcairo2-dev)
# Programs the tests and CI call by name (each from one of the packages above). Python by its
# full path: the module is built for Debian's interpreter, whatever python3 comes first on PATH.
programs=(cmake ninja c++ pkg-config xvfb-run xauth xdotool clang++ /usr/bin/python3 ffmpeg ffprobe)
case "$mode" in
  packages) printf '%s\n' "${packages[@]}"; exit 0 ;;
  programs) printf '%s\n' "${programs[@]}"; exit 0 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup.sh: missing Debian packages; run as root, or install them with:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[[ $mode == deps ]] && exit 0

cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-}
cmake --build "$BUILD_DIR" -j "$JOBS"

case "$mode" in
  build) ;;
  run)
    mkdir -p out
    sandbox="$BUILD_DIR"/bin/sandbox
    echo "== CTMAT, disc and ellipse of every shipped outline =="
    "$sandbox" ctmat assets/shapes/*.json --svg out/ctmat
    echo "pictures: out/ctmat/*.svg"
    echo
    echo "== Audit of the default scenario (assets/scenarios/antipodal_mixed.json), all methods =="
    "$sandbox" audit assets/scenarios/antipodal_mixed.json --methods orca,ervo,matrvo
    echo
    "$sandbox" shot assets/scenarios/antipodal_mixed.json --out out/antipodal_mixed.png --step 100
    echo "screenshot: out/antipodal_mixed.png"
    ;;
  test)
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 900
    ;;
esac
