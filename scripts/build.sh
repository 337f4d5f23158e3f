#!/usr/bin/env bash
# Installs dependencies (if missing), configures and builds tracepick (Release) in build/.
# Idempotent: re-running only rebuilds what changed. Extra arguments go to the cmake configure step.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

log() { printf '[build] %s\n' "$*"; }

bash "$ROOT/scripts/install_deps.sh"

export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
mkdir -p "$CCACHE_DIR"

JOBS="$(nproc)"
log "configuring (build/, Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
log "building with -j${JOBS}"
cmake --build build -j"${JOBS}"
log "build OK"
