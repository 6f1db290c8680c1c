# Shared by the test configurations beside the main suite (test-sanitizers.sh,
# test-portable.sh); sourced from the checkout's root, with the script's arguments.
#   suite_start "$@"            installs the dependencies; sets ci (1 with a first argument
#                               --ci), jobs, and SUITE_ARGS (the arguments left, for ctest)
#   suite_configure DIR ARGS…   configures DIR with cmake ARGS (its log in DIR.configure.log),
#                               test executables without the program with --ci
#   suite_run DIR EXCLUDE MOD…  builds DIR, with --ci only the test executables of the modules
#                               MOD, and runs their tests (--ci: without those matching the
#                               regular expression EXCLUDE; '' excludes none), else everything
suite_start() {
  ci=0
  if [ "${1:-}" = "--ci" ]; then ci=1; shift; fi
  SUITE_ARGS=("$@")
  bash scripts/install-deps.sh
  jobs=$(nproc 2>/dev/null || echo 2)
}
suite_configure() {
  local dir=$1; shift
  cmake -S . -B "$dir" -DGRANLAB_TEST_PROGRAM=$([ "$ci" -eq 1 ] && echo OFF || echo ON) "$@" \
    > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; exit 1; }
}
suite_run() {
  local dir=$1 exclude=$2; shift 2
  local modules=("$@")
  if [ "$ci" -eq 1 ]; then
    cmake --build "$dir" -j"$jobs" --target "${modules[@]/#/test_}"
  else
    cmake --build "$dir" -j"$jobs"
  fi
  cd "$dir"
  if [ "$ci" -eq 1 ]; then
    local labels
    labels=$(IFS='|'; echo "^(${modules[*]})\$")
    ctest --output-on-failure -j"$jobs" --timeout 900 -L "$labels" \
      ${exclude:+-E "$exclude"} "${SUITE_ARGS[@]}"
  else
    ctest --output-on-failure -j"$jobs" --timeout 900 "${SUITE_ARGS[@]}"
  fi
}
