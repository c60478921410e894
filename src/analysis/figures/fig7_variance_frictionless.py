"""Fig. 7: V_P(R) without friction."""

from __future__ import annotations

from pathlib import Path

from .variance import SIZE, draw_variance, variance_data

__all__ = ["SIZE", "draw", "read"]


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["ensemble"]``: the frictionless ensemble file."""
    return variance_data(inputs["ensemble"], "Pressure variance on circles, without friction")


draw = draw_variance
