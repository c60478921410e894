"""Figs. 2 and 3: the 4 x 4 correlation matrices on the k grid."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from formats.ensemble import read_ensemble
from formats.netcdf import model_unit

from .common import condition_label, plt, save_figure

SIGMA4_SCALE = 3.0  # sigma_4 entries multiplied by 3, as the paper's Figs. 2 and 3 (stated on the colour bar)


def matrix_figure(ensemble: Path, name: str, title: str, stem: Path) -> None:
    ds = read_ensemble(ensemble)
    values = ds[name].values.copy()
    factors = np.array([1.0, 1.0, 1.0, SIGMA4_SCALE])
    values *= factors[:, None, None, None] * factors[None, :, None, None]
    k = ds["kx"].values
    limit = float(np.percentile(np.abs(values), 99.5))
    fig, axes = plt.subplots(4, 4, figsize=(8, 8), constrained_layout=True)
    for a in range(4):
        for b in range(4):
            ax = axes[a, b]
            image = ax.imshow(values[a, b].T, origin="lower", extent=[k[0], k[-1], k[0], k[-1]],
                              cmap="RdBu_r", vmin=-limit, vmax=limit)
            ax.set_title(f"{a + 1}{b + 1}", fontsize=8)
            ax.tick_params(labelsize=6)
            if a == 3:
                ax.set_xlabel(r"$k_x$ [1/length]", fontsize=7)
            if b == 0:
                ax.set_ylabel(r"$k_y$ [1/length]", fontsize=7)
    fig.colorbar(image, ax=axes, shrink=0.6,
                 label=f"C [{model_unit(ds[name])}] (entries with σ4 × {SIGMA4_SCALE:g}, as the paper)")
    fig.suptitle(f"{title} ({condition_label(ds)}, {ds.attrs['n_samples']} samples)", fontsize=9)
    save_figure(fig, stem)
