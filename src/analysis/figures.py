"""The paper's figures 1-9, drawn from packing, spectrum and ensemble files.

Each ``figN`` function takes input paths and an output stem and writes ``stem.pdf`` and
``stem.png`` (to temporary names, then renamed).  Axes carry units in the study's units
(lengths as the radii, stresses in force/length).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

from .fields import coarse_grained_fields  # noqa: E402
from .force_chains import force_chains  # noqa: E402
from .network import load_network  # noqa: E402
from .outputs import save_figure  # noqa: E402
from .spectrum import Spectrum  # noqa: E402
from .spectrum_file import complex_values  # noqa: E402

LABELS = [r"$\sigma_1$", r"$\sigma_2$", r"$\sigma_3$", r"$\sigma_4$"]
STRESS = "force/length"


def _open(path: Path) -> xr.Dataset:
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return ds.load()


def _log_axis(axis) -> None:
    """Ticks labelled at 1, 2, 5 x 10^n (a short log range has no decade to label)."""
    axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
    axis.set_minor_formatter(NullFormatter())


def _log_axes(ax) -> None:
    ax.set_xscale("log")
    ax.set_yscale("log")
    _log_axis(ax.xaxis)
    _log_axis(ax.yaxis)


def _condition(ds: xr.Dataset) -> str:
    a = ds.attrs
    return f"μ = {a.get('mu')}, model {a.get('model')}, {a.get('protocol')}, N = {a.get('n_particles')}"


def fig1_fields(spectrum_file: Path, cutoff: float, stem: Path) -> None:
    """Fig. 1: coarse-grained sigma_1..4(r), Eq. (gg), of one packing."""
    ds = _open(spectrum_file)
    spectrum = Spectrum(values=complex_values(ds), k=ds["kx"].values, box_length=float(ds.attrs["box_length"]))
    fields = coarse_grained_fields(spectrum, cutoff, grid_points=max(128, 4 * spectrum.n_max + 1))
    fig, axes = plt.subplots(2, 2, figsize=(7, 6.4), constrained_layout=True)
    extent = [0, spectrum.box_length, 0, spectrum.box_length]
    for a, ax in enumerate(axes.ravel()):
        image = ax.imshow(fields.values[a].T, origin="lower", extent=extent, cmap="RdBu_r")
        ax.set_title(f"{LABELS[a]}(r), $r_c$ = {cutoff:g}")
        ax.set_xlabel("x [length]")
        ax.set_ylabel("y [length]")
        fig.colorbar(image, ax=ax, label=f"{LABELS[a]} [{STRESS}]", shrink=0.85)
    fig.suptitle(f"Coarse-grained stress fields ({_condition(ds)}, seed {ds.attrs.get('seed')})", fontsize=9)
    save_figure(fig, stem)


def _matrix_figure(ds: xr.Dataset, name: str, title: str, stem: Path, scale4: float = 3.0) -> None:
    values = ds[name].values.copy()
    factors = np.array([1.0, 1.0, 1.0, scale4])
    values *= factors[:, None, None, None] * factors[None, :, None, None]  # sigma4 x 3, as the paper
    k = ds["kx"].values
    limit = float(np.percentile(np.abs(values), 99.5))
    fig, axes = plt.subplots(4, 4, figsize=(8, 8), constrained_layout=True)
    for a in range(4):
        for b in range(4):
            ax = axes[a, b]
            image = ax.imshow(values[a, b].T, origin="lower", extent=[k[0], k[-1], k[0], k[-1]],
                              cmap="RdBu_r", vmin=-limit, vmax=limit)
            ax.set_title(f"{a + 1}{b + 1}", fontsize=8)
            ax.tick_params(labelsize=6)
            if a == 3:
                ax.set_xlabel(r"$k_x$ [1/length]", fontsize=7)
            if b == 0:
                ax.set_ylabel(r"$k_y$ [1/length]", fontsize=7)
    fig.colorbar(image, ax=axes, shrink=0.6, label=f"C [{ds[name].attrs['units']}] (entries with σ4 × {scale4:g})")
    fig.suptitle(f"{title} ({_condition(ds)}, {ds.attrs['n_samples']} samples)", fontsize=9)
    save_figure(fig, stem)


def fig2_cartesian_matrix(ensemble: Path, stem: Path) -> None:
    """Fig. 2: the Cartesian matrix C_ab(k), Eq. (fourcarcor)."""
    _matrix_figure(_open(ensemble), "C_cartesian", "Cartesian stress autocorrelation $C_{ab}(\\mathbf{k})$", stem)


def fig3_radial_matrix(ensemble: Path, stem: Path) -> None:
    """Fig. 3: the radial matrix, Eq. (fourier:radial:corr)."""
    _matrix_figure(_open(ensemble), "C_radial", "radial stress autocorrelation $\\mathring{C}_{ab}(\\mathbf{k})$", stem)


def fig4_off_diagonal(ensemble: Path, stem: Path) -> None:
    """Fig. 4: shell-averaged off-diagonal entries, which Eq. (axial3) says vanish."""
    ds = _open(ensemble)
    k = ds["shell_k"].values
    c, e = ds["C_radial_shell"].values, ds["C_radial_shell_error"].values
    fig, ax = plt.subplots(figsize=(5, 3.6), constrained_layout=True)
    scale = c[0, 0]
    # under balance (Eq. mech) the four coincide; distinct markers show that they do
    for (a, b), style in zip(((0, 2), (0, 3), (1, 2), (1, 3)), ("o-", "s--", "^:", "x-."), strict=True):
        ax.errorbar(k, c[a, b] / scale, yerr=e[a, b] / scale, fmt=style, ms=4, capsize=2, mfc="none",
                    label=f"$\\mathring{{C}}_{{{a + 1}{b + 1}}}$")
    ax.axhline(0, color="gray", lw=0.5)
    ax.set_xscale("log")
    _log_axis(ax.xaxis)
    ax.set_xlabel("k [1/length]")
    ax.set_ylabel(r"shell average / $\mathring{C}_{11}$")
    ax.set_title(f"Off-diagonal radial correlations, relative to the pressure's\n({_condition(ds)}, "
                 f"{ds.attrs['n_samples']} samples; error bars: standard errors)", fontsize=8)
    ax.legend(fontsize=7)
    save_figure(fig, stem)


def _power_line(ax, ds: xr.Dataset, k: np.ndarray, y: np.ndarray, name: str, sign: float, color, label: str) -> None:
    lo, hi = ds.attrs[f"{name}_window"]
    inside = (k >= lo) & (k <= hi) & (y > 0)
    if inside.sum() < 2:
        return
    value = ds.attrs[name]
    amplitude = np.exp(np.mean(np.log(y[inside]) - sign * value * np.log(k[inside])))
    x = np.geomspace(lo, hi, 20)
    ax.plot(x, amplitude * x ** (sign * value), "-", color=color, lw=1,
            label=f"{label} = {value:.2f} [{ds.attrs[name + '_low']:.2f}, {ds.attrs[name + '_high']:.2f}]")


def fig5_pressure_torque(ensembles: dict[str, Path], stem: Path) -> None:
    """Fig. 5: (a) C_ring_11(k) for mu = 1 models A, B and mu = 0, with k^-1 and the fits;
    (b) the torque autocorrelation C_ring_44(k) (= C_ring_33 under balance, Eq. axial3)."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.8), constrained_layout=True)
    markers = {"frictional": "s", "frictional_B": "o", "frictionless": "^"}
    for (role, path), color in zip(ensembles.items(), ("C0", "C1", "C2"), strict=True):
        ds = _open(path)
        k = ds["shell_k"].values
        c, e = ds["C_radial_shell"].values[0, 0], ds["C_radial_shell_error"].values[0, 0]
        left.errorbar(k, c, yerr=e, fmt=markers[role], ms=3, color=color, capsize=1.5, label=_condition(ds))
        _power_line(left, ds, k, c, "nu", -1.0, color, "ν")
        if role == "frictional":
            anchor = c[0] * k[0]
            left.plot(k, anchor / k, "k--", lw=0.8, label=r"$k^{-1}$")
            t, te = ds["C_radial_shell"].values[3, 3], ds["C_radial_shell_error"].values[3, 3]
            right.errorbar(k, t, yerr=te, fmt="s", ms=3, color=color, capsize=1.5, label=_condition(ds))
            _power_line(right, ds, k, t, "torque_alpha", 1.0, color, "α")
    for ax in (left, right):
        _log_axes(ax)
        ax.set_xlabel("k [1/length]")
        ax.legend(fontsize=6)
    left.set_ylabel(r"$\mathring{C}_{11}(k)$ [" + f"{STRESS}]$^2$ length$^2$")
    left.set_title("(a) pressure autocorrelation", fontsize=9)
    right.set_ylabel(r"$\mathring{C}_{44}(k)$ [" + f"{STRESS}]$^2$ length$^2$")
    right.set_title("(b) torque-density autocorrelation", fontsize=9)
    save_figure(fig, stem)


