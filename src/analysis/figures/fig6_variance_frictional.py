"""Fig. 6: V_P(R), Eq. (eqvar), with friction."""

from __future__ import annotations

from pathlib import Path

from .variance import variance_figure


def draw(inputs: dict[str, Path], params: dict, stem: Path) -> None:
    """``inputs["ensemble"]``: the frictional ensemble file."""
    variance_figure(inputs["ensemble"], stem, "Pressure variance on circles, with friction")
