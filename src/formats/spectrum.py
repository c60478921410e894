"""The spectrum file: the Hardy stress spectrum of one packing (writer and readers).

Layout (netCDF4): ``sigma_k_real(component, kx, ky)`` and ``sigma_k_imag(component, kx, ky)``,
``component`` = sigma1..sigma4 (Eq. stress), coordinates ``kx``, ``ky`` = 2 pi n / L for
n in [-n_max, n_max] [radians per length]; normalised as Eq. (hardy), so that the
k = 0 value is the mean stress and sigma1(k=0) the virial pressure.
``net_force_k_real(axis, kx, ky)``, ``net_force_k_imag``, ``axis`` = x, y: the right-hand
side of Eq. (div), (1/A) sum_i F_i e^{-ik.r_i} of the grains' net contact forces (attribute
``net_force_source`` says whether from the contact forces or, for a spectrum given without
them, as the divergence of the stress).  Attributes: the
balance residuals (``divergence_residual``, ``radial_12_residual``, ``radial_34_residual``,
see :mod:`analysis.balance`), ``method`` and ``tolerance`` of the evaluation, the box,
and the packing's condition (mu, model, protocol, seed, n_particles, pressure,
packing_fraction, target_pressure, max_force_residual, max_torque_residual), copied so
that later stages need not reopen the packing.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from .layout import check_layout
from .netcdf import netcdf_global_attributes, read_netcdf

COMPONENTS = ("sigma1", "sigma2", "sigma3", "sigma4")
CONDITION_ATTRIBUTES = ("mu", "model", "protocol", "seed", "pressure", "packing_fraction", "target_pressure",
                        "max_force_residual", "max_torque_residual")
RESIDUALS = ("divergence_residual", "radial_12_residual", "radial_34_residual")


@dataclass(frozen=True)
class Spectrum:
    """sigma_a(k) on the grid n_x, n_y in [-n_max, n_max]; ``values[a, ix, iy]``."""

    values: np.ndarray  # (4, M, M) complex, M = 2 n_max + 1
    k: np.ndarray  # (M,) wavenumbers 2 pi n / L [1/length]
    box_length: float

    @property
    def n_max(self) -> int:
        return (len(self.k) - 1) // 2


def spectrum_dataset(spectrum: Spectrum, method: str, tolerance: float, packing_attrs: dict, n_particles: int,
                     residuals: dict[str, float], net_force: np.ndarray, net_force_source: str) -> xr.Dataset:
    """The spectrum file of ``spectrum``; ``residuals``: its balance checks
    (divergence_residual, radial_12_residual, radial_34_residual: analysis.balance);
    ``net_force``: the (2, M, M) right-hand side of Eq. (div), and where it came from."""
    dims = ("component", "kx", "ky")
    unit = "force/length"  # 2D stress
    force_dims, force_unit = ("axis", "kx", "ky"), "force/length^2"
    ds = xr.Dataset(
        {
            "sigma_k_real": (dims, spectrum.values.real,
                             {"units": unit, "long_name": "real part of Hardy stress spectrum, Eq. (hardy)"}),
            "sigma_k_imag": (dims, spectrum.values.imag,
                             {"units": unit, "long_name": "imaginary part of Hardy stress spectrum, Eq. (hardy)"}),
            "net_force_k_real": (force_dims, net_force.real,
                                 {"units": force_unit, "long_name": "real part of (1/A) sum_i F_i e^{-ik.r_i}, Eq. (div)"}),
            "net_force_k_imag": (force_dims, net_force.imag,
                                 {"units": force_unit, "long_name": "imaginary part of (1/A) sum_i F_i e^{-ik.r_i}, "
                                                                    "Eq. (div)"}),
        },
        coords={
            "component": ("component", list(COMPONENTS),
                          {"long_name": "spherical stress component, Eq. (stress): pressure, two shears, torque"}),
            "axis": ("axis", ["x", "y"], {"long_name": "Cartesian component of the net force"}),
            "kx": ("kx", spectrum.k, {"units": "1/length", "long_name": "wavevector x component 2 pi n_x / L"}),
            "ky": ("ky", spectrum.k, {"units": "1/length", "long_name": "wavevector y component 2 pi n_y / L"}),
        },
        attrs={
            **netcdf_global_attributes("Hardy stress spectrum of one packing (Lemaitre et al., PRB 103, 054110)",
                                       "python -m analysis.spectrum_file", f"spectrum ({method}) of a packing file"),
            "method": method,
            "tolerance": float(tolerance),
            "n_max": int(spectrum.n_max),
            "box_length": float(spectrum.box_length),
            "n_particles": int(n_particles),
            "net_force_source": net_force_source,
            **{name: float(residuals[name]) for name in RESIDUALS},
        },
    )
    for name in CONDITION_ATTRIBUTES:
        if name in packing_attrs:
            ds.attrs[name] = packing_attrs[name]
    return ds


def complex_values(ds: xr.Dataset) -> np.ndarray:
    """sigma_a(k) as a complex (4, M, M) array from a spectrum dataset."""
    return ds["sigma_k_real"].values + 1j * ds["sigma_k_imag"].values


def net_force_values(ds: xr.Dataset) -> np.ndarray:
    """f_a(k), the right-hand side of Eq. (div), as a complex (2, M, M) array."""
    return ds["net_force_k_real"].values + 1j * ds["net_force_k_imag"].values


def read_spectrum(ds: xr.Dataset) -> Spectrum:
    """The :class:`Spectrum` a spectrum file holds."""
    return Spectrum(values=complex_values(ds), k=ds["kx"].values, box_length=float(ds.attrs["box_length"]))



REQUIRED = {name: None for name in ("sigma_k_real", "sigma_k_imag", "net_force_k_real", "net_force_k_imag", "kx", "ky")}


def read_spectrum_file(path: Path) -> xr.Dataset:
    """A spectrum file, loaded (file closed); refused if it lacks the spectrum's variables."""
    return check_layout("spectrum", path, read_netcdf(path), REQUIRED)