def _variance_figure(ensemble: Path, stem: Path, title: str) -> None:
    ds = _open(ensemble)
    r, v, e = ds["radius"].values, ds["V_P"].values, ds["V_P_error"].values
    fig, ax = plt.subplots(figsize=(4.8, 3.6), constrained_layout=True)
    ax.errorbar(r, v, yerr=e, fmt="o", ms=3, capsize=1.5, label="$V_P(R)$")
    _power_line(ax, ds, r, v, "eta", -1.0, "C3", "η")
    ax.plot(r, v[0] * (r / r[0]) ** -2.0, ":", color="gray", lw=0.8, label=r"$R^{-2}$ (normal)")
    _log_axes(ax)
    ax.set_xlabel("R [length]")
    ax.set_ylabel(f"$V_P(R)$ [({STRESS})$^2$]")
    ax.set_title(f"{title}\n({_condition(ds)}, {ds.attrs['n_samples']} samples)", fontsize=8)
    ax.legend(fontsize=7)
    save_figure(fig, stem)


def fig6_variance_frictional(ensemble: Path, stem: Path) -> None:
    """Fig. 6: V_P(R), Eq. (eqvar), with friction."""
    _variance_figure(ensemble, stem, "Pressure variance on circles, with friction")


def fig7_variance_frictionless(ensemble: Path, stem: Path) -> None:
    """Fig. 7: V_P(R) without friction."""
    _variance_figure(ensemble, stem, "Pressure variance on circles, without friction")


