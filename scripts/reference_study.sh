#!/usr/bin/env bash
# The committed reference study (config/reference.yaml), run in the background across
# sessions; started again it resumes (finished packings stand, a packing in flight
# resumes from its checkpoint):
#     nohup scripts/reference_study.sh [STAGE] [snakemake arguments] > reference_study.log 2>&1 &
# STAGE (default: all):
#   all        every packing, ensemble, table and figure of the config, the N = 1024
#              ensembles first (a first result within the run)
#   N16000-1   frictional_A and frictionless at N = 16000, seeds alternating (A1, F1, A2, ...)
#   N16000-2   switch and frictional_B at N = 16000, seeds alternating
#   protocol-tests  the tests of the protocol's unstated choices (the conditions with an engine section of their own) at
#              N = 2048, two packings at a time on one rank each: seed 1 of every test first, then the
#              other seeds two tests at a time, the tests whose seed 1 took the fewest MD steps first
#   A finished packing of the N = 16000 and protocol-test stages stands: Snakemake is not
#   asked for it again, so --forcerun does not remake it (delete the file instead).
#   The N = 16000 stages make one packing at a time on both MPI ranks, so that each one is
#   finished (and committed) after ~30 min rather than two after ~1 h.
# The finished packing files are committed every 10 minutes (scripts/commit_reference.sh),
# so that a lost work tree loses only the packings in flight, and those only back to their
# last copy committed by scripts/in_flight_checkpoints.py save; when the whole study is
# complete, its ensembles, structure files, tables and figures are committed with them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
stage=all
case "${1:-}" in
  all|N16000-1|N16000-2|protocol-tests) stage=$1; shift ;;
  -*|"") ;;
  *) echo "reference_study.sh: unknown stage '$1' (all, N16000-1, N16000-2, protocol-tests)" >&2; exit 2 ;;
esac
# a session that ended mid-packing leaves Snakemake's lock behind; with no Snakemake running
# on this machine, it is stale, and every packing would otherwise fail at once
if ! pgrep -f "bin/snakemake|-m snakemake" > /dev/null; then
  ./study.sh --unlock --configfile config/reference.yaml > /dev/null
fi
# a packing in flight when an earlier session's work tree was lost comes back from its
# committed copy (scripts/in_flight_checkpoints.py save, at the end of a session)
python3 scripts/in_flight_checkpoints.py restore
scripts/commit_reference.sh 600 &
committer=$!
trap 'kill "$committer" 2>/dev/null || true' EXIT

# one packing at a time on 2 ranks, in the order given: CONDITION... at N = 16000, seeds 1-8
paper_scale_packings() {
  local seed condition
  local target
  for seed in 1 2 3 4 5 6 7 8; do
    for condition in "$@"; do
      target="results/reference/packings/${condition}/N16000/seed${seed}.nc"
      # a finished packing stands, whatever Snakemake's record of the parameters it was
      # started with (an edit of the plugin's sources since then would otherwise remake it)
      [ -e "$target" ] && continue
      # targets before --configfile: Snakemake's --configfile takes every argument after it
      ./study.sh "$target" --cores 2 \
        --config mpi_ranks=2 "${extra[@]}" --configfile config/reference.yaml \
        || echo "$(date -u +%FT%TZ) ${condition} seed ${seed} failed: see its log under results/reference/logs/packing"
    done
  done
  scripts/commit_reference.sh once
}

# the protocol tests of config/reference.yaml (N = 2048): seed 1 of every test first, then
# the other seeds, two packings at a time on one rank each, two tests per call, the tests
# whose seed 1 took the fewest MD steps first (so that the cheap tests' ensembles are whole
# early, and a call's last packing leaves a core idle only once per two tests)
protocol_test_packings() {
  bash scripts/setup_env.sh  # the YAML and netCDF readers below are the virtual environment's
  protocol_test_batches 0 0  # the seeds 1
  protocol_test_batches 1 ""  # the others, ordered by the costs of the seeds 1 just made
  scripts/commit_reference.sh once
}

