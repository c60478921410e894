"""Simulation engine: the paper's frictional contact law as a LAMMPS plugin, the jamming
protocol, and the packing files it writes (Lemaitre et al., PRB 103, 054110, Sec. II)."""

__version__ = "0.1.0"
