"""Fig. 9: the friction-switch protocol, (a) force chains, (b) C_ring_11(k)."""

from __future__ import annotations

from pathlib import Path

from formats.ensemble import read_ensemble

from .common import STRESS, chains_data, chains_panel, condition_label, log_axes, power_line

SIZE = (9, 4.2)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["packing"]``: a switch packing; ``inputs["ensemble"]``: the switch ensemble."""
    return {"chains": chains_data(inputs["packing"]), "ensemble": read_ensemble(inputs["ensemble"])}


def draw(fig, data: dict) -> None:
    """(a) force chains of one packing, (b) C_ring_11 of the ensemble with its fit."""
    left, right = fig.subplots(1, 2)
    chains_panel(left, data["chains"], "(a) friction switched on at jamming")
    ds = data["ensemble"]
    k = ds["shell_k"].values
    c, e = ds["C_radial_shell"].values[0, 0], ds["C_radial_shell_error"].values[0, 0]
    right.errorbar(k, c, yerr=e, fmt="o", ms=3, capsize=1.5, label=condition_label(ds))
    power_line(right, ds, k, c, "nu", -1.0, "C3", "ν")
    log_axes(right)
    right.set_xlabel("k [1/length]")
    right.set_ylabel(r"$\mathring{C}_{11}(k)$ [" + f"{STRESS}]$^2$ length$^2$")
    right.set_title("(b) pressure autocorrelation", fontsize=9)
    right.legend(fontsize=7)
