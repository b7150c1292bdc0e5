#!/usr/bin/env bash
# radlab's one set-up script, behind the README's two commands:
#   ./setup.sh view   install what is missing, build (Release), open the viewer on the Cornell box
#                     (with no display: render it headless to a PNG and say where)
#   ./setup.sh test   the same set-up, then the whole test suite through CTest: the Release
#                     build, then again under AddressSanitizer + UndefinedBehaviorSanitizer,
#                     then 60 s of fuzzing the scene loaders (.ci/fuzz.sh)
# Extra arguments after `view` go to `radlab view`.
set -euo pipefail
cd "$(dirname "$0")"

# Debian 12 (bookworm) / Ubuntu packages radlab builds and tests with. Nothing is vendored.
packages=(
  cmake ninja-build g++ pkg-config python3-glad
  libglfw3-dev libosmesa6-dev libglm-dev libembree-dev libtinygltf-dev libimgui-dev
  libgtest-dev nlohmann-json3-dev libstb-dev libpng-dev libcli11-dev libopenexr-dev libeigen3-dev libtbb-dev
  libtinyobjloader-dev libdraco-dev libmeshoptimizer-dev
  xvfb xauth libgl1-mesa-dri
  clang libclang-rt-14-dev
  gnuplot-nox
)

install_missing_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return
  echo "setup: installing ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: setup: need root or sudo to install ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# Unity builds (CMAKE_UNITY_BUILD: a target's sources compiled a few at a time as one unit) parse
# the heavy headers (tinygltf, CLI11, GoogleTest) once a batch instead of once a file: a clean
# build in less than half the time on 2 cores. Every source still compiles alone too.
unity=-DCMAKE_UNITY_BUILD=ON

build() {
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$unity"
  cmake --build build -j "$(nproc)"
}

command=${1:-view}
[ $# -gt 0 ] && shift
case "$command" in
  view)
    install_missing_packages
    build
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
      exec build/radlab view "$@"
    fi
    build/radlab render assets/cornell_box.gltf -o radlab-cornell-box.png
    echo "setup: no display, so the Cornell box was rendered headless to $PWD/radlab-cornell-box.png"
    ;;
  test)
    install_missing_packages
    build
    ctest --test-dir build --output-on-failure -j "$(nproc)"
    # The same tests under ASan + UBSan (every finding fatal; Mesa's own leaks suppressed in
    # tests/lsan.supp), but for six long ones (below).
    cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRADLAB_SANITIZE=ON \
      "$unity"
    cmake --build build-sanitize -j "$(nproc)"
    # Nine long accuracy checks (15-30 s each there, a quarter of the sanitized run) only in the
    # Release run above: their code runs under the sanitizers in shorter tests too (the other
    # Hierarchical, Furnace*, HemicubeTest, coplanar-light, ViewFactors and Dispersion tests).
    long_accuracy_checks='^(Hierarchical\.AgreesWithSouthwellOnTheTeapotBox|SolveCli\.FurnaceReportsEmissionOverOneMinusReflectance|HemicubePhysicalBound\.HoldsOnTheCornellBox|CoplanarLightStress\.AgreesWithTheLoweredLightAndStaysFinite|ViewFactors\.CoaxialParallelDisks|Dispersion\.PathTracedPrimaryBowOfTheWaterDropsIsDescartes|HemicubeTest\.CoaxialDisksWithinTwoPercent|HemicubeTest\.FurnaceWithinHalfAPercent|HemicubeTest\.GroupedPatchesOfACurvedModelShootFromTheirSurface)$'
    ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -E "$long_accuracy_checks"
    # The scene loaders under libFuzzer (clang; ASan + UBSan) for a bounded time, 60 s in all
    # (glTF 40 s, OBJ 20 s), seeded with the bad-input corpus; any crash fails.
    .ci/fuzz.sh 60
    ;;
  *)
    echo "usage: ./setup.sh view [radlab view options] | ./setup.sh test" >&2
    exit 2
    ;;
esac
