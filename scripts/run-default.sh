#!/usr/bin/env bash
# Fresh machine → installed dependencies, a Release build and the main job on its embedded
# default, written to runs/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
out=runs/default
mkdir -p "$out"
./build/granlab contact --figure "$out"
./build/granlab theory --out "$out"
echo "results in $out/"
