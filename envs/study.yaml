# Conda environment for `--sdm conda` (the README's set-up uses a virtual environment
# instead).  Snakemake builds it from a copy of this file, so it cannot install the
# project by a relative path: it holds the project's dependencies (the same as
# pyproject.toml's, checked by tests/test_workflow.py, so that editing them changes this
# file and its hash), and its post-deploy script (study.post-deploy.sh, which Snakemake
# runs in the new env from the directory it was started in, the project's) installs the
# project's code into it.  The engine's plugin is compiled against the lammps wheel at first
# use, so LAMMPS comes from PyPI here too.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - cxx-compiler
  - pip
  - pip:
      - lammps[mpi]==2025.7.22.4.0
      - numpy>=1.26
      - scipy>=1.11
      - xarray>=2024.1
      - netCDF4>=1.6
      - matplotlib>=3.8
      - finufft>=2.2
      - pyyaml>=6
      - snakemake>=9
      - snakemake-executor-plugin-slurm>=1.0
