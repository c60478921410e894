"""Stress analysis of jammed packings (Lemaitre et al., PRB 103, 054110, Secs. III-IV):
Hardy stress spectra, balance checks, correlation matrices, fields, fluctuations, fits."""
