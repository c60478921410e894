"""The study's file formats, one module each (writer and readers): ``packing`` (one jammed
packing, docs/packing-format.md), ``spectrum`` (its Hardy stress spectrum), ``netcdf``
(atomic writes and the CF attributes every netCDF file carries) and ``tables`` (CSV,
text, figures).  Above the engine's plain data (engine.state, engine.params) and below
the analysis; NumPy and xarray only, no LAMMPS."""
