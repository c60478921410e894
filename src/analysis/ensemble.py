"""Per-condition ensemble dataset: correlation matrices, V_P(R), exponents, transforms.

    python -m analysis.ensemble SPECTRUM.nc [SPECTRUM.nc ...] --out ENSEMBLE.nc \\
        (--nu-shells LO HI | --nu-window K_LO K_HI) \\
        (--eta-window-fraction F_LO F_HI | --eta-window R_LO R_HI) [--torque-window K_LO K_HI] \\
        (--radii R1 R2 ... | --n-radii N) --confidence C --resamples B [--packings P1.nc P2.nc ...]

(the workflow passes config/schema.yaml's analysis values: radii, confidence, resamples,
and the packing of each spectrum, in the same order: a spectrum not computed from the
packing file there now, a stale one, is refused before anything is written)

Windows relative to the cell (shells, fractions of L; ``analysis.windows``) are what the
workflow passes; absolute ones (1/length, length) are for use by hand.

All spectra of an ensemble share n_max.  Their cells differ slightly (the packing
fraction at the target pressure varies between samples); matrices are averaged on the
integer grid n and reported at k = 2 pi n / <L>, each sample weighted by its own area
(``box_length_spread`` records the largest relative deviation of L from <L>).

Layout (netCDF4, ``formats.ensemble``; every variable has ``units`` and ``long_name``):

* ``C_cartesian(a, b, kx, ky)``, ``C_radial(a, b, kx, ky)``: Eq. (fourcarcor) and
  Eq. (fourier:radial:corr), normalised as in :mod:`analysis.correlations`;
  ``a``, ``b`` = sigma1..sigma4.
* ``shell_k(shell)``, ``shell_modes(shell)``; ``C_cartesian_shell``, ``C_radial_shell``
  ``(a, b, shell)`` and their ``*_error`` (standard errors over samples);
  ``C_pressure_block_shell(shell)``: mean of the 11, 12, 21, 22 radial entries.
* ``V_P(radius)``, ``V_P_error(radius)`` (bootstrap standard deviation),
  ``V_P_truncation(radius)``: Eq. (eqvar).
* ``pressure_transform(m, r)``, ``torque_transform(m, r)``: Eq. (transforms) of the
  shell-averaged C_ring_11 and C_ring_44, m = 0, 2, 4.
* ``V_P_fluctuation(radius)``: V_P without its k = 0 term, the spread of the samples'
  mean pressures (set by the protocol's target window, not by correlations).
* diagnostics of an apparent anomaly (:mod:`analysis.diagnostics`), per shell with their
  standard errors over samples: ``C11_longitudinal_shell`` (C_ring_11 minus the pressure
  block: what residual forces add to C_ring_11), ``C11_residual_force_shell`` (its square
  term A<|k^.f|^2>/(4k^2), from the net contact forces of Eq. div), ``C11_minus_C12_shell``
  (Eq. mech's C_ring_11 = C_ring_12, a balance check); attributes ``balance_max_z`` and
  ``balance_max_relative`` (the largest |C11 - C12| over its error and over C11, in the nu
  window), ``pressure_mean``, ``pressure_spread``
  (relative standard deviation of the samples' mean pressures) and
  ``pressure_spread_for_eta_1`` (the spread that would make ``eta`` 1 on the eta window),
  ``net_force_source`` (the spectra's: from contact forces, or the stress's own divergence).
* attributes: ``nu``, ``nu_low``, ``nu_high`` (from C_ring_11), ``nu_block*`` (from the
  pressure block), ``eta*`` (log slope of V_P: the paper's estimator, biased on a finite
  grid), ``nu_variance*`` (nu_V: V_P_fluctuation fitted by the V_P that C_ring_11 ~ k^-nu
  gives on this grid, :class:`analysis.variance.GridVarianceModel`), ``eta_grid*`` (2 -
  nu_V), ``nu_plus_eta_grid*`` (nu + eta_grid, joint bootstrap; 2 if the paper's relation
  holds), ``mean_pressure_variance``, ``torque_alpha*`` (C_ring_44 ~ k^alpha; > 0 is
  hyperuniform), ``nu_plus_eta`` (the paper's relation nu = 2 - eta predicts 2), the fit
  windows, ``confidence``, ``n_samples``, ``box_length``, ``box_length_spread``, and the
  condition (mu, model, protocol, n_particles).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from formats.ensemble import ensemble_file_dataset
from formats.netcdf import netcdf_global_attributes, write_atomically
from formats.spectrum import COMPONENTS, complex_values, net_force_values, read_spectrum_file

from .cli import increasing_range, refuse, run_and_report, writable_output
from .correlations import CorrelationMatrices, block_average, correlation_matrices, shell_power
from .diagnostics import longitudinal_amplitude, pressure_spread_for_eta
from .fits import (
    Exponent,
    bootstrap_exponent,
    expanded_tail,
    grid_model_exponent,
    interval_mc_errors,
    log_slope,
    percentile_interval,
)
from .spectrum_file import stale_spectra
from .transforms import transform_tabulated
from .variance import GridVarianceModel, combine, pressure_variance
from .windows import radius_window, shell_window, variance_radii

FEW_SAMPLES = 5  # below this a percentile bootstrap over samples says little
MIN_RESAMPLES = 10  # config/schema.yaml analysis.resamples minimum
MIN_RADII_EVALUATED = 4  # config/schema.yaml analysis.radii minimum


def _exponent_attrs(prefix: str, fit: Exponent) -> dict:
    return {prefix: fit.value, f"{prefix}_low": fit.low, f"{prefix}_high": fit.high,
            f"{prefix}_low_mc": fit.low_mc, f"{prefix}_high_mc": fit.high_mc,
            f"{prefix}_window": list(fit.window), f"{prefix}_points": fit.n_points}


def _nu_plus_eta_grid(shell_k, per_shell_11, nu_window, radii, vp_rows, eta_window, grid_fit, confidence,
                      resamples, seed: int = 1) -> dict:
    """nu + eta_grid = 2 + nu - nu_V with an interval from a joint bootstrap (the same
    resampled samples for both exponents, so that their correlation is kept)."""
    in_k = (shell_k >= nu_window[0]) & (shell_k <= nu_window[1])
    in_r = (radii >= eta_window[0]) & (radii <= eta_window[1])

    def both(rows_k, rows_r):
        return 2.0 - log_slope(shell_k[in_k], rows_k.mean(axis=0)[in_k]) - grid_fit(in_r, rows_r[:, :-1].mean(axis=0)[in_r])

    rng = np.random.default_rng(seed)
    s = len(vp_rows)
    draws = []
    for _ in range(resamples):
        pick = rng.integers(0, s, s)
        draws.append(both(per_shell_11[pick], vp_rows[pick]))
    low, high = percentile_interval(draws, confidence, s) or (np.nan, np.nan)
    low_mc, high_mc = interval_mc_errors(draws, confidence, s)
    return {"nu_plus_eta_grid": both(per_shell_11, vp_rows), "nu_plus_eta_grid_low": low,
            "nu_plus_eta_grid_high": high, "nu_plus_eta_grid_low_mc": low_mc, "nu_plus_eta_grid_high_mc": high_mc}


def _diagnostics(spectra: list[xr.Dataset], c: CorrelationMatrices, lengths: np.ndarray,
                 per_shell: np.ndarray) -> dict[str, np.ndarray]:
    """Each sample's term (S, n_shell) of the shell diagnostics of residual forces
    (analysis.diagnostics): C_ring_11 minus the pressure block, its square term from the
    net contact forces, and C_ring_11 - C_ring_12.  Each sample's d(k) is taken on its own
    cell's k and weighted by L_s / <L>, as the stress in :func:`pooled_correlations`."""
    n_max = (len(c.k) - 1) // 2
    n = np.arange(-n_max, n_max + 1)
    d = np.stack([longitudinal_amplitude(net_force_values(ds), 2 * np.pi * n / length) * (length / c.box_length)
                  for ds, length in zip(spectra, lengths, strict=True)])
    return {"C11_longitudinal_shell": per_shell[:, 0, 0] - block_average(per_shell),
            "C11_residual_force_shell": shell_power(0.5 * d, c.k, c.box_length),
            "C11_minus_C12_shell": per_shell[:, 0, 0] - per_shell[:, 0, 1]}


