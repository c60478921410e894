# The stress-correlation study (Lemaitre et al., PRB 103, 054110) as a Snakemake workflow.
#
# packing (condition x N x seed) -> spectrum -> ensemble (condition x N) -> tables
# -> figures -> report.  Run through ./study.sh (see README); the default config is
# config/config.yaml, `--configfile config/ci.yaml` a tiny one, config/paper.yaml the
# paper's scale (for a cluster: --profile profiles/slurm).

from snakemake.utils import min_version, validate

min_version("9.0")

import os
import sys

# Jobs call a bare `python` (with --sdm conda, the env's); without conda it is the
# interpreter running Snakemake, so `.venv/bin/snakemake` works without ./study.sh too.
envvars:
    "PATH",


os.environ["PATH"] = os.pathsep.join([os.path.dirname(sys.executable), os.environ.get("PATH", "")])

# The default study unless the command line names its own: a --configfile is a complete
# study (engine settings from config/engine.yaml, nothing inherited from config.yaml).
if not workflow.overwrite_configfiles:

    configfile: os.path.join(workflow.basedir, "config", "config.yaml")


validate(config, os.path.join(workflow.basedir, "config", "schema.yaml"))

include: "rules/common.smk"
include: "rules/simulate.smk"
include: "rules/analyse.smk"
include: "rules/summary.smk"
include: "rules/figures.smk"


localrules:
    all,
    figure,
    packings_table,
    exponents_table,
    claims,
    provenance,


rule all:
    """Every table and figure of the study (the default target)."""
    input:
        f"{RESULTS}/summary/packings.csv",
        f"{RESULTS}/summary/exponents.csv",
        [] if MISSING_ROLES else f"{RESULTS}/summary/claims.md",
        f"{RESULTS}/summary/provenance.md",
        expand(f"{RESULTS}/figures/{{figure}}.{{ext}}", figure=FIGURE_INPUTS, ext=("pdf", "png")),


# ./study.sh benchmarks (after `all`: it times the whole study); read only when a
# benchmark target is on the command line (its settings are parsed only then)
if any("benchmark" in argument for argument in sys.argv[1:]):

    include: "rules/benchmarks.smk"
