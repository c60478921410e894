#!/usr/bin/env bash
# Run by Snakemake inside the new conda env (--sdm conda): install the project's code, its
# dependencies being already there.  Snakemake runs a copy of this file (in its conda
# prefix) from whatever folder it was started in (--directory, -s), so the Snakefile
# exports the project's folder as STUDY_PROJECT_DIR; without it (this file run by hand
# from envs/), the folder above this script, then the working directory.
set -euo pipefail
project="${STUDY_PROJECT_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
if [ ! -f "$project/pyproject.toml" ]; then
  project="$PWD"
fi
test -f "$project/pyproject.toml" || {
  echo "post-deploy: no pyproject.toml in STUDY_PROJECT_DIR, beside $0 or in $PWD: cannot install the project" >&2
  exit 1
}
python -m pip install --no-deps -e "$project"
