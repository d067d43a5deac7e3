#!/usr/bin/env bash
# Configures (once) and builds egotask in build/ (or $EGOTASK_BUILD_DIR).
# Extra arguments go to cmake's configure step, e.g. -DEGOTASK_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${EGOTASK_BUILD_DIR:-build}
JOBS=${EGOTASK_JOBS:-2}
# ccache keys on paths relative to the checkout: a clone elsewhere hits too.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
if [ ! -f "$BUILD_DIR/build.ninja" ] || [ "$#" -gt 0 ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
fi
cmake --build "$BUILD_DIR" -j "$JOBS"
