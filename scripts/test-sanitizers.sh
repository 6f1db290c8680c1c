#!/usr/bin/env bash
# The second CI configuration: the whole test suite built with AddressSanitizer and
# UndefinedBehaviorSanitizer (-O1, the same code-generation flags otherwise) into build-asan/,
# and run. Any report fails the run. (-Werror is off here: GCC 12 gives false
# maybe-uninitialized warnings inside the standard library under the sanitizers; the warnings
# are checked by the main build.) Usage: scripts/test-sanitizers.sh [--ci] [ctest args]
#   --ci: the reduced set that .ci/run runs after the main suite, within CI's time
#   (docs/hardening.md): the libraries under the input readers (not cli, analysis, theory) and
#   the test executables whose tests do not run the program — core, the contact law, io, the
#   engine's neighbour, walls, integration and engine (checkpoints, the pair pass), lab (the
#   config) and fuzz (every
#   seed and regression input of the fuzz targets, through all the readers) — built and run,
#   without the engine's long determinism tests and the figure scripts.
set -euo pipefail
cd "$(dirname "$0")/.."
ci=0
if [ "${1:-}" = "--ci" ]; then ci=1; shift; fi
bash scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
flags="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags -Wno-maybe-uninitialized" \
  -DGRANLAB_WERROR=OFF -DGRANLAB_TEST_PROGRAM=$([ "$ci" -eq 1 ] && echo OFF || echo ON) \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > build-asan.configure.log 2>&1 || {
  cat build-asan.configure.log; exit 1; }
ci_modules=(core contact io neighbour walls integration engine lab fuzz)
ci_slow='^(Determinism|RunFigures)\.'   # minutes under ASan / the python figure scripts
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
