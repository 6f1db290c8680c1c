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
source scripts/suite-config.sh
suite_start "$@"
suite_configure build-portable -DCMAKE_BUILD_TYPE=Release -DGRANLAB_NATIVE=OFF
suite_run build-portable '' core contact engine
