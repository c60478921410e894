"""P(phi) and z(phi) along the jamming protocol, from the packing files' trace."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from formats.packing import read_packing


def _trace(packing: Path) -> tuple[dict, dict[str, np.ndarray]]:
    ds = read_packing(packing)
    columns = {name[len("trace_"):]: ds[name].values for name in ds.data_vars if name.startswith("trace_")}
    return dict(ds.attrs), columns


SIZE = (9, 3.8)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs``: condition name -> packing file; each packing's attributes and trace."""
    return {label: _trace(path) for label, path in inputs.items()}


def draw(fig, data: dict) -> None:
    """P(phi) and z(phi) along the jamming protocol (the packing files' trace), one line
    per packing: the relaxed states kept (solid), the compression stages (dots), the
    states a rollback undid (x), the friction switch (star)."""
    left, right = fig.subplots(1, 2)
    for (label, (attrs, t)), color in zip(data.items(), ("C0", "C1", "C2", "C3", "C4", "C5"), strict=False):
        n, kind = attrs["n_particles"], t["kind"].astype(str)
        z = 2.0 * t["contacts"] / n
        relaxed = np.isin(kind, ("relax", "final", "rollback", "switch"))
        undone = np.zeros(len(kind), dtype=bool)
        undone[np.nonzero(kind == "rollback")[0] - 1] = True  # the relax right before a rollback
        kept = relaxed & ~undone & (kind != "rollback")
        for ax, y in ((left, t["pressure"]), (right, z)):
            ax.plot(t["packing_fraction"][kept], y[kept], "-", color=color, lw=1,
                    label=f"{label} (μ = {attrs['mu']:g}, {attrs['protocol']})")
            ax.plot(t["packing_fraction"][kind == "compress"], y[kind == "compress"], ".", color=color, ms=2)
            ax.plot(t["packing_fraction"][undone], y[undone], "x", color=color, ms=4)
            ax.plot(t["packing_fraction"][kind == "switch"], y[kind == "switch"], "*", color=color, ms=9)
    left.set_yscale("symlog", linthresh=1e-3)
    left.axhline(attrs["target_pressure"], color="0.5", lw=0.6, ls="--")
    left.set_ylabel("P [force/length] (symlog)")
    right.set_ylabel("z = 2 contacts / N (rattlers included)")
    for ax in (left, right):
        ax.set_xlabel(r"packing fraction $\phi$")
    left.legend(fontsize=6)
    left.set_title("(a) pressure along the protocol", fontsize=9)
    right.set_title("(b) coordination along the protocol", fontsize=9)
