"""Fig. 3: the radial matrix, Eq. (fourier:radial:corr)."""

from __future__ import annotations

from pathlib import Path

from .matrices import SIZE, draw_matrix, matrix_data

__all__ = ["SIZE", "draw", "read"]


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["ensemble"]``: an ensemble file."""
    return matrix_data(inputs["ensemble"], "C_radial", "radial stress autocorrelation $\\mathring{C}_{ab}(\\mathbf{k})$")


draw = draw_matrix
