# Conda environment for `--sdm conda` (the README's set-up uses a virtual environment
# instead).  The engine's plugin is compiled against the lammps wheel, so LAMMPS comes
# from PyPI here too.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - cxx-compiler
  - pip
  - pip:
      - -e ..
