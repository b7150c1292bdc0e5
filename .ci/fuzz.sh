#!/usr/bin/env bash
# Fuzzes the scene loaders for a bounded time: builds tests/fuzz with clang in build-fuzz/
# (-DRADLAB_FUZZ=ON: libFuzzer + ASan + UBSan) and runs each from the bad-input corpus and the
# shipped scenes: the glTF loader (Draco and meshopt included) for two thirds of the time, the
# OBJ + MTL loader for the rest. Fails on any crash, sanitizer report, leak, hang (10 s an
# input) or allocation over 2 GiB; the input that did it is left in build-fuzz/artifacts/.
#   .ci/fuzz.sh [SECONDS]   (default 60, in all)
# RADLAB_FUZZ_BUILD names another build folder than build-fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
gltf_seconds=$((seconds * 2 / 3))
obj_seconds=$((seconds - gltf_seconds))
build=${RADLAB_FUZZ_BUILD:-build-fuzz}

CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRADLAB_FUZZ=ON -DRADLAB_BUILD_TESTS=OFF -DCMAKE_UNITY_BUILD=ON
cmake --build "$build" --target gltf_loader_fuzzer obj_loader_fuzzer

# Seeds: only the scenes (not the scripts or images beside them). New inputs the fuzzers find go
# to $build/corpus and $build/obj-corpus, kept between runs so that they build on each other.
rm -rf "$build/seeds" "$build/obj-seeds"
mkdir -p "$build/seeds" "$build/corpus" "$build/obj-seeds" "$build/obj-corpus" "$build/artifacts"
cp tests/corpus/*.gltf tests/corpus/*.glb assets/*.gltf tests/data/*.gltf "$build/seeds/"
cp tests/corpus/*.obj assets/*.obj "$build/obj-seeds/"
# OBJ seeds that carry their material library inline (after "#mtl"), so that the MTL parser is
# fuzzed as well.
for obj in tests/corpus/obj_lit_square.obj tests/corpus/obj_glass_and_mirror.obj \
           assets/cornell_box.obj; do
  mtl=$(dirname "$obj")/$(sed -n 's/^mtllib //p' "$obj")
  { sed 's/^mtllib .*/mtllib fuzz.mtl/' "$obj"; printf '\n#mtl\n'; cat "$mtl"; } \
    >"$build/obj-seeds/inline-$(basename "$obj")"
done

# run NAME SECONDS DICT CORPUS SEEDS
run() {
  local status=0
  "$build/tests/fuzz/$1" "$build/$4" "$build/$5" -dict="$3" -max_total_time="$2" \
    -rss_limit_mb=2048 -timeout=10 -max_len=262144 -artifact_prefix="$build/artifacts/" \
    -print_final_stats=1 >"$build/$1.log" 2>&1 || status=$?
  # The progress lines are many; the end says how it went (stat::number_of_executed_units).
  grep -v -E '^#[0-9]+.*(NEW|REDUCE|pulse)' "$build/$1.log" | tail -n 40
  if [ "$status" -ne 0 ]; then
    echo "error: fuzz: $1 failed (exit $status); inputs in $build/artifacts/" >&2
    exit 1
  fi
  echo "fuzz: $1: $(grep -o 'number_of_executed_units: [0-9]*' "$build/$1.log" | tail -1) in $2 s, no findings"
}
run gltf_loader_fuzzer "$gltf_seconds" tests/fuzz/gltf.dict corpus seeds
run obj_loader_fuzzer "$obj_seconds" tests/fuzz/obj.dict obj-corpus obj-seeds
