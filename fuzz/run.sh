#!/usr/bin/env bash
# Builds the fuzz targets with clang in build-fuzz/ and runs each for SECONDS (default 60)
# from a fixed seed, starting from the measured bicycles of data/bicycles (as text, and as
# JSON written by the whipple program WHIPPLE, default build/app/whipple), from the
# reference values of data/reference and from two input tables written below. A crash, leak,
# undefined behaviour, failed check or hang (10 s on one input) ends it with a non-zero
# status and leaves the input in build-fuzz/artifacts/.
# usage: bash fuzz/run.sh [SECONDS] [WHIPPLE]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
whipple=${2:-build/app/whipple}

cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DWHIPPLE_FUZZERS=ON > /dev/null
cmake --build build-fuzz
mkdir -p build-fuzz/artifacts
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/text" "$work/json" "$work/reference" "$work/inputs" "$work/text-seeds" "$work/json-seeds" \
  "$work/inputs-seeds"
cp -r data/reference "$work/reference-seeds"
for file in data/bicycles/*Benchmark.txt; do
  cp "$file" "$work/text-seeds/"
  # A bicycle the model refuses (one breaks the inertia triangle) has no JSON form.
  "$whipple" params --bicycle "$file" --json > "$work/json-seeds/$(basename "$file" .txt).json" 2> /dev/null ||
    rm "$work/json-seeds/$(basename "$file" .txt).json"
done
# Input tables: whipple's own headers with every column, and bare names in another order with
# CRLF line ends, a blank line and spaces around the fields.
printf 't [s],T_delta [N m],T_phi [N m],T_thetaR [N m]\n-1,0,0,0\n0.5,1.5,-0.25,2\n1,0,0,0\n' \
  > "$work/inputs-seeds/units.csv"
printf 't,T_thetaR,T_delta\r\n0,1,2\r\n\r\n1e-3, 3 ,+4\r\n' > "$work/inputs-seeds/bare.csv"
for target in parameters_text:text parameters_json:json reference_json:reference input_table:inputs; do
  name=${target%%:*} corpus=${target##*:}
  echo "== fuzz_$name: $seconds s =="
  build-fuzz/fuzz/fuzz_$name -seed=1 -max_total_time="$seconds" -timeout=10 \
    -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/ "$work/$corpus" "$work/$corpus-seeds"
done
