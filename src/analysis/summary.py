"""Study tables: one row per packing, one row per ensemble, and the paper's claims beside
what a run measured."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import numpy as np
import xarray as xr

from .outputs import write_csv, write_text

PACKING_COLUMNS = ["path", "mu", "model", "protocol", "n_particles", "seed", "pressure", "packing_fraction",
                   "jamming_packing_fraction", "switch_packing_fraction", "max_force_residual", "max_torque_residual",
                   "n_contacts", "compression_cycles", "md_steps", "wall_seconds", "spectrum"]
EXPONENT_COLUMNS = ["mu", "model", "protocol", "n_particles", "n_samples", "nu", "nu_low", "nu_high",
                    "nu_block", "nu_block_low", "nu_block_high", "eta", "eta_low", "eta_high",
                    "torque_alpha", "torque_alpha_low", "torque_alpha_high", "nu_plus_eta",
                    "nu_variance", "nu_variance_low", "nu_variance_high", "eta_grid", "eta_grid_low", "eta_grid_high",
                    "nu_plus_eta_grid", "nu_plus_eta_grid_low", "nu_plus_eta_grid_high", "mean_pressure_variance",
                    "condition", "ensemble"]


def _attrs(path: Path) -> tuple[dict, dict]:
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return dict(ds.attrs), dict(ds.sizes)


def packings_table(packings: Iterable[tuple[str, str]], out: Path, root: Path = Path(".")) -> None:
    """``packings``: (packing path, spectrum path) pairs relative to ``root``."""
    rows = []
    for packing, spectrum in packings:
        attrs, sizes = _attrs(root / packing)
        rows.append({"path": packing, "mu": attrs["mu"], "model": attrs["model"], "protocol": attrs["protocol"],
                     "n_particles": sizes["particle"], "seed": attrs["seed"], "pressure": attrs["pressure"],
                     "packing_fraction": attrs["packing_fraction"], "max_force_residual": attrs["max_force_residual"],
                     "max_torque_residual": attrs["max_torque_residual"], "n_contacts": sizes["contact"],
                     "spectrum": spectrum,
                     **{name: attrs.get(name) for name in ("jamming_packing_fraction", "switch_packing_fraction",
                                                          "compression_cycles", "md_steps", "wall_seconds")}})
    write_csv(rows, PACKING_COLUMNS, out)


def exponents_table(ensembles: Iterable[tuple[str, str]], out: Path, root: Path = Path(".")) -> None:
    """``ensembles``: (condition name, ensemble path) pairs."""
    rows = []
    for condition, path in ensembles:
        attrs, _ = _attrs(root / path)
        row = {name: attrs.get(name) for name in EXPONENT_COLUMNS}
        row.update(condition=condition, ensemble=path)
        rows.append(row)
    write_csv(rows, EXPONENT_COLUMNS, out)


def _interval(attrs: dict, name: str) -> str:
    return f"{attrs[name]:.2f} [{attrs[name + '_low']:.2f}, {attrs[name + '_high']:.2f}]"


def _low_k_ratio(ds: xr.Dataset, a: int) -> tuple[float, float]:
    """C_ring_aa at the lowest shell over its value at the middle shell, with an error."""
    c = ds["C_radial_shell"].values[a, a]
    e = ds["C_radial_shell_error"].values[a, a]
    mid = len(c) // 2
    ratio = c[0] / c[mid]
    return float(ratio), float(abs(ratio) * np.hypot(e[0] / c[0], e[mid] / c[mid]))


def claims_markdown(ensembles: dict[str, Path], roles: dict[str, str], out: Path, confidence: float) -> None:
    """The paper's claims beside the measured numbers, for the largest size of each role.

    ``ensembles``: condition name -> ensemble file; ``roles``: frictional, frictional_B,
    frictionless, switch -> condition name."""
    data = {}
    for condition, path in ensembles.items():
        with xr.open_dataset(path, engine="netcdf4") as ds:
            data[condition] = ds.load()
    frictional, model_b = data[roles["frictional"]], data[roles["frictional_B"]]
    frictionless, switch = data[roles["frictionless"]], data[roles["switch"]]
    pct = f"{100 * confidence:.0f}%"
    lines = [
        "# The paper's claims beside this run",
        "",
        f"Intervals are {pct} bootstrap intervals over samples. N and the number of samples are those of the",
        "ensembles used; with small N and few samples the intervals are wide and a claim can be neither",
        "confirmed nor refuted. ν: C̊₁₁(k) ~ k^-ν at low k; η: V_P(R) ~ R^-η; α: C̊₄₄(k) ~ k^α.",
        "",
        "| claim (paper) | condition | N | samples | measured |",
        "|---|---|---|---|---|",
    ]

    def row(claim, ds, measured):
        lines.append(f"| {claim} | {ds.attrs.get('mu')}, {ds.attrs.get('model')}, {ds.attrs.get('protocol')} "
                     f"| {ds.attrs.get('n_particles')} | {ds.attrs['n_samples']} | {measured} |")

    row("ν ≈ 1 for μ = 1, model A (Sec. IV.B)", frictional, f"ν = {_interval(frictional.attrs, 'nu')}; "
        f"pressure block: {_interval(frictional.attrs, 'nu_block')}")
    row("ν ≈ 1 for μ = 1, model B", model_b, f"ν = {_interval(model_b.attrs, 'nu')}")
    ratio, err = _low_k_ratio(frictionless, 0)
    row("C̊₁₁ finite as k → 0 for μ = 0 (ν ≈ 0)", frictionless,
        f"ν = {_interval(frictionless.attrs, 'nu')}; C̊₁₁(k_min)/C̊₁₁(k_mid) = {ratio:.2f} ± {err:.2f}")
    row("η ≈ 1 with friction (Fig. 6)", frictional, f"η = {_interval(frictional.attrs, 'eta')}")
    row("η ≈ 2 without friction (Fig. 7)", frictionless, f"η = {_interval(frictionless.attrs, 'eta')}")
    row("ν = 2 − η (Sec. IV.C)", frictional, f"ν + η = {frictional.attrs['nu_plus_eta']:.2f} (log slope of V_P); "
        f"ν + η_grid = {_interval(frictional.attrs, 'nu_plus_eta_grid')} (η from the grid model, joint bootstrap)")
    ratio, err = _low_k_ratio(frictional, 3)
    row("torque hyperuniform: C̊₄₄ → 0 as k → 0 (Fig. 5b)", frictional,
        f"α = {_interval(frictional.attrs, 'torque_alpha')}; C̊₄₄(k_min)/C̊₄₄(k_mid) = {ratio:.2f} ± {err:.2f}")
    row("switch protocol: normal pressure fluctuations (Fig. 9)", switch,
        f"ν = {_interval(switch.attrs, 'nu')}; η = {_interval(switch.attrs, 'eta')}")
    c = frictional["C_radial_shell"].values
    e = frictional["C_radial_shell_error"].values
    off = [(0, 2), (0, 3), (1, 2), (1, 3)]
    worst = max(float(np.max(np.abs(c[a, b]) / np.maximum(e[a, b], 1e-300))) for a, b in off)
    scale = float(np.max(np.abs(c[0, 0])))
    largest = max(float(np.max(np.abs(c[a, b]))) for a, b in off) / scale
    row("block structure of Eq. (axial3): off-diagonal blocks vanish", frictional,
        f"max |C̊₁₃, C̊₁₄, C̊₂₃, C̊₂₄| = {largest:.3f} of max C̊₁₁; largest shell value {worst:.1f} standard errors from 0")
    diag = np.max(np.abs(c[0, 0] - c[1, 1]) / np.hypot(e[0, 0], e[1, 1]))
    row("C̊₁₁ = C̊₁₂ = C̊₂₂ and C̊₃₃ = C̊₃₄ = C̊₄₄ (Eq. axial3)", frictional,
        f"largest |C̊₁₁ − C̊₂₂| over its standard error: {diag:.1f}")
    write_text(lines, out)


def provenance_markdown(config: dict, out: Path) -> None:
    """Software versions, the workflow's git commit and the run's configuration."""
    import platform
    import subprocess
    from importlib.metadata import PackageNotFoundError, version

    import yaml

    lines = ["# Provenance", "", f"- Python {platform.python_version()} on {platform.platform()}"]
    for package in ("stress-correlations", "lammps", "mpich", "numpy", "scipy", "xarray", "netCDF4", "finufft",
                    "matplotlib", "snakemake"):
        try:
            lines.append(f"- {package} {version(package)}")
        except PackageNotFoundError:
            lines.append(f"- {package}: not installed")
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True,
                                cwd=Path(__file__).resolve().parent).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain"], capture_output=True, text=True,
                               cwd=Path(__file__).resolve().parent).stdout.strip()
        lines.append(f"- workflow commit {commit}{' (with uncommitted changes)' if dirty else ''}")
    except (OSError, subprocess.CalledProcessError):
        lines.append("- workflow commit: unknown (not a git checkout)")
    lines += ["", "## Configuration", "", "```yaml", yaml.safe_dump(dict(config), sort_keys=False).rstrip(), "```"]
    write_text(lines, out)
