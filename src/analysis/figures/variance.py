"""Figs. 6 and 7: the pressure variance on circles V_P(R), Eq. (eqvar)."""

from __future__ import annotations

from pathlib import Path

from formats.ensemble import read_ensemble

from .common import STRESS, condition_label, log_axes, power_line

SIZE = (4.8, 3.6)


def variance_data(ensemble: Path, title: str) -> dict:
    """V_P of an ensemble file, with the figure's title."""
    return {"ensemble": read_ensemble(ensemble), "title": title}


def draw_variance(fig, data: dict) -> None:
    """V_P(R) with its log-slope fit, eta_grid and the R^-2 of normal fluctuations."""
    ds, title = data["ensemble"], data["title"]
    r, v, e = ds["radius"].values, ds["V_P"].values, ds["V_P_error"].values
    ax = fig.subplots()
    ax.errorbar(r, v, yerr=e, fmt="o", ms=3, capsize=1.5, label="$V_P(R)$")
    power_line(ax, ds, r, v, "eta", -1.0, "C3", "η (log slope)")
    a = ds.attrs
    ax.plot([], [], " ", label=f"η_grid = {a['eta_grid']:.2f} [{a['eta_grid_low']:.2f}, {a['eta_grid_high']:.2f}]")
    ax.plot(r, v[0] * (r / r[0]) ** -2.0, ":", color="gray", lw=0.8, label=r"$R^{-2}$ (normal)")
    log_axes(ax)
    ax.set_xlabel("R [length]")
    ax.set_ylabel(f"$V_P(R)$ [({STRESS})$^2$]")
    ax.set_title(f"{title}\n({condition_label(ds)}, {ds.attrs['n_samples']} samples)", fontsize=8)
    ax.legend(fontsize=7)
