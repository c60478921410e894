"""Where the low-k excess sits: the 11, 12, 21, 22 block of C_ring (as nu_block) over
<P>^2 against k, one panel per condition, the sizes overlaid (claims.md, "Where the low-k
excess sits").  A rise at a fixed k appears at that k at every N (the curves' amplitudes
may differ between sizes); one carried by the box's lowest mode rises at each size's first
point.  Dotted verticals mark the smaller boxes' lowest shells; k^-1 (the paper's anomaly)
is drawn through the largest box's first point for comparison."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from formats.ensemble import read_ensemble

from ..low_k import shell_rows
from .common import condition_label, log_axes

SIZE = (11, 7.5)
K_MAX = 3.0  # [1/length]: past the nu window (k <= 1), short of the first peak (k ~ 2 pi / 0.84)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs``: ``{condition}_N{n}`` ensemble files, each condition at each of its sizes."""
    by_condition: dict[str, dict[int, dict]] = {}
    for name, path in inputs.items():
        condition, n = name.rsplit("_N", 1)
        ds = read_ensemble(path)
        rows = shell_rows(ds).rows
        by_condition.setdefault(condition, {})[int(n)] = {
            "k": ds["shell_k"].values, "mean": rows.mean(axis=0),
            "error": rows.std(axis=0, ddof=1) / np.sqrt(rows.shape[0]), "samples": rows.shape[0],
            "label": condition_label(ds)}
    return {"conditions": {c: dict(sorted(sizes.items())) for c, sizes in by_condition.items()}}


def draw(fig, data: dict) -> None:
    """Up to four panels (2 x 2); errors are standard errors over samples."""
    conditions = data["conditions"]
    columns = 2 if len(conditions) > 1 else 1
    axes = np.atleast_1d(fig.subplots(int(np.ceil(len(conditions) / columns)), columns, squeeze=False)).ravel()
    for ax, (condition, sizes) in zip(axes, conditions.items(), strict=False):
        largest = max(sizes)
        for (n, s), color in zip(sizes.items(), ("C0", "C1", "C2", "C3", "C4"), strict=False):
            keep = s["k"] <= K_MAX
            ax.errorbar(s["k"][keep], s["mean"][keep], yerr=s["error"][keep], fmt="o-", ms=3, lw=0.7, capsize=1.5,
                        color=color, label=f"N = {n} ({s['samples']} samples)")
            if n != largest:
                ax.axvline(s["k"][0], color=color, ls=":", lw=0.8)
        top = sizes[largest]
        k = top["k"][top["k"] <= K_MAX]
        ax.plot(k, top["mean"][0] * top["k"][0] / k, "k--", lw=0.8, label=r"$k^{-1}$")
        log_axes(ax)
        ax.set_title(f"{condition}: {top['label'].rsplit(', N =', 1)[0]}", fontsize=8)
        ax.set_xlabel("k [1/length]")
        ax.set_ylabel(r"$\mathring{C}_{\rm block}(k)\,/\,\langle P\rangle^2$ [length$^2$]")
        ax.legend(fontsize=6)
    for ax in axes[len(conditions):]:
        ax.set_visible(False)
