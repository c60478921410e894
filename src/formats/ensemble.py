"""The ensemble file: correlation matrices, pressure variance, transforms and exponents of
the packings of one condition and size (docs/analysis-files.md), written by
``python -m analysis.ensemble``.  Variables are laid out by :data:`VARIABLES` and
:data:`COORDINATES`; the fits are global attributes (``nu``, ``nu_low``, ``nu_high``, ...)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .layout import check_layout, laid_out
from .netcdf import read_netcdf

STRESS2 = "(force/length)^2 length^2"  # C = A <sigma sigma*>: stress^2 x area
PRESSURE2 = "(force/length)^2"
_AB, _GRID, _SHELL, _RADIUS = ("a", "b"), ("kx", "ky"), ("shell",), ("radius",)

VARIABLES = {
    "C_cartesian": (_AB + _GRID, STRESS2, "Cartesian stress autocorrelation, Eq. (fourcarcor)"),
    "C_radial": (_AB + _GRID, STRESS2, "radial stress autocorrelation, Eq. (fourier:radial:corr)"),
    "shell_k": (_SHELL, "1/length", "mean |k| of the shell"),
    "shell_modes": (_SHELL, "1", "wavevectors in the shell"),
    "C_cartesian_shell": (_AB + _SHELL, STRESS2, "shell average of C_cartesian"),
    "C_cartesian_shell_error": (_AB + _SHELL, STRESS2, "standard error over samples"),
    "C_radial_shell": (_AB + _SHELL, STRESS2, "shell average of C_radial"),
    "C_radial_shell_error": (_AB + _SHELL, STRESS2, "standard error over samples"),
    "C_pressure_block_shell": (_SHELL, STRESS2, "mean of radial 11, 12, 21, 22"),
    "C_pressure_block_per_sample": (("sample",) + _SHELL, STRESS2, "each sample's term of C_pressure_block_shell "
                                    "(its mean over samples): for bootstraps and seed-paired contrasts"),
    "C11_radial_per_sample": (("sample",) + _SHELL, STRESS2, "each sample's term of C_radial_shell's 11 entry: for "
                              "seed-paired contrasts of nu where residual forces part C_ring_11 from the block"),
    "V_P": (_RADIUS, PRESSURE2, "pressure variance on circles, Eq. (eqvar)"),
    "V_P_error": (_RADIUS, PRESSURE2, "bootstrap standard deviation of V_P"),
    "V_P_fluctuation": (_RADIUS, PRESSURE2, "V_P without the spread of the samples' mean pressures (the k = 0 term)"),
    "V_P_truncation": (_RADIUS, "1", "outer-shell share of the k-sum (truncation bound)"),
    "C11_longitudinal_shell": (_SHELL, STRESS2, "C_ring_11 minus the pressure block: the longitudinal part that "
                               "residual forces add (analysis.diagnostics)"),
    "C11_longitudinal_shell_error": (_SHELL, STRESS2, "standard error over samples"),
    "C11_residual_force_shell": (_SHELL, STRESS2, "A <|(k/|k|).f|^2> / (4 k^2) from the net contact forces f(k) of "
                                 "Eq. (div): the square term of C11_longitudinal_shell"),
    "C11_residual_force_shell_error": (_SHELL, STRESS2, "standard error over samples"),
    "C11_minus_C12_shell": (_SHELL, STRESS2, "C_ring_11 - C_ring_12, zero under balance (Eq. mech)"),
    "C11_minus_C12_shell_error": (_SHELL, STRESS2, "standard error over samples"),
    "pressure_transform": (("m", "r"), PRESSURE2, "Eq. (transforms) of C_ring_11"),
    "torque_transform": (("m", "r"), PRESSURE2, "Eq. (transforms) of C_ring_44"),
}
COORDINATES = {
    "a": (("a",), None, "first stress component (row)"),
    "b": (("b",), None, "second stress component (column)"),
    "kx": (("kx",), "1/length", "2 pi n_x / <L>"),
    "ky": (("ky",), "1/length", "2 pi n_y / <L>"),
    "shell": (("shell",), "1", "round(|n|)"),
    "radius": (("radius",), "length", "circle radius R"),
    "m": (("m",), "1", "Bessel order of the transform"),
    "r": (("r",), "length", "distance"),
    "sample_seed": (("sample",), None, "seed of the sample's packing (-1: unknown)"),
}


def ensemble_file_dataset(values: dict[str, np.ndarray], coordinates: dict[str, np.ndarray],
                          attrs: dict) -> xr.Dataset:
    """The ensemble file's dataset from its arrays by name (the layout's, no more, no less)."""
    return laid_out("ensemble", VARIABLES, COORDINATES, values, coordinates, attrs)


def read_ensemble(path: Path) -> xr.Dataset:
    """An ensemble file, loaded (file closed); refused if it lacks a variable of the layout."""
    return check_layout("ensemble", path, read_netcdf(path), VARIABLES)
