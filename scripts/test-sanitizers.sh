#!/usr/bin/env bash
# The second CI configuration: the whole test suite built with AddressSanitizer and
# UndefinedBehaviorSanitizer (-O1, the same code-generation flags otherwise) into build-asan/,
# and run. Any report fails the run. (-Werror is off here: GCC 12 gives false
# maybe-uninitialized warnings inside the standard library under the sanitizers; the warnings
# are checked by the main build.) Usage: scripts/test-sanitizers.sh [--ci] [ctest args]
#   --ci: the reduced set that .ci/run runs after the main suite (docs/hardening.md): the
#   program and the test executables of the input readers and what they stand on — core,
#   contact, io, probe, engine (checkpoints), lab (the config), cli (bad input) and fuzz (every
#   seed and regression input of the fuzz targets) — built and run, the slow end-to-end tests
#   of those executables left to the full configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
ci=0
if [ "${1:-}" = "--ci" ]; then ci=1; shift; fi
bash scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
flags="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags -Wno-maybe-uninitialized" \
  -DGRANLAB_WERROR=OFF \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > build-asan.configure.log 2>&1 || {
  cat build-asan.configure.log; exit 1; }
ci_modules=(core contact io probe engine lab cli fuzz)
ci_slow='^(Interrupt|RunFigures)\.'   # end to end through python or signals: full configuration only
if [ "$ci" -eq 1 ]; then
  cmake --build build-asan -j"$jobs" --target "${ci_modules[@]/#/test_}"
else
  cmake --build build-asan -j"$jobs"
fi
cd build-asan
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
if [ "$ci" -eq 1 ]; then
  labels=$(IFS='|'; echo "^(${ci_modules[*]})\$")
  ctest --output-on-failure -j"$jobs" --timeout 900 -L "$labels" -E "$ci_slow" "$@"
else
  ctest --output-on-failure -j"$jobs" --timeout 900 "$@"
fi
