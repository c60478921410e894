"""Fig. 2: the Cartesian matrix C_ab(k), Eq. (fourcarcor)."""

from __future__ import annotations

from pathlib import Path

from .matrices import matrix_figure


def draw(inputs: dict[str, Path], params: dict, stem: Path) -> None:
    """``inputs["ensemble"]``: an ensemble file."""
    matrix_figure(inputs["ensemble"], "C_cartesian", "Cartesian stress autocorrelation $C_{ab}(\\mathbf{k})$", stem)