def _balance_and_spread_attrs(shell_k: np.ndarray, c11: np.ndarray, c11_minus_c12: np.ndarray,
                              c11_minus_c12_error: np.ndarray, nu_window: tuple[float, float], radii: np.ndarray,
                              vp_rows: np.ndarray, eta_window: tuple[float, float]) -> dict:
    """balance_max_z and balance_max_relative: the largest |C11 - C12| over its standard
    error, and over C11, in the nu window (a balanced ensemble has a z of order 1 from
    roundoff alone, at a relative size of the balance tolerance);
    the samples' mean pressure, its relative spread, and the spread that would bring the
    log slope of V_P (the paper's eta) to 1 on the eta window."""
    in_k = (shell_k >= nu_window[0]) & (shell_k <= nu_window[1])
    z = np.abs(c11_minus_c12) / np.where(c11_minus_c12_error > 0, c11_minus_c12_error, np.inf)
    pressures = vp_rows[:, -1]
    mean_pressure = float(pressures.mean())
    in_r = (radii >= eta_window[0]) & (radii <= eta_window[1])
    fluctuation = vp_rows[:, :-1].mean(axis=0)[in_r]
    relative = np.abs(c11_minus_c12) / np.abs(c11)
    return {"balance_max_z": float(np.max(z[in_k])) if in_k.any() else float("nan"),
            "balance_max_relative": float(np.max(relative[in_k])) if in_k.any() else float("nan"),
            "pressure_mean": mean_pressure, "pressure_spread": float(pressures.std() / mean_pressure),
            "pressure_spread_for_eta_1": pressure_spread_for_eta(radii[in_r], fluctuation, mean_pressure, 1.0)}


