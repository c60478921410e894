#!/usr/bin/env bash
# Set up the environment if needed, then run the study with Snakemake (extra arguments
# go to Snakemake: --configfile config/ci.yaml, a target such as
# results/figures/fig8_force_chains.pdf, --config samples=16, --profile profiles/slurm, ...).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
bash scripts/setup_env.sh
export PATH="$PWD/.venv/bin:$PATH"
# profiles/local (all cores, keep going, rerun incomplete jobs) unless a profile is named:
# a cluster profile (profiles/slurm) then applies alone, key by key
case " $* " in
  *" --profile "*|*" --profile="*) exec snakemake "$@" ;;
  *) exec snakemake --profile profiles/local "$@" ;;
esac
