"""Fig. 6: V_P(R), Eq. (eqvar), with friction."""

from __future__ import annotations

from pathlib import Path

from .variance import SIZE, draw_variance, variance_data

__all__ = ["SIZE", "draw", "read"]


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["ensemble"]``: the frictional ensemble file."""
    return variance_data(inputs["ensemble"], "Pressure variance on circles, with friction")


draw = draw_variance
