"""The paper's figures 1-9, the protocol trace and the structure along the compression,
one module each (``figN_*.py``, ...), drawn from packing, spectrum, ensemble and
structure files.  Every module has the same entry point

    draw(inputs: dict[str, Path], params: dict, stem: Path) -> None

which writes ``stem.pdf`` and ``stem.png``; what each needs is in its docstring and in
the workflow's table of figure inputs (rules/figures.smk)."""

from __future__ import annotations

import importlib
from pathlib import Path

FIGURES = (
    "fig1_fields", "fig2_cartesian_matrix", "fig3_radial_matrix", "fig4_off_diagonal", "fig5_pressure_torque",
    "fig6_variance_frictional", "fig7_variance_frictionless", "fig8_force_chains", "fig9_switch_protocol",
    "protocol_trace", "structure_compression", "finite_size",
)


def draw(name: str, inputs: dict[str, Path], params: dict, stem: Path) -> None:
    """Draw figure ``name`` (one of FIGURES)."""
    if name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}; the figures are {', '.join(FIGURES)}")
    importlib.import_module(f"{__name__}.{name}").draw(inputs, params, stem)