def _chains_panel(ax, packing: Path, title: str) -> None:
    network = load_network(packing)
    chains = force_chains(network)
    with xr.open_dataset(packing, engine="netcdf4") as ds:
        attrs = dict(ds.attrs)
    widths = 0.4 + 1.6 * chains.magnitude / chains.magnitude.max()
    segments = np.stack([chains.start, chains.end], axis=1)
    ax.add_collection(LineCollection(segments, linewidths=widths, colors="k"))
    ax.set_xlim(0, network.box_length)
    ax.set_ylim(0, network.box_length)
    ax.set_aspect("equal")
    ax.set_xlabel("x [length]")
    ax.set_ylabel("y [length]")
    ax.set_title(f"{title}\nμ = {attrs.get('mu')}, {attrs.get('protocol')}, N = {network.n_particles}: "
                 f"{100 * chains.fraction:.0f}% of contacts with $f \\geq \\langle f \\rangle$", fontsize=8)


def fig8_force_chains(frictional: Path, frictionless: Path, stem: Path) -> None:
    """Fig. 8: force chains (contacts with |F| >= mean), (a) mu = 1, (b) mu = 0."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.8), constrained_layout=True)
    _chains_panel(axes[0], frictional, "(a) with friction")
    _chains_panel(axes[1], frictionless, "(b) without friction")
    save_figure(fig, stem)


def fig9_switch_protocol(packing: Path, ensemble: Path, stem: Path) -> None:
    """Fig. 9: friction-switch protocol, (a) force chains, (b) C_ring_11(k)."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 4.2), constrained_layout=True)
    _chains_panel(left, packing, "(a) friction switched on at jamming")
    ds = _open(ensemble)
    k = ds["shell_k"].values
    c, e = ds["C_radial_shell"].values[0, 0], ds["C_radial_shell_error"].values[0, 0]
    right.errorbar(k, c, yerr=e, fmt="o", ms=3, capsize=1.5, label=_condition(ds))
    _power_line(right, ds, k, c, "nu", -1.0, "C3", "ν")
    _log_axes(right)
    right.set_xlabel("k [1/length]")
    right.set_ylabel(r"$\mathring{C}_{11}(k)$ [" + f"{STRESS}]$^2$ length$^2$")
    right.set_title("(b) pressure autocorrelation", fontsize=9)
    right.legend(fontsize=7)
    save_figure(fig, stem)


def _trace(packing: Path) -> tuple[dict, dict[str, np.ndarray]]:
    with xr.open_dataset(packing, engine="netcdf4") as ds:
        columns = {name[len("trace_"):]: ds[name].values for name in ds.data_vars if name.startswith("trace_")}
        return dict(ds.attrs), columns


def protocol_trace(packings: dict[str, Path], stem: Path) -> None:
    """P(phi) and z(phi) along the jamming protocol (the packing files' trace), one line
    per packing: the relaxed states kept (solid), the compression stages (dots), the
    states a rollback undid (x), the friction switch (star)."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.8), constrained_layout=True)
    for (label, path), color in zip(packings.items(), ("C0", "C1", "C2", "C3", "C4", "C5"), strict=False):
        attrs, t = _trace(path)
        n, kind = attrs["n_particles"], t["kind"].astype(str)
        z = 2.0 * t["contacts"] / n
        relaxed = np.isin(kind, ("relax", "final", "rollback", "switch"))
        undone = np.zeros(len(kind), dtype=bool)
        undone[np.nonzero(kind == "rollback")[0] - 1] = True  # the relax right before a rollback
        kept = relaxed & ~undone & (kind != "rollback")
        for ax, y in ((left, t["pressure"]), (right, z)):
            ax.plot(t["packing_fraction"][kept], y[kept], "-", color=color, lw=1,
                    label=f"{label} (μ = {attrs['mu']:g}, {attrs['protocol']})")
            ax.plot(t["packing_fraction"][kind == "compress"], y[kind == "compress"], ".", color=color, ms=2)
            ax.plot(t["packing_fraction"][undone], y[undone], "x", color=color, ms=4)
            ax.plot(t["packing_fraction"][kind == "switch"], y[kind == "switch"], "*", color=color, ms=9)
    left.set_yscale("symlog", linthresh=1e-3)
    left.axhline(attrs["target_pressure"], color="0.5", lw=0.6, ls="--")
    left.set_ylabel("P [force/length] (symlog)")
    right.set_ylabel("z = 2 contacts / N (rattlers included)")
    for ax in (left, right):
        ax.set_xlabel(r"packing fraction $\phi$")
    left.legend(fontsize=6)
    left.set_title("(a) pressure along the protocol", fontsize=9)
    right.set_title("(b) coordination along the protocol", fontsize=9)
    save_figure(fig, stem)