def pooled_correlations(spectra: list[xr.Dataset]) -> CorrelationMatrices:
    """C and C_ring (Eqs. fourcarcor, eq:fourier:radial:corr) of ``spectra`` of one condition
    and size, on their mean cell side L: wavevectors k = 2 pi n / L [1/length], each
    sample's spectrum weighted by its side over L, so that C = A <|sigma|^2> keeps each
    sample's own area.  Refuses fewer than 2 spectra or mixed n_max."""
    if len(spectra) < 2:
        raise ValueError(f"an ensemble needs at least 2 spectra, got {len(spectra)}")
    n_max = {int(ds.attrs["n_max"]) for ds in spectra}
    if len(n_max) != 1:
        raise ValueError(f"spectra of one ensemble must share n_max, got {sorted(n_max)}")
    n_max = n_max.pop()
    lengths = np.array([float(ds.attrs["box_length"]) for ds in spectra])
    mean_length = float(lengths.mean())
    k = 2 * np.pi * np.arange(-n_max, n_max + 1) / mean_length
    weights = np.sqrt(lengths**2 / mean_length**2)  # C = A <|sigma|^2>: each sample with its area
    values = np.stack([complex_values(ds) for ds in spectra]) * weights[:, None, None, None]
    return correlation_matrices(values, k, mean_length)


