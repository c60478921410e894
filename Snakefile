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
# for envs/study.post-deploy.sh (--sdm conda), which Snakemake runs from a copy: the project to install
os.environ.update(STUDY_PROJECT_DIR=workflow.basedir)

# The default study unless the command line names its own: a --configfile is a complete
# study (engine settings from config/engine.yaml, nothing inherited from config.yaml).
if not workflow.overwrite_configfiles:

    configfile: os.path.join(workflow.basedir, "config", "config.yaml")


# `--config sizes=[128,256]` gives the items as strings: read them as the integers they spell
for key in ("sizes", "samples"):
    if isinstance(config.get(key), list):
        config[key] = [int(n) if isinstance(n, str) and n.strip().isdecimal() else n for n in config[key]]
# the figure roles the config itself sets (before the schema fills the defaults): each must
# name a condition (rules/common.smk)
USER_FIGURE_ROLES = dict(config["figures"]) if isinstance(config.get("figures"), dict) else {}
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
    provenance,


if not MISSING_ROLES:

    localrules:
        claims,


rule all:
    """Every table and figure of the study (the default target)."""
    input:
        summary_path("packings.csv"),
        summary_path("exponents.csv"),
        [] if MISSING_ROLES else summary_path("claims.md"),
        summary_path("provenance.md"),
        [figure_path(figure, ext) for figure in FIGURE_INPUTS for ext in ("pdf", "png")],


# ./study.sh benchmarks (after `all`: it times the whole study); read only when a
# benchmark target is on the command line (its settings are parsed only then): the
# target `benchmarks` or a file of {results}/benchmarks/ other than the study's own rule
# timings ({results}/benchmarks/rules/)
if asks_for_a_benchmark(sys.argv[1:]):

    include: "rules/benchmarks.smk"
