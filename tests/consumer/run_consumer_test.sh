#!/usr/bin/env bash
# run_consumer_test.sh BUILD_DIR WORK_DIR
# Installs the tracepick build in BUILD_DIR into WORK_DIR/prefix, then configures, builds and
# runs the outside project in project/ against it (WORK_DIR/build). Exit status 0 = pass.
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 BUILD_DIR WORK_DIR" >&2
  exit 2
fi
BUILD_DIR="$(cd "$1" && pwd)"
WORK_DIR="$2"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

rm -rf "$WORK_DIR/prefix" "$WORK_DIR/build"
mkdir -p "$WORK_DIR"
WORK_DIR="$(cd "$WORK_DIR" && pwd)"

echo "[consumer] installing $BUILD_DIR into $WORK_DIR/prefix"
cmake --install "$BUILD_DIR" --prefix "$WORK_DIR/prefix" >"$WORK_DIR/install.log" \
  || { cat "$WORK_DIR/install.log"; exit 1; }

echo "[consumer] configuring the consumer project"
# Use the same compiler as the tracepick build; keep ccache if the build used it.
CXX_COMPILER="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")"
LAUNCHER="$(sed -n 's/^CCACHE_PROGRAM:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")"
args=(-DCMAKE_PREFIX_PATH="$WORK_DIR/prefix" -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
[[ -n "$CXX_COMPILER" ]] && args+=(-DCMAKE_CXX_COMPILER="$CXX_COMPILER")
[[ -n "$LAUNCHER" && "$LAUNCHER" != *NOTFOUND ]] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$LAUNCHER")
cmake -S "$HERE/project" -B "$WORK_DIR/build" "${args[@]}"

found_dir="$(sed -n 's/^tracepick_DIR:[A-Z]*=//p' "$WORK_DIR/build/CMakeCache.txt")"
if [[ "$found_dir" != "$WORK_DIR/prefix/"* ]]; then
  echo "[consumer] FAILED: found tracepick at '$found_dir', not under $WORK_DIR/prefix" >&2
  exit 1
fi

echo "[consumer] building"
cmake --build "$WORK_DIR/build" -j2

echo "[consumer] running"
"$WORK_DIR/build/consumer"
"$WORK_DIR/build/plant_consumer"
