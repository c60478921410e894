#!/usr/bin/env bash
# Set up the environment if needed, then run the study with Snakemake (extra arguments
# go to Snakemake: --configfile config/ci.yaml, a target such as
# results/figures/fig8_force_chains.pdf, --config samples=16, --profile profiles/slurm, ...).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
bash scripts/setup_env.sh
export PATH="$PWD/.venv/bin:$PATH"
# profiles/default is Snakemake's workflow profile: it is used unless --workflow-profile says otherwise
exec snakemake "$@"
