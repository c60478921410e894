# Packings: one netCDF file per condition, size and seed (src/engine).

# several MPI ranks for one packing: LAMMPS on MPICH's mpiexec (from the venv)
MPI_LAUNCH = f"mpiexec -n {config['mpi_ranks']} " if int(config["mpi_ranks"]) > 1 else ""

rule packing:
    """One jammed packing (the paper's protocol, src/engine): condition x N x seed."""
    output:
        "results/packings/{condition}/N{n}/seed{seed}.nc",
    params:
        engine=engine_settings,
        plugin=PLUGIN_DIGEST,  # the contact law's C++ sources: editing them reruns the packings
        checkpoint="results/checkpoints/{condition}/N{n}/seed{seed}",
        launch=MPI_LAUNCH,
    threads: config["mpi_ranks"]
    resources:
        mpi_ranks=config["mpi_ranks"],
        runtime=24 * 60,
        mem_mb=2000,
    log:
        "results/logs/packing/{condition}/N{n}/seed{seed}.log",
    benchmark:
        "results/benchmarks/rules/packing/{condition}/N{n}/seed{seed}.tsv"
    conda:
        STUDY_ENV
    shell:
        "{params.launch}python -m engine.simulate --engine-json '{params.engine}' --n-particles {wildcards.n} "
        "--seed {wildcards.seed} --out {output} --checkpoint-dir {params.checkpoint} > {log} 2>&1"