def ensemble_dataset(spectra: list[xr.Dataset], nu_window: tuple[float, float], eta_window: tuple[float, float],
                     torque_window: tuple[float, float] | None = None, *, radii: np.ndarray, confidence: float,
                     resamples: int, transform_r: np.ndarray | None = None) -> xr.Dataset:
    """The ensemble file's dataset (formats.ensemble) of ``spectra`` (one condition and
    size): correlation matrices, V_P at ``radii`` [length], transforms at ``transform_r``
    (default 64 distances from 1 to L/2), and the exponents fitted in ``nu_window``
    [1/length], ``eta_window`` [length] and ``torque_window`` (default: the nu window),
    with ``confidence`` intervals from ``resamples`` bootstrap resamples."""
    c = pooled_correlations(spectra)
    lengths = np.array([float(ds.attrs["box_length"]) for ds in spectra])
    mean_length, k = c.box_length, c.k
    n_max = (len(k) - 1) // 2
    n = np.arange(-n_max, n_max + 1)

    radii = np.asarray(radii, dtype=float)
    parts = [pressure_variance(complex_values(ds)[0][None], 2 * np.pi * n / length, length, radii)
             for ds, length in zip(spectra, lengths, strict=True)]
    vp_rows = np.concatenate([np.concatenate([p.per_sample, p.mean_pressure[:, None]], axis=1) for p in parts])
    vp = combine(vp_rows[:, :-1], vp_rows[:, -1])
    truncation = np.max([p.truncation for p in parts], axis=0)

    def vp_statistic(rows):
        return combine(rows[:, :-1], rows[:, -1])

    rng = np.random.default_rng(0)
    s = len(spectra)
    vp_error = np.std([vp_statistic(vp_rows[rng.integers(0, s, s)]) for _ in range(200)], axis=0)

    per_shell = c.per_sample_radial_shell
    diagnostics = _diagnostics(spectra, c, lengths, per_shell)
    common = dict(confidence=confidence, resamples=resamples)
    model = GridVarianceModel(mean_length, n_max, radii)

    def grid_fit(mask, y):
        return grid_model_exponent(model, mask, y)

    def fluctuation(rows):  # V_P^(k!=0): without the spread of the samples' mean pressures
        return rows[:, :-1].mean(axis=0)

    fits = {
        "nu": bootstrap_exponent(c.shell_k, per_shell[:, 0, 0], lambda rows: rows.mean(axis=0), nu_window, **common),
        "nu_block": bootstrap_exponent(c.shell_k, per_shell, lambda rows: block_average(rows.mean(axis=0)),
                                       nu_window, **common),
        "eta": bootstrap_exponent(radii, vp_rows, vp_statistic, eta_window, **common),
        "nu_variance": bootstrap_exponent(radii, vp_rows, fluctuation, eta_window, sign=1.0, estimator=grid_fit,
                                          **common),
        "torque_alpha": bootstrap_exponent(c.shell_k, per_shell[:, 3, 3], lambda rows: rows.mean(axis=0),
                                           torque_window or nu_window, sign=1.0, **common),
    }
    if transform_r is None:
        transform_r = np.linspace(1.0, mean_length / 2, 64)
    ms = np.array([0, 2, 4])
    pressure_t = np.stack([transform_tabulated(c.shell_k, c.radial_shell[0, 0], m, transform_r) for m in ms])
    torque_t = np.stack([transform_tabulated(c.shell_k, c.radial_shell[3, 3], m, transform_r) for m in ms])

    values = {
        "C_cartesian": c.cartesian, "C_radial": c.radial, "shell_k": c.shell_k, "shell_modes": c.shell_modes,
        "C_cartesian_shell": c.cartesian_shell, "C_cartesian_shell_error": c.cartesian_shell_error,
        "C_radial_shell": c.radial_shell, "C_radial_shell_error": c.radial_shell_error,
        "C_pressure_block_shell": block_average(c.radial_shell),
        "C_pressure_block_per_sample": np.stack([block_average(row) for row in per_shell]),
        "C11_radial_per_sample": per_shell[:, 0, 0],
        "V_P": vp, "V_P_error": vp_error, "V_P_fluctuation": vp_rows[:, :-1].mean(axis=0), "V_P_truncation": truncation,
        "pressure_transform": pressure_t, "torque_transform": torque_t,
    }
    for name, rows in diagnostics.items():
        values[name] = rows.mean(axis=0)
        values[f"{name}_error"] = rows.std(axis=0, ddof=1) / np.sqrt(s)
    coordinates = {"a": list(COMPONENTS), "b": list(COMPONENTS), "kx": k, "ky": k,
                   "shell": np.arange(1, len(c.shell_k) + 1), "radius": radii, "m": ms, "r": transform_r,
                   "sample_seed": [int(ds.attrs.get("seed", -1)) for ds in spectra]}
    attrs = {**netcdf_global_attributes("Ensemble stress correlations (Lemaitre et al., PRB 103, 054110)",
                                        "python -m analysis.ensemble", f"ensemble of {s} spectrum files"),
             "n_samples": s, "box_length": mean_length,
             "box_length_spread": float(np.max(np.abs(lengths / mean_length - 1))), "confidence": confidence,
             "n_max": n_max}
    for name, fit in fits.items():
        attrs.update(_exponent_attrs(name, fit))
    attrs["nu_plus_eta"] = fits["nu"].value + fits["eta"].value
    # eta on the grid: 2 - nu_V, the continuum exponent whose V_P, on this grid, is the one measured
    nu_v = fits["nu_variance"]
    attrs.update(eta_grid=2 - nu_v.value, eta_grid_low=2 - nu_v.high, eta_grid_high=2 - nu_v.low,
                 eta_grid_low_mc=nu_v.high_mc, eta_grid_high_mc=nu_v.low_mc)
    attrs.update(_nu_plus_eta_grid(c.shell_k, per_shell[:, 0, 0], nu_window, radii, vp_rows, eta_window,
                                   grid_fit, confidence, resamples))
    attrs["mean_pressure_variance"] = float(vp_rows[:, -1].var())
    # where the residual-force term came from: the contact forces (independent of the stress) or not
    attrs["net_force_source"] = "; ".join(sorted({str(ds.attrs.get("net_force_source", "unknown")) for ds in spectra}))
    attrs.update(_balance_and_spread_attrs(c.shell_k, c.radial_shell[0, 0], values["C11_minus_C12_shell"],
                                           values["C11_minus_C12_shell_error"], nu_window, radii, vp_rows, eta_window))
    for name in ("mu", "model", "protocol", "n_particles"):
        values_ = {ds.attrs.get(name) for ds in spectra}
        if len(values_) > 1:
            raise ValueError(f"spectra of one ensemble disagree on {name}: {sorted(map(str, values_))}")
        if None not in values_:
            attrs[name] = values_.pop()
    return ensemble_file_dataset(values, coordinates, attrs)


