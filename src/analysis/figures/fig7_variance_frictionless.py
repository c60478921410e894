"""Fig. 7: V_P(R) without friction."""

from __future__ import annotations

from pathlib import Path

from .variance import variance_figure


def draw(inputs: dict[str, Path], params: dict, stem: Path) -> None:
    """``inputs["ensemble"]``: the frictionless ensemble file."""
    variance_figure(inputs["ensemble"], stem, "Pressure variance on circles, without friction")
