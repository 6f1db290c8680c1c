#!/usr/bin/env bash
# The portable build: the code compiled for the plain x86-64 baseline (-DGRANLAB_NATIVE=OFF:
# SSE2, no AVX), where the engine evaluates every contact through the one-contact law and
# core/pack.hpp's packs take their plain C++ fallbacks, into build-portable/, and its tests
# run (docs/engine.md, "One step"; docs/benchmark.md). Usage:
# scripts/test-portable.sh [--ci] [ctest args]
#   --ci: the test executables of the code that has a fast path and a fallback — core, the
#   contact law (the packs of 4 and 8 lane by lane) and the engine (the pair and wall passes,
#   the step at any thread count) — built and run, which .ci/run does after the main suite.
set -euo pipefail
cd "$(dirname "$0")/.."
ci=0
if [ "${1:-}" = "--ci" ]; then ci=1; shift; fi
bash scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build-portable -DCMAKE_BUILD_TYPE=Release -DGRANLAB_NATIVE=OFF \
  -DGRANLAB_TEST_PROGRAM=$([ "$ci" -eq 1 ] && echo OFF || echo ON) \
  > build-portable.configure.log 2>&1 || { cat build-portable.configure.log; exit 1; }
ci_modules=(core contact engine)
if [ "$ci" -eq 1 ]; then
  cmake --build build-portable -j"$jobs" --target "${ci_modules[@]/#/test_}"
else
  cmake --build build-portable -j"$jobs"
fi
cd build-portable
if [ "$ci" -eq 1 ]; then
  labels=$(IFS='|'; echo "^(${ci_modules[*]})\$")
  ctest --output-on-failure -j"$jobs" --timeout 900 -L "$labels" "$@"
else
  ctest --output-on-failure -j"$jobs" --timeout 900 "$@"
fi
