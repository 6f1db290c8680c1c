#!/usr/bin/env bash
# Fresh machine → installed dependencies, a Release build and the main job on its embedded
# default, written to runs/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
# The embedded default test: a scale model of the paper's dense CTC (beta = 0.3, 100 kPa).
./build/granlab run --out runs/default --force
