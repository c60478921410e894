#!/usr/bin/env bash
# Run by Snakemake inside the new conda env (--sdm conda): install the project's code, its
# dependencies being already there.  Snakemake runs this file from where it lies
# (envs/ of the workflow) in whatever folder it was started from (--directory, -s), so
# the project is found beside this script; only a copied script (a workflow read from a
# remote source) falls back to the working directory.
set -euo pipefail
project="$(cd "$(dirname "$0")/.." && pwd)"
if [ ! -f "$project/pyproject.toml" ]; then
  project="$PWD"
fi
test -f "$project/pyproject.toml" || {
  echo "post-deploy: no pyproject.toml beside $0 or in $PWD: cannot install the project" >&2
  exit 1
}
python -m pip install --no-deps -e "$project"
