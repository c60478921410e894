# Packings: one netCDF file per condition, size and seed (src/engine).

# several MPI ranks for one packing: LAMMPS on MPICH's mpiexec (from the venv), or the
# launcher a profile names as the `mpi` resource (srun on SLURM), with `tasks` ranks

rule packing:
    """One jammed packing (the paper's protocol, src/engine): condition x N x seed."""
    output:
        packing_path("{condition}", "{n}", "{seed}"),
    params:
        engine=engine_settings,
        plugin=PLUGIN_DIGEST,  # the contact law's C++ sources: editing them reruns the packings
        checkpoint=f"{RESULTS}/checkpoints/{{condition}}/N{{n}}/seed{{seed}}",
    threads: config["mpi_ranks"]
    resources:
        tasks=config["mpi_ranks"],
        mpi="mpiexec",
        runtime=24 * 60,
        mem_mb=2000,
    log:
        f"{RESULTS}/logs/packing/{{condition}}/N{{n}}/seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/rules/packing/{{condition}}/N{{n}}/seed{{seed}}.tsv"
    conda:
        STUDY_ENV
    shell:
        "{resources.mpi} -n {resources.tasks} python -m engine.simulate --engine-json '{params.engine}' --n-particles {wildcards.n} "
        "--seed {wildcards.seed} --out {output} --checkpoint-dir {params.checkpoint} --expect-ranks {resources.tasks} "
        "> {log} 2>&1"
