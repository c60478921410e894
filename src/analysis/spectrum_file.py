"""Per-sample spectrum files: Hardy stress spectrum and balance checks of one packing.

    python -m analysis.spectrum_file PACKING.nc OUT.nc --n-max 64 [--tolerance 1e-12] [--method nufft]

Layout (netCDF4): ``sigma_k_real(component, kx, ky)`` and ``sigma_k_imag(component, kx, ky)``,
``component`` = sigma1..sigma4 (Eq. stress), coordinates ``kx``, ``ky`` = 2 pi n / L for
n in [-n_max, n_max] [radians per length]; normalised as Eq. (hardy), so that the
k = 0 value is the mean stress and sigma1(k=0) the virial pressure.  Attributes: the
balance residuals (``divergence_residual``, ``radial_12_residual``, ``radial_34_residual``,
see :mod:`analysis.balance`), ``method`` and ``tolerance`` of the evaluation, the box,
and the packing's condition (mu, model, protocol, seed, n_particles, pressure,
packing_fraction), copied so that later stages need not reopen the packing.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import time
from pathlib import Path

import numpy as np
import xarray as xr

from engine.atomic import netcdf_global_attributes
from engine.packing_io import write_atomically

from .balance import balance_residuals
from .cli import run_reporting_bad_input
from .network import network_from_dataset
from .spectrum import COMPONENTS, Spectrum, hardy_spectrum_direct, hardy_spectrum_nufft

CONDITION_ATTRIBUTES = ("mu", "model", "protocol", "seed", "pressure", "packing_fraction", "target_pressure",
                        "max_force_residual", "max_torque_residual")


def spectrum_dataset(spectrum: Spectrum, method: str, tolerance: float, packing_attrs: dict, n_particles: int) -> xr.Dataset:
    residuals = balance_residuals(spectrum)
    dims = ("component", "kx", "ky")
    unit = "force/length"  # 2D stress
    ds = xr.Dataset(
        {
            "sigma_k_real": (dims, spectrum.values.real,
                             {"units": unit, "long_name": "real part of Hardy stress spectrum, Eq. (hardy)"}),
            "sigma_k_imag": (dims, spectrum.values.imag,
                             {"units": unit, "long_name": "imaginary part of Hardy stress spectrum, Eq. (hardy)"}),
        },
        coords={
            "component": ("component", list(COMPONENTS),
                          {"long_name": "spherical stress component, Eq. (stress): pressure, two shears, torque"}),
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
            "divergence_residual": residuals.divergence,
            "radial_12_residual": residuals.radial_12,
            "radial_34_residual": residuals.radial_34,
        },
    )
    for name in CONDITION_ATTRIBUTES:
        if name in packing_attrs:
            ds.attrs[name] = packing_attrs[name]
    return ds


def complex_values(ds: xr.Dataset) -> np.ndarray:
    """sigma_a(k) as a complex (4, M, M) array from a spectrum dataset."""
    return ds["sigma_k_real"].values + 1j * ds["sigma_k_imag"].values


def read_spectrum(ds: xr.Dataset) -> Spectrum:
    """The :class:`Spectrum` a spectrum file holds."""
    return Spectrum(values=complex_values(ds), k=ds["kx"].values, box_length=float(ds.attrs["box_length"]))


def make_spectrum_file(packing: Path, out: Path, n_max: int, tolerance: float = 1e-12, method: str = "nufft") -> xr.Dataset:
    with xr.open_dataset(packing, engine="netcdf4") as raw:
        ds = raw.load()
    network = network_from_dataset(ds)
    if method == "nufft":
        spectrum = hardy_spectrum_nufft(network, n_max, tolerance)
    elif method == "direct":
        spectrum = hardy_spectrum_direct(network, n_max)
        tolerance = 0.0
    else:
        raise ValueError(f"unknown method {method!r} (expected 'nufft' or 'direct')")
    result = spectrum_dataset(spectrum, method, tolerance, dict(ds.attrs), network.n_particles)
    result.attrs["source_packing"] = str(packing)
    result.attrs["source_packing_sha256"] = hashlib.sha256(Path(packing).read_bytes()).hexdigest()
    write_atomically(result, out)
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("packing", type=Path)
    parser.add_argument("out", type=Path)
    parser.add_argument("--n-max", type=int, required=True)
    parser.add_argument("--tolerance", type=float, default=1e-12)
    parser.add_argument("--method", choices=("nufft", "direct"), default="nufft")
    args = parser.parse_args(argv)
    if args.n_max < 1:
        parser.error(f"--n-max {args.n_max}: must be at least 1")
    if not 0 < args.tolerance < 1:
        parser.error(f"--tolerance {args.tolerance}: must lie in (0, 1)")

    def step() -> None:
        start = time.perf_counter()
        ds = make_spectrum_file(args.packing, args.out, args.n_max, args.tolerance, args.method)
        print(f"wrote {args.out}: n_max = {args.n_max}, divergence residual {ds.attrs['divergence_residual']:.2g}, "
              f"radial residuals {ds.attrs['radial_12_residual']:.2g} {ds.attrs['radial_34_residual']:.2g}, "
              f"{time.perf_counter() - start:.2f} s")

    return run_reporting_bad_input(step)


if __name__ == "__main__":
    sys.exit(main())
