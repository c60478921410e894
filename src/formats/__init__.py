"""The study's file formats, one module each, with its writer (or the layout its writer
fills) and its reader: ``packing`` (one jammed packing, docs/packing-format.md),
``spectrum`` (its Hardy stress spectrum), ``ensemble`` and ``structure`` (one condition
and size; docs/analysis-files.md), ``tables`` (CSV, text, figures), ``netcdf`` (reading,
atomic writes and the CF attributes of every netCDF file) and ``layout`` (a format's table
of variables, and the checks that a file holds it).  Above the engine's plain data
(engine.state, engine.params and what they use) and below the analysis, never LAMMPS
(tests/test_layering.py)."""
