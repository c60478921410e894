"""What the paper's figures share: matplotlib set-up (Agg), labels and units, log axes,
fitted power lines, force-chain panels.  Axes carry units in the study's units (lengths
as the radii, stresses in force/length).  Each figure module draws from input paths
and writes ``stem.pdf`` and ``stem.png`` (``formats.tables.save_figure``)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402, F401  (re-exported to the figure modules)
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

from formats.packing import read_packing  # noqa: E402
from formats.tables import save_figure  # noqa: E402, F401

from ..force_chains import force_chains  # noqa: E402
from ..network import load_network  # noqa: E402

LABELS = [r"$\sigma_1$", r"$\sigma_2$", r"$\sigma_3$", r"$\sigma_4$"]
STRESS = "force/length"


LABEL_125_DECADES = 2.5  # up to this many decades of data, ticks at 1, 2, 5 x 10^n; beyond, decades only


def log_axis(axis) -> None:
    """Ticks labelled at 1, 2, 5 x 10^n where the data span a short log range (which may
    hold no decade to label), at the decades alone where they span more than
    LABEL_125_DECADES (so that the labels do not overlap).  Call it after plotting."""
    low, high = axis.get_data_interval()
    wide = low > 0 and np.isfinite(high) and np.log10(high / low) > LABEL_125_DECADES
    axis.set_major_locator(LogLocator(base=10, subs=(1.0,) if wide else (1.0, 2.0, 5.0)))
    axis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
    axis.set_minor_formatter(NullFormatter())


def log_axes(ax) -> None:
    ax.set_xscale("log")
    ax.set_yscale("log")
    log_axis(ax.xaxis)
    log_axis(ax.yaxis)


def condition_label(source) -> str:
    """The condition of a dataset (or of its attributes, a dict)."""
    a = getattr(source, "attrs", source)
    return f"μ = {a.get('mu')}, model {a.get('model')}, {a.get('protocol')}, N = {a.get('n_particles')}"


def power_line(ax, ds: xr.Dataset, k: np.ndarray, y: np.ndarray, name: str, sign: float, color, label: str) -> None:
    lo, hi = ds.attrs[f"{name}_window"]
    inside = (k >= lo) & (k <= hi) & (y > 0)
    if inside.sum() < 2:
        return
    value = ds.attrs[name]
    amplitude = np.exp(np.mean(np.log(y[inside]) - sign * value * np.log(k[inside])))
    x = np.geomspace(k[inside].min(), k[inside].max(), 20)  # over the points fitted, not the shells' bin edges
    ax.plot(x, amplitude * x ** (sign * value), "-", color=color, lw=1,
            label=f"{label} = {value:.2f} [{ds.attrs[name + '_low']:.2f}, {ds.attrs[name + '_high']:.2f}]")


def chains_data(packing: Path) -> dict:
    """What a force-chain panel draws: the packing's network, its chains and attributes."""
    network = load_network(packing)
    return {"network": network, "chains": force_chains(network), "attrs": dict(read_packing(packing).attrs)}


def chains_panel(ax, data: dict, title: str) -> None:
    """Force chains (chains_data) on ``ax``: contacts with |F| >= mean, width ~ |F|."""
    network, chains, attrs = data["network"], data["chains"], data["attrs"]
    widths = 0.4 + 1.6 * chains.magnitude / chains.magnitude.max()
    segments = np.stack([chains.start, chains.end], axis=1)
    ax.add_collection(LineCollection(segments, linewidths=widths, colors="k"))
    ax.set_xlim(0, network.box_length)
    ax.set_ylim(0, network.box_length)
    ax.set_aspect("equal")
    ax.set_xlabel("x [length]")
    ax.set_ylabel("y [length]")
    ax.set_title(f"{title}\nμ = {attrs.get('mu')}, {attrs.get('protocol')}, N = {network.n_particles}: "
                 f"{100 * chains.fraction:.0f}% of contacts with $f \\geq \\langle f \\rangle$", fontsize=8)
