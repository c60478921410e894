"""Simulation engine: the paper's frictional contact law as a LAMMPS plugin and the jamming
protocol (Lemaitre et al., PRB 103, 054110, Sec. II); its command line (engine.simulate)
writes the packing files through formats.packing."""

__version__ = "0.1.0"
