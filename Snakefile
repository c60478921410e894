# The stress-correlation study (Lemaitre et al., PRB 103, 054110) as a Snakemake workflow.
#
# packing (condition x N x seed) -> spectrum -> ensemble (condition x N) -> tables
# -> figures -> report.  Run through ./study.sh (see README); the default config is
# config/config.yaml, `--configfile config/ci.yaml` a tiny one, config/paper.yaml the
# paper's scale (for a cluster: --profile profiles/slurm).

from snakemake.utils import min_version, validate

min_version("9.0")

import os

configfile: os.path.join(workflow.basedir, "config", "config.yaml")

validate(config, os.path.join(workflow.basedir, "config", "schema.yaml"))

include: "rules/common.smk"
include: "rules/simulate.smk"
include: "rules/analyse.smk"
include: "rules/summary.smk"
include: "rules/figures.smk"


rule all:
    input:
        "results/summary/packings.csv",
        "results/summary/exponents.csv",
        "results/summary/claims.md",
        "results/summary/provenance.md",
        expand("results/figures/{figure}.{ext}", figure=FIGURES, ext=("pdf", "png")),


include: "rules/benchmarks.smk"  # ./study.sh benchmarks (after `all`: it times the whole study)
