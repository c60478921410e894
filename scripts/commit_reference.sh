#!/usr/bin/env bash
# Beside a long run of the reference study (./study.sh --configfile config/reference.yaml),
# commit its finished packing files every INTERVAL seconds (default 600), so that a lost
# work tree loses only the packings in flight; and copies of the long benchmark sweeps'
# finished records (results/benchmarks/runs/{rate,rate_N*,timestep_control_N*}/ ->
# results/reference/benchmark_runs/, restored by scripts/restore_benchmark_runs.sh), and the
# N = 16000 timing's table (paper_scale.csv, kept as a record, not restored), when those
# benchmarks run beside it.  Packing files are written under a hidden temporary name
# and renamed when complete, so only finished ones match seed*.nc; a record is written
# after its spectrum, so a record present means both are complete.  The copy of a packing's
# checkpoint in flight (scripts/in_flight_checkpoints.py) is removed once the packing is committed.
#     nohup scripts/commit_reference.sh 600 > reference_commits.log 2>&1 &
#     scripts/commit_reference.sh once          # one pass, then exit
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
interval="${1:-600}"
pattern=':(glob)results/reference/packings/*/N*/seed*.nc'
runs=results/benchmarks/runs
copies=results/reference/benchmark_runs
# copy FILE into folder DIR unless the same bytes are there: a record made again (e.g. after
# an engine fix) replaces its committed copy
keep_copy() {
  mkdir -p "$2"
  cmp -s "$1" "$2/$(basename "$1")" || cp "$1" "$2/" || true
}
while true; do
  for record in "$runs"/rate/*/seed*.json "$runs"/rate_N*/*/seed*.json "$runs"/timestep_control_N*/*/seed*.json; do
    [ -e "$record" ] || continue
    point_dir=${record#"$runs"/}
    point_dir=$(dirname "$point_dir")     # {sweep}/{point}
    for file in "$record" "${record%.json}.spectrum.nc"; do
      keep_copy "$file" "$copies/$point_dir"
    done
  done
  # the N = 16000 timing: its table is the record (the packing is not kept)
  if [ -e results/benchmarks/paper_scale.csv ]; then
    keep_copy results/benchmarks/paper_scale.csv "$copies"
  fi
  # new and changed files only: a packing that Snakemake removed to remake it is never
  # committed as deleted
  git add --ignore-removal -- "$pattern" 2>/dev/null || true
  # apart: a path that does not exist fails the whole of a git add
  if [ -d "$copies" ]; then git add --ignore-removal -- "$copies" || true; fi
  # the copy of a committed packing's checkpoint in flight is staged for removal
  python3 scripts/in_flight_checkpoints.py prune || true
  # what is staged, and only that: a tracked file missing from the work tree (a packing
  # Snakemake removed to remake it) is not committed as deleted
  mapfile -t staged < <(git diff --cached --name-only -- results/reference)
  if [ "${#staged[@]}" -gt 0 ]; then
    count=${#staged[@]}
    # a commit made by hand at the same moment holds the index lock: try again next round
    if git commit -q -m "Reference study: ${count} finished file(s)" -- "${staged[@]}"; then
      echo "$(date -u +%FT%TZ) committed ${count} file(s)"
    else
      echo "$(date -u +%FT%TZ) commit failed (index busy?); next round"
    fi
  fi
  [ "$interval" = once ] && break
  sleep "$interval"
done
