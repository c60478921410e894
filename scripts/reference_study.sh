#!/usr/bin/env bash
# The committed reference study (config/reference.yaml), run in the background across
# sessions; started again it resumes (finished packings stand, a packing in flight
# resumes from its checkpoint):
#     nohup scripts/reference_study.sh [snakemake arguments, e.g. --cores 1 --nolock] \
#         > reference_study.log 2>&1 &
# The N = 1024 ensembles first (a first result within the run), then everything; the
# finished packing files are committed every 10 minutes (scripts/commit_reference.sh), so
# that a lost work tree loses only the packings in flight; when the study is complete, its
# ensembles, structure files, tables and figures are committed with them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/commit_reference.sh 600 &
committer=$!
trap 'kill "$committer" 2>/dev/null || true' EXIT
first=()
for condition in frictional_A frictional_B frictionless switch; do
  first+=("results/reference/ensembles/${condition}/N1024.nc")
done
# targets before --configfile: Snakemake's --configfile takes every argument after it
./study.sh "${first[@]}" "$@" --configfile config/reference.yaml || true
./study.sh "$@" --configfile config/reference.yaml
# reached only when the whole study succeeded (set -e): every ensemble, table and figure is
# made from complete ensembles, so they are committed with the last packings
git add -- ':(glob)results/reference/packings/*/N*/seed*.nc' results/reference/ensembles \
  results/reference/structure results/reference/summary results/reference/figures
git diff --cached --quiet -- results/reference \
  || git commit -q -m "Reference study: the last packings, with the ensembles, tables and figures" -- results/reference