def argument_problems(args: argparse.Namespace) -> list[str]:
    """What is wrong with the command line's values (each naming its argument), checked
    before any spectrum is read; the limits are config/schema.yaml's."""
    problems = []
    if len(args.spectra) < 2:
        problems.append(f"{len(args.spectra)} spectrum file(s): an ensemble needs at least 2 samples")
    if args.packings is not None and len(args.packings) != len(args.spectra):
        problems.append(f"--packings: {len(args.packings)} files for {len(args.spectra)} spectra (one per spectrum)")
    problems += increasing_range("--nu-shells", args.nu_shells, low=1, low_included=True)
    problems += increasing_range("--nu-window", args.nu_window)
    problems += increasing_range("--torque-window", args.torque_window)
    problems += increasing_range("--eta-window", args.eta_window)
    problems += increasing_range("--eta-window-fraction", args.eta_window_fraction, high=0.5)
    if args.radii is not None and min(args.radii) <= 0:
        problems.append(f"--radii {' '.join(map(str, args.radii))}: every radius must be > 0")
    if args.n_radii is not None and args.n_radii < MIN_RADII_EVALUATED:
        problems.append(f"--n-radii {args.n_radii}: need at least {MIN_RADII_EVALUATED}")
    if not 0 < args.confidence < 1:
        problems.append(f"--confidence {args.confidence:g}: must lie in (0, 1)")
    if args.resamples < MIN_RESAMPLES:
        problems.append(f"--resamples {args.resamples}: need at least {MIN_RESAMPLES}")
    return problems or writable_output("--out", args.out)  # the output folder made only if all is well


# resamples beyond which no run is practical: more samples, not more draws, are then the cure
PRACTICAL_RESAMPLES = 10**7


