#!/usr/bin/env bash
# Beside a long run of the reference study (./study.sh --configfile config/reference.yaml),
# commit its finished packing files every INTERVAL seconds (default 600), so that a lost
# work tree loses only the packings in flight.  Packing files are written under a hidden
# temporary name and renamed when complete, so only finished ones match seed*.nc.
#     nohup scripts/commit_reference.sh 600 > reference_commits.log 2>&1 &
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
interval="${1:-600}"
pattern=':(glob)results/reference/packings/*/N*/seed*.nc'
while true; do
  git add -- "$pattern" 2>/dev/null || true
  if ! git diff --cached --quiet -- results/reference; then
    count=$(git diff --cached --name-only -- results/reference | wc -l)
    git commit -q -m "Reference study: ${count} finished packing(s)" -- results/reference
    echo "$(date -u +%FT%TZ) committed ${count} packing(s)"
  fi
  sleep "$interval"
done
