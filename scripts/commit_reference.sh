#!/usr/bin/env bash
# Beside a long run of the reference study (./study.sh --configfile config/reference.yaml),
# commit its finished packing files every INTERVAL seconds (default 600), so that a lost
# work tree loses only the packings in flight; and copies of the rate benchmark's finished
# records (results/reference/rate_convergence/runs/), when that benchmark runs beside it.  Packing files are written under a hidden
# temporary name and renamed when complete, so only finished ones match seed*.nc.
#     nohup scripts/commit_reference.sh 600 > reference_commits.log 2>&1 &
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
interval="${1:-600}"
pattern=':(glob)results/reference/packings/*/N*/seed*.nc'
rate_runs=results/benchmarks/runs/rate           # the rate benchmark's records, when it runs beside
rate_copies=results/reference/rate_convergence/runs
while true; do
  # a rate record is written after its spectrum: a record present means both are complete
  for record in "$rate_runs"/*/seed*.json; do
    [ -e "$record" ] || continue
    point=$(basename "$(dirname "$record")")
    mkdir -p "$rate_copies/$point"
    cp -n "$record" "${record%.json}.spectrum.nc" "$rate_copies/$point/" 2>/dev/null || true
  done
  git add -- "$pattern" "$rate_copies" 2>/dev/null || true
  if ! git diff --cached --quiet -- results/reference; then
    count=$(git diff --cached --name-only -- results/reference | wc -l)
    git commit -q -m "Reference study: ${count} finished file(s)" -- results/reference
    echo "$(date -u +%FT%TZ) committed ${count} file(s)"
  fi
  sleep "$interval"
done
