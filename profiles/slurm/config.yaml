# SLURM cluster via snakemake-executor-plugin-slurm: one job per rule instance.
# Adjust slurm_partition / slurm_account to the cluster; MPI ranks of a packing come
# from the study config (mpi_ranks) and are requested as tasks.
executor: slurm
jobs: 200
keep-going: true
rerun-incomplete: true
printshellcmds: true
latency-wait: 60
default-resources:
  slurm_partition: "compute"
  runtime: 60
  mem_mb: 4000
set-resources:
  packing:
    runtime: 1440
    mem_mb: 4000
    tasks: 1
