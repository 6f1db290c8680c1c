#!/usr/bin/env bash
# Fuzz the input readers with libFuzzer (docs/hardening.md). Builds the targets of tests/fuzz/
# with clang, ASan and UBSan into build-fuzz/, makes what needs this build (a real checkpoint
# as a seed, a dictionary of the config's keys for the TOML targets), and runs each target for
# SECONDS from its seeds, its regression inputs and the corpus it grew in earlier runs
# (build-fuzz/corpus/). Each input that crashes, trips a sanitizer, hangs (-timeout), or takes
# too much memory (-rss_limit_mb) is copied to tests/fuzz/regressions/<target>/, where the
# regular suite's test_fuzz replays it; the script then fails.
# Usage: scripts/fuzz.sh [seconds-per-target (60)] [target ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
all=(config campaign packing probe_path checkpoint checkpoint_payload)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

# clang with libFuzzer and its sanitizer runtimes, and clang's OpenMP.
bash scripts/install-deps.sh clang libclang-rt-14-dev libomp-dev
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None -DGRANLAB_FUZZ=ON \
  -DGRANLAB_TESTS=OFF -DGRANLAB_WERROR=OFF > build-fuzz.configure.log 2>&1 || {
  cat build-fuzz.configure.log; exit 1; }
cmake --build build-fuzz -j"$jobs" --target fuzz_seeds "${targets[@]/#/fuzz_}"

out=build-fuzz/fuzz-run
rm -rf "$out" && mkdir -p "$out/tmp"
build-fuzz/tests/fuzz/fuzz_seeds "$out/seeds"
export TMPDIR="$PWD/$out/tmp"   # the targets' scratch files
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
summary="$out/summary.txt"
found=0
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus" "$out/artifacts/$t"
  dirs=("$corpus")
  for d in tests/fuzz/corpus/$t tests/fuzz/regressions/$t "$out/seeds/$t"; do
    [ -d "$d" ] && dirs+=("$d")
  done
  dict=()
  case $t in config|campaign) dict=(-dict="$out/seeds/toml.dict") ;; esac
  echo "fuzz: $t for ${seconds} s"
  status=0
  "build-fuzz/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$out/artifacts/$t/" "${dict[@]}" "${dirs[@]}" \
    > "$out/$t.log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$t.log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$out/$t.log" | tail -1 || true)
  result="ok"
  if [ "$status" -ne 0 ] || [ -n "$(ls -A "$out/artifacts/$t")" ]; then
    found=1
    result="FINDING (exit $status)"
    mkdir -p "tests/fuzz/regressions/$t"
    for a in "$out/artifacts/$t"/*; do
      [ -e "$a" ] || continue
      cp "$a" "tests/fuzz/regressions/$t/"
      result+=" tests/fuzz/regressions/$t/$(basename "$a")"
    done
    grep -m 3 -E '^==[0-9]+==ERROR|runtime error|^terminate|what\(\)|ALARM|out-of-memory' \
      "$out/$t.log" || true
  fi
  line="$t: ${seconds} s, ${execs:-?} executions, ${cov:-cov ?}, corpus $(ls "$corpus" | wc -l): $result"
  echo "fuzz: $line" && echo "$line" >> "$summary"
done
rm -rf "$out/tmp"
echo "fuzz: summary in $summary (logs: $out/<target>.log)"
if [ "$found" -ne 0 ]; then
  echo "fuzz: findings, kept as regression inputs under tests/fuzz/regressions/ (replayed by test_fuzz)"
  exit 1
fi
