#!/usr/bin/env bash
# Builds tracepick (scripts/build.sh) and runs the main job: the Monte-Carlo evaluation of the pick
# diagram on the default scenario, build/apps/tracepick simulate --trials 24 --out out/simulate [ARGS...].
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash "$ROOT/scripts/build.sh" >&2

APP="$ROOT/build/apps/tracepick"
if [[ ! -x "$APP" ]]; then
  echo "[run] ERROR: $APP was not built (the tracepick app target lives in apps/)" >&2
  exit 1
fi
exec "$APP" simulate --trials 24 --out "$ROOT/out/simulate" "$@"
