"""Beyond the paper: the density structure factor along the compression (analysis.structure)."""

from __future__ import annotations

from itertools import cycle
from pathlib import Path

import numpy as np

from formats.structure import read_structure_file

from ..structure import last_dilute_state, low_k_mean
from .common import log_axes


def _mean_and_error(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Mean over seeds (axis 0) and its standard error."""
    n = np.sum(np.isfinite(values), axis=0)
    error = np.nanstd(values, axis=0, ddof=1) / np.sqrt(np.maximum(n, 1)) if values.shape[0] > 1 else 0 * values[0]
    return np.nanmean(values, axis=0), error


SIZE = (12, 3.8)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs``: condition name -> structure file (analysis.structure);
    ``params["low_shells"]``: the shells of panel (a) (the nu window)."""
    return {"low_shells": tuple(params["low_shells"]),
            "structures": {label: read_structure_file(path) for label, path in inputs.items()}}


def draw(fig, data: dict) -> None:
    """(a) S(k) at the lowest shells against the packing fraction, per condition; (b) S(k)
    and (c) the contact-number spectrum against k at the last saved state before jamming.
    Means over the seeds with standard errors."""
    lo, hi = data["low_shells"]
    a, b, c = fig.subplots(1, 3)
    styles = (("C0", "o", "-"), ("C1", "s", "--"), ("C2", "^", ":"), ("C3", "v", "-."), ("C4", "D", "-"))
    line_at = None
    for (label, ds), (color, marker, line) in zip(data["structures"].items(), cycle(styles)):
        tag = f"{label} (μ = {ds.attrs['mu']:g}, {ds.attrs['protocol']})"
        low = low_k_mean(ds["S_density"].values, lo, hi)  # (seed, state); NaN where not reached
        mean, error = _mean_and_error(low)
        phi = np.nanmean(ds["packing_fraction"].values, axis=0)
        a.errorbar(phi, mean, yerr=error, marker=marker, ls=line, color=color, ms=3, capsize=2, label=tag)
        last = last_dilute_state(ds)
        if last is None:
            continue
        length = ds["box_length"].values[:, last].mean()
        k = 2 * np.pi * ds["shell"].values / length
        line_at = 2 * np.pi * hi / length  # the nu window's last shell in this state's cell
        for ax, name in ((b, "S_density"), (c, "S_neighbours")):
            m, e = _mean_and_error(ds[name].values[:, last, :])
            ax.errorbar(k, m, yerr=e, marker=marker, ls=line, color=color, ms=2.5, lw=0.8, capsize=1.5,
                        label=f"{label}, φ = {phi[last]:.3f}")
    a.set_yscale("log")
    a.set_xlabel(r"packing fraction $\phi$ (last point: the jammed packing)")
    a.set_ylabel(rf"$S(k)$, mean over shells {lo}–{hi}")
    a.axhline(1.0, color="0.5", lw=0.6, ls="--")
    a.set_title("(a) long-wavelength density fluctuations", fontsize=9)
    for ax, ylabel, title in ((b, r"$S(k)$", "(b) density, last state before jamming"),
                              (c, r"$|\sum_j (z_j-\bar z)e^{-ik\cdot r_j}|^2/N$",
                               "(c) near-contact number, last state before jamming")):
        log_axes(ax)
        ax.set_xlabel(r"$k$ [1/length]")
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=9)
        if line_at is not None:
            ax.axvline(line_at, color="0.7", lw=0.6, ls=":")
    a.legend(fontsize=6)
    b.legend(fontsize=6)
