"""Fig. 2: the Cartesian matrix C_ab(k), Eq. (fourcarcor)."""

from __future__ import annotations

from pathlib import Path

from .matrices import SIZE, draw_matrix, matrix_data

__all__ = ["SIZE", "draw", "read"]


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["ensemble"]``: an ensemble file."""
    return matrix_data(inputs["ensemble"], "C_cartesian", "Cartesian stress autocorrelation $C_{ab}(\\mathbf{k})$")


draw = draw_matrix