def resamples_warning(resamples: int, confidence: float, samples: int) -> str | None:
    """Why ``resamples`` bootstrap draws over ``samples`` samples are too few for the
    expanded ``confidence`` interval (fewer than 10 draws beyond each end), with the cure;
    None when they are enough."""
    tail = expanded_tail(confidence, samples)
    if resamples * tail >= 10:
        return None
    needed = 10 / tail if tail > 0 else float("inf")  # the tail underflows at high confidence
    cure = (f"use at least {int(np.ceil(needed))}" if needed <= PRACTICAL_RESAMPLES else
            f"no practical number of resamples reaches it over {samples} samples (it would take ~{needed:.0e}): "
            f"use more samples")
    return (f"{resamples} resamples leave {resamples * tail:.2g} draws beyond each end of the {confidence:g} "
            f"interval over {samples} samples: its ends are nearly the extreme draws; {cure}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("spectra", type=Path, nargs="+")
    parser.add_argument("--out", type=Path, required=True)
    nu = parser.add_mutually_exclusive_group(required=True)
    nu.add_argument("--nu-shells", type=int, nargs=2, metavar=("LO", "HI"), help="first and last shell of the nu fit")
    nu.add_argument("--nu-window", type=float, nargs=2, metavar=("K_LO", "K_HI"), help="[1/length]")
    eta = parser.add_mutually_exclusive_group(required=True)
    eta.add_argument("--eta-window-fraction", type=float, nargs=2, metavar=("F_LO", "F_HI"), help="R / L")
    eta.add_argument("--eta-window", type=float, nargs=2, metavar=("R_LO", "R_HI"), help="[length]")
    parser.add_argument("--torque-window", type=float, nargs=2, metavar=("K_LO", "K_HI"))
    radii = parser.add_mutually_exclusive_group(required=True)
    radii.add_argument("--radii", type=float, nargs="+", help="circle radii for V_P [length]")
    radii.add_argument("--n-radii", type=int,
                       help="this many radii, log-spaced from min(1, R_lo) to max(L/4, R_hi) (config analysis.radii)")
    parser.add_argument("--confidence", type=float, required=True, help="of the intervals (config analysis.confidence)")
    parser.add_argument("--resamples", type=int, required=True, help="bootstrap resamples (config analysis.resamples)")
    parser.add_argument("--packings", type=Path, nargs="+", default=None,
                        help="the packing of each spectrum, in order: a spectrum not made from it is refused")
    args = parser.parse_args(argv)
    refuse(parser, argument_problems(args))

    def step() -> str:
        if args.packings is not None and (stale := stale_spectra(args.spectra, args.packings)):
            raise ValueError("stale spectra (delete them and run again): " + "; ".join(stale))
        spectra = [read_spectrum_file(path) for path in args.spectra]
        length = float(np.mean([ds.attrs["box_length"] for ds in spectra]))
        nu_window = shell_window(args.nu_shells, length) if args.nu_shells else tuple(args.nu_window)
        eta_window = radius_window(args.eta_window_fraction, length) if args.eta_window_fraction else tuple(args.eta_window)
        radii_values = np.array(args.radii) if args.radii else variance_radii(eta_window, length, args.n_radii)
        result = ensemble_dataset(spectra, nu_window, eta_window,
                                  tuple(args.torque_window) if args.torque_window else None,
                                  radii=radii_values, confidence=args.confidence, resamples=args.resamples)
        if args.nu_shells:
            result.attrs["nu_shells"] = list(args.nu_shells)
        if args.eta_window_fraction:
            result.attrs["eta_window_fraction"] = list(args.eta_window_fraction)
        if len(spectra) < FEW_SAMPLES:
            print(f"warning: {len(spectra)} samples: bootstrap intervals over so few samples are unreliable "
                  f"(degenerate with 2); use at least {FEW_SAMPLES}", file=sys.stderr)
        if len(spectra) >= 2 and (warning := resamples_warning(args.resamples, args.confidence, len(spectra))):
            print(f"warning: {warning}", file=sys.stderr)
        write_atomically(result, args.out)
        a = result.attrs
        return (f"{a['n_samples']} samples, nu = {a['nu']:.3f} [{a['nu_low']:.3f}, {a['nu_high']:.3f}], "
                f"eta = {a['eta']:.3f} [{a['eta_low']:.3f}, {a['eta_high']:.3f}], torque alpha = {a['torque_alpha']:.3f}")

    return run_and_report(args.out, step)


if __name__ == "__main__":
    sys.exit(main())
