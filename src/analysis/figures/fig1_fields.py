"""Fig. 1: the coarse-grained stress fields sigma_1..4(r), Eq. (gg), of one packing."""

from __future__ import annotations

from pathlib import Path

from formats.spectrum import read_spectrum, read_spectrum_file

from ..fields import coarse_grained_fields
from .common import LABELS, STRESS, condition_label

SIZE = (7, 6.4)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["spectrum"]``: a spectrum file; ``params["cutoff"]``: r_c [length]."""
    ds = read_spectrum_file(inputs["spectrum"])
    spectrum = read_spectrum(ds)
    cutoff = params["cutoff"]
    fields = coarse_grained_fields(spectrum, cutoff, grid_points=max(128, 4 * spectrum.n_max + 1))
    return {"attrs": dict(ds.attrs), "fields": fields.values, "box_length": spectrum.box_length, "cutoff": cutoff}


def draw(fig, data: dict) -> None:
    """The four fields sigma_1..4(r) on the cell, one panel each."""
    axes = fig.subplots(2, 2)
    cutoff, fields = data["cutoff"], data["fields"]
    extent = [0, data["box_length"], 0, data["box_length"]]
    for a, ax in enumerate(axes.ravel()):
        image = ax.imshow(fields[a].T, origin="lower", extent=extent, cmap="RdBu_r")
        ax.set_title(f"{LABELS[a]}(r), $r_c$ = {cutoff:g}")
        ax.set_xlabel("x [length]")
        ax.set_ylabel("y [length]")
        fig.colorbar(image, ax=ax, label=f"{LABELS[a]} [{STRESS}]", shrink=0.85)
    fig.suptitle(f"Coarse-grained stress fields ({condition_label(data['attrs'])}, seed {data['attrs'].get('seed')})",
                 fontsize=9)
