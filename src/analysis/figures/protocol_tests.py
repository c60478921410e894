"""C_ring_11(k) / <P>^2 of each test of a protocol choice the paper leaves open beside the
condition it varies (claims.md, "What could make ν ≈ 1"), with k^-1 for comparison; over
the ensemble's mean pressure squared, so that a test at another target pressure is drawn
on the same scale."""

from __future__ import annotations

from pathlib import Path

from formats.ensemble import read_ensemble

from .common import log_axes, power_line

SIZE = (6.5, 4.5)


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs``: ``test_<condition>`` and ``reference_<condition>`` ensemble files, the
    reference of each test being the role condition it varies at its N."""
    tests = {name[len("test_"):]: read_ensemble(path) for name, path in inputs.items() if name.startswith("test_")}
    references = {}
    for name, path in inputs.items():
        if name.startswith("reference_"):
            ds = read_ensemble(path)
            references.setdefault((ds.attrs["n_particles"], str(path)), ds)
    return {"tests": tests, "references": list(references.values())}


def draw(fig, data: dict) -> None:
    """One panel: each reference in black with its fit over the ν window and k^-1, each test
    in colour with its fit; errors are standard errors over samples."""
    ax = fig.subplots()

    def scaled(ds):
        scale = float(ds.attrs["pressure_mean"]) ** 2
        return (ds["shell_k"].values, ds["C_radial_shell"].values[0, 0] / scale,
                ds["C_radial_shell_error"].values[0, 0] / scale)

    for ds in data["references"]:
        k, c, e = scaled(ds)
        ax.errorbar(k, c, yerr=e, fmt="s", ms=3, color="k", capsize=1.5, label=f"reference, N = {ds.attrs['n_particles']}")
        power_line(ax, ds, k, c, "nu", -1.0, "k", "ν (reference)")
        ax.plot(k, c[0] * k[0] / k, "k--", lw=0.8, label=r"$k^{-1}$")
    for (name, ds), color in zip(data["tests"].items(), [f"C{i}" for i in range(10)] * 10, strict=False):
        k, c, e = scaled(ds)
        ax.errorbar(k, c, yerr=e, fmt="o", ms=2.5, color=color, capsize=1.2, label=name)
        power_line(ax, ds, k, c, "nu", -1.0, color, f"ν ({name})")
    log_axes(ax)
    ax.set_xlabel("k [1/length]")
    ax.set_ylabel(r"$\mathring{C}_{11}(k)\,/\,\langle P\rangle^2$ [length$^2$]")
    ax.set_title("The protocol's unstated choices: pressure autocorrelation over the mean pressure squared",
                 fontsize=8)
    ax.legend(fontsize=5, ncol=2)
