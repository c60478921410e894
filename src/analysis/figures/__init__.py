"""The paper's figures 1-9, the protocol trace, the structure along the compression, the
finite-size trends, the tests of the protocol's choices and the low-k spectra across sizes,
one module each (``figN_*.py``, ...), drawn from packing, spectrum, ensemble, structure
files and tables.  Every module has the same three parts:

    SIZE: tuple[float, float]                              # inches
    read(inputs: dict[str, Path], params: dict) -> dict    # files -> the data it plots
    draw(fig: matplotlib.figure.Figure, data: dict) -> None  # data -> panels of fig

so that reading and plotting are apart (``draw`` works on data of any origin, a test's
too); :func:`make` joins them and writes ``stem.pdf`` and ``stem.png``.  What each reads is
in its docstring and in the workflow's table of figure inputs (rules/common.smk)."""

from __future__ import annotations

import importlib
from pathlib import Path

FIGURES = (
    "fig1_fields", "fig2_cartesian_matrix", "fig3_radial_matrix", "fig4_off_diagonal", "fig5_pressure_torque",
    "fig6_variance_frictional", "fig7_variance_frictionless", "fig8_force_chains", "fig9_switch_protocol",
    "protocol_trace", "structure_compression", "finite_size", "protocol_tests", "low_k_sizes",
)


def make(name: str, inputs: dict[str, Path], params: dict, stem: Path) -> None:
    """Figure ``name`` (one of FIGURES) from its input files: read, draw, save."""
    if name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}; the figures are {', '.join(FIGURES)}")
    from .common import plt, save_figure

    module = importlib.import_module(f"{__name__}.{name}")
    data = module.read(inputs, params)
    fig = plt.figure(figsize=module.SIZE, layout="constrained")
    module.draw(fig, data)
    save_figure(fig, stem)
