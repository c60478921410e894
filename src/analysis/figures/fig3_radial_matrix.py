"""Fig. 3: the radial matrix, Eq. (fourier:radial:corr)."""

from __future__ import annotations

from pathlib import Path

from .matrices import matrix_figure


def draw(inputs: dict[str, Path], params: dict, stem: Path) -> None:
    """``inputs["ensemble"]``: an ensemble file."""
    matrix_figure(inputs["ensemble"], "C_radial", "radial stress autocorrelation $\\mathring{C}_{ab}(\\mathbf{k})$",
                  stem)
