"""Fig. 5: (a) C_ring_11(k) for mu = 1 models A, B and mu = 0, with k^-1 and the fits;
(b) the torque autocorrelation C_ring_44(k) (= C_ring_33 under balance, Eq. axial3)."""

from __future__ import annotations

from pathlib import Path

from formats.ensemble import read_ensemble

from .common import STRESS, condition_label, log_axes, power_line

MARKERS = {"frictional": "s", "frictional_B": "o", "frictionless": "^"}


SIZE = (9, 3.8)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs``: ensemble files of the roles frictional, frictional_B, frictionless."""
    return {role: read_ensemble(inputs[role]) for role in MARKERS}


def draw(fig, data: dict) -> None:
    """(a) C_ring_11 of the three roles with their fits and k^-1, (b) C_ring_44 with friction."""
    left, right = fig.subplots(1, 2)
    for (role, marker), color in zip(MARKERS.items(), ("C0", "C1", "C2"), strict=True):
        ds = data[role]
        k = ds["shell_k"].values
        c, e = ds["C_radial_shell"].values[0, 0], ds["C_radial_shell_error"].values[0, 0]
        left.errorbar(k, c, yerr=e, fmt=marker, ms=3, color=color, capsize=1.5, label=condition_label(ds))
        power_line(left, ds, k, c, "nu", -1.0, color, "ν")
        if role == "frictional":
            left.plot(k, c[0] * k[0] / k, "k--", lw=0.8, label=r"$k^{-1}$")
            t, te = ds["C_radial_shell"].values[3, 3], ds["C_radial_shell_error"].values[3, 3]
            right.errorbar(k, t, yerr=te, fmt="s", ms=3, color=color, capsize=1.5, label=condition_label(ds))
            power_line(right, ds, k, t, "torque_alpha", 1.0, color, "α")
    for ax in (left, right):
        log_axes(ax)
        ax.set_xlabel("k [1/length]")
        ax.legend(fontsize=6)
    left.set_ylabel(r"$\mathring{C}_{11}(k)$ [" + f"{STRESS}]$^2$ length$^2$")
    left.set_title("(a) pressure autocorrelation", fontsize=9)
    right.set_ylabel(r"$\mathring{C}_{44}(k)$ [" + f"{STRESS}]$^2$ length$^2$")
    right.set_title("(b) torque-density autocorrelation", fontsize=9)