# the protocol-test packings of the batches numbered $1 to $2 (open: to the last) that are
# not made yet, one Snakemake call per batch, the order read afresh from the packings there
protocol_test_batches() {
  local first=$1 last=$2
  # each packing's path at its test's largest N with the number of its batch (0: the seeds
  # 1); an assignment, so that a failure of the reader stops the script
  local list
  list=$(.venv/bin/python - <<'PY'
import sys
from pathlib import Path

import netCDF4
import yaml

tests = [c for c in yaml.safe_load(open("config/reference.yaml"))["conditions"] if c.get("engine")]
for c in tests:
    if not isinstance(c.get("samples"), int) or not c.get("sizes"):
        sys.exit(f"reference_study.sh: protocol test {c['name']} needs its own samples and sizes")


def packing(test: dict, seed: int) -> Path:
    return Path(f"results/reference/packings/{test['name']}/N{max(test['sizes'])}/seed{seed}.nc")


def seed1_steps(test: dict) -> float:
    """MD steps of the test's seed 1, its cost; unknown (not made yet) sorts last."""
    if not packing(test, 1).exists():
        return float("inf")
    with netCDF4.Dataset(packing(test, 1)) as f:
        return float(f.getncattr("md_steps"))


for test in tests:
    print(0, packing(test, 1))
for rank, test in enumerate(sorted(tests, key=seed1_steps)):
    for seed in range(2, test["samples"] + 1):
        print(1 + rank // 2, packing(test, seed))
PY
  )
  [ -n "$list" ] || { echo "reference_study.sh: no protocol test in config/reference.yaml" >&2; exit 2; }
  # one Snakemake call per batch (Snakemake does not keep the order of its targets within a
  # call): seed 1 of every test in a call of its own, so that each test's first packing can
  # be read before the rest are made
  local targets=() current="" number target
  while read -r number target; do
    [ "$number" -lt "$first" ] && continue
    [ -n "$last" ] && [ "$number" -gt "$last" ] && continue
    # a finished packing stands (as at N = 16000: an edit of the plugin's sources since
    # it was made would otherwise remake it)
    [ -e "$target" ] && continue
    if [ "$number" != "$current" ] && [ "${#targets[@]}" -gt 0 ]; then
      protocol_test_batch "${targets[@]}"
      targets=()
    fi
    current=$number
    targets+=("$target")
  done <<< "$list"
  if [ "${#targets[@]}" -gt 0 ]; then protocol_test_batch "${targets[@]}"; fi
}

protocol_test_batch() {
  # stdin from /dev/null: the caller's loop reads its list there, and mpiexec forwards stdin
  ./study.sh "$@" --cores 2 "${extra[@]}" --configfile config/reference.yaml < /dev/null \
    || echo "$(date -u +%FT%TZ) a protocol-test packing failed: see its log under results/reference/logs/packing"
}

extra=("$@")
case "$stage" in
  N16000-1) paper_scale_packings frictional_A frictionless; exit 0 ;;
  N16000-2) paper_scale_packings switch frictional_B; exit 0 ;;
  protocol-tests) protocol_test_packings; exit 0 ;;
esac
first=()
for condition in frictional_A frictional_B frictionless switch; do
  first+=("results/reference/ensembles/${condition}/N1024.nc")
done
./study.sh "${first[@]}" "$@" --configfile config/reference.yaml || true
./study.sh "$@" --configfile config/reference.yaml
# reached only when the whole study succeeded (set -e): every ensemble, table and figure is
# made from complete ensembles, so they are committed with the last packings
git add --ignore-removal -- ':(glob)results/reference/packings/*/N*/seed*.nc' results/reference/ensembles \
  results/reference/structure results/reference/summary results/reference/figures
git diff --cached --quiet -- results/reference \
  || git commit -q -m "Reference study: the last packings, with the ensembles, tables and figures" -- results/reference
