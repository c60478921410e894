#!/usr/bin/env bash
# Copy the committed records of the long benchmark sweeps (results/reference/benchmark_runs/,
# made by scripts/commit_reference.sh) back to results/benchmarks/runs/, where Snakemake
# takes them as done: a fresh clone or a lost work tree resumes those sweeps
# (./study.sh results/benchmarks/rate.csv ...) from the packings already made.  Files
# already there are kept (a local record is newer than its committed copy or the same).
# Snakemake takes a restored record as done: remove a sweep's records there (and here) to
# make them again.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
copies=results/reference/benchmark_runs
runs=results/benchmarks/runs
restored=0
for point_dir in "$copies"/*/*/; do
  [ -d "$point_dir" ] || continue
  target="$runs/${point_dir#"$copies"/}"
  mkdir -p "$target"
  for file in "$point_dir"seed*; do
    [ -e "$target/$(basename "$file")" ] && continue
    cp "$file" "$target/"
    case "$file" in *.json) restored=$((restored + 1)) ;; esac
  done
done
echo "restored ${restored} record(s) into $runs"
