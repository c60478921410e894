"""Fig. 8: force chains (contacts with |F| >= mean), (a) mu = 1, (b) mu = 0."""

from __future__ import annotations

from pathlib import Path

from .common import chains_data, chains_panel

SIZE = (9, 4.8)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["frictional"]``, ``inputs["frictionless"]``: packing files."""
    return {role: chains_data(inputs[role]) for role in ("frictional", "frictionless")}


def draw(fig, data: dict) -> None:
    """(a) with friction, (b) without."""
    axes = fig.subplots(1, 2)
    chains_panel(axes[0], data["frictional"], "(a) with friction")
    chains_panel(axes[1], data["frictionless"], "(b) without friction")
