#!/usr/bin/env bash
# Copy the committed records of the long benchmark sweeps (results/reference/benchmark_runs/,
# made by scripts/commit_reference.sh) back to results/benchmarks/runs/, where Snakemake
# takes them as done: a fresh clone or a lost work tree resumes those sweeps
# (./study.sh results/benchmarks/rate.csv ...) from the packings already made.  Records
# already there are kept.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
copies=results/reference/benchmark_runs
runs=results/benchmarks/runs
for point_dir in "$copies"/*/*/; do
  [ -d "$point_dir" ] || continue
  target="$runs/${point_dir#"$copies"/}"
  mkdir -p "$target"
  cp -n "$point_dir"/seed* "$target"/
done
echo "restored $(find "$copies" -name 'seed*.json' | wc -l) record(s) into $runs"
