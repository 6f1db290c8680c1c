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
source scripts/suite-config.sh
suite_start "$@"
flags="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
suite_configure build-asan -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS="$flags -Wno-maybe-uninitialized" -DGRANLAB_WERROR=OFF \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# --ci: without the tests that take minutes under ASan and the python figure scripts
suite_run build-asan '^(Determinism|RunFigures)\.' core contact io neighbour walls integration \
  engine lab fuzz
