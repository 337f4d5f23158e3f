#!/usr/bin/env bash
# Builds tracepick (scripts/build.sh) and runs the whole test suite with ctest.
# The exit status is ctest's.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash "$ROOT/scripts/build.sh"

printf '[test] running ctest\n'
exec ctest --test-dir build --output-on-failure -j"$(nproc)"
