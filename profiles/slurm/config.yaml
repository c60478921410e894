# SLURM cluster via snakemake-executor-plugin-slurm: one job per rule instance; figures
# and tables run on the submitting node (localrules).  Give the cluster's partition and
# account on the command line, e.g.
#     ./study.sh --configfile config/paper.yaml --profile profiles/slurm \
#         --default-resources slurm_partition=NAME slurm_account=NAME runtime=60 mem_mb=4000
# A packing's MPI ranks (the study's mpi_ranks) are SLURM tasks, launched with srun.
executor: slurm
jobs: 200
keep-going: true
rerun-incomplete: true
printshellcmds: true
latency-wait: 60
default-resources:
  runtime: 60
  mem_mb: 4000
set-threads:
  packing: 1          # one CPU per MPI task; the ranks are tasks, not threads
set-resources:
  packing:
    runtime: 1440
    mem_mb: 4000
    mpi: "srun"
