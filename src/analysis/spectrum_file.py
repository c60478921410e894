"""Per-sample spectrum files: Hardy stress spectrum and balance checks of one packing.

    python -m analysis.spectrum_file PACKING.nc OUT.nc --n-max 64 --tolerance 1e-12 [--method nufft|direct]

The file's layout is ``formats.spectrum``'s (the spectrum with its balance residuals,
see :mod:`analysis.balance`, and the packing's condition).
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import time
from pathlib import Path

import numpy as np
import xarray as xr

from formats.netcdf import write_atomically
from formats.packing import read_packing
from formats.spectrum import Spectrum, read_spectrum_file, spectrum_dataset

from .balance import balance_residuals, stress_divergence
from .cli import refuse, run_and_report, writable_output
from .network import network_from_dataset
from .spectrum import hardy_spectrum_direct, hardy_spectrum_nufft, net_force_spectrum


def checked_spectrum_dataset(spectrum: Spectrum, method: str, tolerance: float, packing_attrs: dict,
                             n_particles: int, net_force: np.ndarray | None = None) -> xr.Dataset:
    """The spectrum file of ``spectrum`` with its balance checks (analysis.balance) and the
    right-hand side of Eq. (div): ``net_force`` from the packing's contact forces, or, for a
    spectrum given without them, the divergence of the stress (the same by Eq. div)."""
    residuals = balance_residuals(spectrum)
    source = "contact forces: (1/A) sum_i F_i e^{-ik.r_i}"
    if net_force is None:
        net_force, source = stress_divergence(spectrum), "stress divergence: i k_b sigma_ab(k)"
    return spectrum_dataset(spectrum, method, tolerance, packing_attrs, n_particles,
                            {"divergence_residual": residuals.divergence, "radial_12_residual": residuals.radial_12,
                             "radial_34_residual": residuals.radial_34}, net_force, source)


def file_sha256(path: Path) -> str:
    """SHA-256 of a file's bytes (hex): what a spectrum records of the packing it came from."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def stale_spectra(spectra: list[Path], packings: list[Path]) -> list[str]:
    """Spectrum files not computed from the packing file beside them (same order), each
    naming both: a packing removed or made again since leaves its old spectrum behind, and
    Snakemake does not remake a missing intermediate file whose consumers exist."""
    problems = []
    for spectrum, packing in zip(spectra, packings, strict=True):
        if not Path(packing).exists():
            problems.append(f"{spectrum}: its packing {packing} does not exist")
            continue
        recorded = read_spectrum_file(spectrum).attrs.get("source_packing_sha256")
        if recorded != file_sha256(packing):
            problems.append(f"{spectrum}: computed from another version of {packing} (sha256 differs)")
    return problems


def make_spectrum_file(packing: Path, out: Path, n_max: int, tolerance: float, method: str = "nufft") -> xr.Dataset:
    """Compute the Hardy spectrum of ``packing`` up to shell ``n_max`` (NUFFT at relative
    ``tolerance``, or the direct sum), check its balance identities and write ``out``."""
    ds = read_packing(packing)
    network = network_from_dataset(ds)
    if method == "nufft":
        spectrum = hardy_spectrum_nufft(network, n_max, tolerance)
        net_force = net_force_spectrum(network, n_max, tolerance)
    elif method == "direct":
        spectrum = hardy_spectrum_direct(network, n_max)
        net_force = net_force_spectrum(network, n_max)
        tolerance = 0.0
    else:
        raise ValueError(f"unknown method {method!r} (expected 'nufft' or 'direct')")
    result = checked_spectrum_dataset(spectrum, method, tolerance, dict(ds.attrs), network.n_particles, net_force)
    result.attrs["source_packing"] = str(packing)
    result.attrs["source_packing_sha256"] = file_sha256(packing)
    write_atomically(result, out)
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("packing", type=Path)
    parser.add_argument("out", type=Path)
    parser.add_argument("--n-max", type=int, required=True)
    parser.add_argument("--tolerance", type=float, required=True,
                        help="NUFFT relative tolerance (config analysis.tolerance; unused with --method direct)")
    parser.add_argument("--method", choices=("nufft", "direct"), default="nufft")
    args = parser.parse_args(argv)
    if args.n_max < 1:
        parser.error(f"--n-max {args.n_max}: must be at least 1")
    if not 0 < args.tolerance < 1:
        parser.error(f"--tolerance {args.tolerance}: must lie in (0, 1)")
    if not args.packing.is_file():
        parser.error(f"packing {args.packing}: no such file")
    refuse(parser, writable_output("out", args.out))  # before the spectrum is computed

    def step() -> str:
        start = time.perf_counter()
        ds = make_spectrum_file(args.packing, args.out, args.n_max, args.tolerance, args.method)
        return (f"n_max = {args.n_max}, divergence residual {ds.attrs['divergence_residual']:.2g}, radial residuals "
                f"{ds.attrs['radial_12_residual']:.2g} {ds.attrs['radial_34_residual']:.2g}, "
                f"{time.perf_counter() - start:.2f} s")

    return run_and_report(args.out, step)


if __name__ == "__main__":
    sys.exit(main())
