"""Fig. 8: force chains (contacts with |F| >= mean), (a) mu = 1, (b) mu = 0."""

from __future__ import annotations

from pathlib import Path

from .common import chains_panel, plt, save_figure


def draw(inputs: dict[str, Path], params: dict, stem: Path) -> None:
    """``inputs["frictional"]``, ``inputs["frictionless"]``: packing files."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.8), constrained_layout=True)
    chains_panel(axes[0], inputs["frictional"], "(a) with friction")
    chains_panel(axes[1], inputs["frictionless"], "(b) without friction")
    save_figure(fig, stem)
