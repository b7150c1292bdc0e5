#!/usr/bin/env bash
# Fuzzes the scene loader for a bounded time: builds tests/fuzz with clang in build-fuzz/
# (-DRADLAB_FUZZ=ON: libFuzzer + ASan + UBSan) and runs it from the bad-input corpus and the
# shipped scenes. Fails on any crash, sanitizer report, leak, hang (10 s an input) or allocation
# over 2 GiB; the input that did it is left in build-fuzz/artifacts/.
#   .ci/fuzz.sh [SECONDS]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRADLAB_FUZZ=ON -DRADLAB_BUILD_TESTS=OFF
cmake --build build-fuzz --target gltf_loader_fuzzer

# Seeds: only the scenes (not the scripts or images beside them). New inputs the fuzzer finds go
# to build-fuzz/corpus, which is kept between runs so that they build on each other.
rm -rf build-fuzz/seeds
mkdir -p build-fuzz/seeds build-fuzz/corpus build-fuzz/artifacts
cp tests/corpus/*.gltf tests/corpus/*.glb assets/*.gltf tests/data/*.gltf build-fuzz/seeds/
status=0
build-fuzz/tests/fuzz/gltf_loader_fuzzer build-fuzz/corpus build-fuzz/seeds \
  -dict=tests/fuzz/gltf.dict -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
  -max_len=262144 -artifact_prefix=build-fuzz/artifacts/ -print_final_stats=1 \
  >build-fuzz/fuzz.log 2>&1 || status=$?
# The progress lines are many; the end says how it went (stat::number_of_executed_units).
grep -v -E '^#[0-9]+.*(NEW|REDUCE|pulse)' build-fuzz/fuzz.log | tail -n 60
if [ "$status" -ne 0 ]; then
  echo "error: fuzz: the loader fuzzer failed (exit $status); inputs in build-fuzz/artifacts/" >&2
  exit 1
fi
echo "fuzz: $(grep -o 'number_of_executed_units: [0-9]*' build-fuzz/fuzz.log | tail -1) in ${seconds} s, no findings"
