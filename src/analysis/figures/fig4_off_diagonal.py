"""Fig. 4: the shell-averaged off-diagonal entries C_ring_13, 14, 23, 24, which Eq. (axial3)
says vanish: (a) as the paper plots them, (b) relative to C_ring_11."""

from __future__ import annotations

from pathlib import Path

from formats.ensemble import read_ensemble

from .common import STRESS, condition_label, log_axis

PAIRS = ((0, 2), (0, 3), (1, 2), (1, 3))
STYLES = ("o-", "s--", "^:", "x-.")  # under balance (Eq. mech) the four coincide: distinct markers show it


SIZE = (9, 3.6)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["ensemble"]``: an ensemble file."""
    return {"ensemble": read_ensemble(inputs["ensemble"])}


def draw(fig, data: dict) -> None:
    """(a) the four entries per shell, (b) the same over C_ring_11."""
    ds = data["ensemble"]
    k = ds["shell_k"].values
    c, e = ds["C_radial_shell"].values, ds["C_radial_shell_error"].values
    left, right = fig.subplots(1, 2)
    for (a, b), style in zip(PAIRS, STYLES, strict=True):
        label = f"$\\mathring{{C}}_{{{a + 1}{b + 1}}}$"
        left.errorbar(k, c[a, b], yerr=e[a, b], fmt=style, ms=4, capsize=2, mfc="none", label=label)
        right.errorbar(k, c[a, b] / c[0, 0], yerr=e[a, b] / c[0, 0], fmt=style, ms=4, capsize=2, mfc="none",
                       label=label)
    for ax in (left, right):
        ax.axhline(0, color="gray", lw=0.5)
        ax.set_xscale("log")
        log_axis(ax.xaxis)
        ax.set_xlabel("k [1/length]")
        ax.legend(fontsize=7)
    left.set_ylabel(f"shell average [({STRESS})$^2$ length$^2$]")
    left.set_title("(a) off-diagonal radial correlations", fontsize=9)
    right.set_ylabel(r"shell average / $\mathring{C}_{11}$")
    right.set_title("(b) relative to the pressure's", fontsize=9)
    fig.suptitle(f"{condition_label(ds)}, {ds.attrs['n_samples']} samples; error bars: standard errors", fontsize=8)
