"""The study's file formats, one module each (writer and readers): ``packing`` (one jammed
packing, docs/packing-format.md), ``spectrum`` (its Hardy stress spectrum), ``netcdf``
(atomic writes and the CF attributes every netCDF file carries) and ``tables`` (CSV,
text, figures).  Above the engine's plain data (engine.state, engine.params and what they
use) and below the analysis, never LAMMPS (tests/test_layering.py).  The ensemble and
structure files are written by the analysis steps that compute them (analysis.ensemble,
analysis.structure; layouts in docs/analysis-files.md), through ``netcdf``."""
