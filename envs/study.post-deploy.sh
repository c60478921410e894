#!/usr/bin/env bash
# Run by Snakemake inside the new conda env (--sdm conda), from the directory the workflow
# was started in: install the project's code, its dependencies being already there.
set -euo pipefail
test -f pyproject.toml || { echo "post-deploy: run Snakemake from the project's folder" >&2; exit 1; }
python -m pip install --no-deps -e .
