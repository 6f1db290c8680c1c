#!/usr/bin/env bash
# Installs the Debian packages granlab needs to build, test and plot — only those missing.
# Non-interactive; uses sudo when not run as root. Extra packages as arguments (scripts/fuzz.sh:
# clang and its libFuzzer runtime).
set -euo pipefail
PKGS=(
  g++ cmake make pkg-config
  libtomlplusplus-dev   # TOML config files
  libcli11-dev          # command line
  libfmt-dev            # formatting
  nlohmann-json3-dev    # summary.json and the other JSON files
  libgtest-dev libgmock-dev   # tests
  python3-matplotlib python3-numpy   # figures (run with /usr/bin/python3)
  "$@"
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
