"""The exponents against system size: nu_block, eta_grid and the torque alpha
of every condition, with their intervals, against 1/sqrt(N) (proportional to 1/L), and a
weighted linear trend in 1/sqrt(N) extrapolated to the infinite cell: fitted where there
are three sizes or more; with two, the line through them (dotted: two sizes leave no
residual to judge the linear form by, so its extrapolation is an assumption)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from formats.tables import read_csv

PANELS = (("nu_block", r"$\nu$ (11, 12, 21, 22 block)", (1.0, 0.0)),
          ("eta_grid", r"$\eta_{\rm grid}$", (1.0, 2.0)),
          ("torque_alpha", r"torque $\alpha$ of $\mathring{C}_{44} \sim k^{\alpha}$", ()))


def weighted_trend(x: np.ndarray, y: np.ndarray, sigma: np.ndarray) -> tuple[float, float, float]:
    """Weighted least-squares line y = a + b x (weights 1/sigma^2): (a, b, standard error of a)."""
    w = 1.0 / sigma**2
    design = np.column_stack([np.ones_like(x), x])
    normal = design.T @ (design * w[:, None])
    a, b = np.linalg.solve(normal, design.T @ (w * y))
    return float(a), float(b), float(np.sqrt(np.linalg.inv(normal)[0, 0]))


def _rows(path: Path) -> dict[str, list[dict]]:
    table = read_csv(path)
    by_condition: dict[str, list[dict]] = {}
    for row in table:
        by_condition.setdefault(row["condition"], []).append(row)
    return {c: sorted(rows, key=lambda r: int(r["n_particles"])) for c, rows in by_condition.items()}


SIZE = (12, 3.8)
OPEN_BAR = 1.0  # drawn length of an interval's open end


def read(inputs: dict[str, Path], params: dict) -> dict:
    """``inputs["exponents"]``: exponents.csv (one row per condition and size)."""
    return {"conditions": _rows(inputs["exponents"])}


def draw(fig, data: dict) -> None:
    """Each exponent against 1/sqrt(N), per condition.  Intervals are the ensembles'
    bootstrap intervals; with three sizes or more the trend line weighs each size by the
    inverse square of its interval's half-width (a rough standard error), and its
    intercept at 1/sqrt(N) = 0 is given with that weighting's standard error; with two
    sizes the line through them is drawn dotted, its intercept marked as assumed."""
    conditions = data["conditions"]
    axes = fig.subplots(1, 3)
    sizes = sorted({int(r["n_particles"]) for rows in conditions.values() for r in rows})
    for ax, (name, label, references) in zip(axes, PANELS, strict=True):
        for (condition, rows), color in zip(conditions.items(), ("C0", "C1", "C2", "C3", "C4", "C5"), strict=False):
            rows = [r for r in rows if all(r.get(f"{name}{end}") not in (None, "") for end in ("", "_low", "_high"))]
            if name == "torque_alpha":  # without friction sigma_4 vanishes identically: its alpha is round-off
                rows = [r for r in rows if float(r.get("mu") or 0.0) > 0]
            at_bound = [r for r in rows if not np.isfinite(float(r[name]))]
            if at_bound:  # an estimate at the grid fit's search bound has no place on the axis: say so
                sizes_text = ", ".join(r["n_particles"] for r in at_bound)
                ax.text(0.02, 0.02 + 0.06 * len(ax.texts), f"{condition}: N = {sizes_text} at the fit's bound, "
                        "not drawn", transform=ax.transAxes, fontsize=6, color=color)
            rows = [r for r in rows if np.isfinite(float(r[name]))]
            if not rows:
                continue
            n = np.array([int(r["n_particles"]) for r in rows])
            value = np.array([float(r[name]) for r in rows])
            low, high = (np.array([float(r[f"{name}_{end}"]) for r in rows]) for end in ("low", "high"))
            x = n ** -0.5
            # a percentile interval may exclude its own estimate: bars from the estimate, clipped at 0;
            # an open end (a fit at its search bound) is drawn OPEN_BAR long with an arrowhead
            bars = [np.clip(value - low, 0, None), np.clip(high - value, 0, None)]
            bars = [np.where(np.isfinite(b), b, OPEN_BAR) for b in bars]
            ax.errorbar(x, value, yerr=bars, fmt="o", color=color, ms=4, capsize=2, label=condition)
            for end, sign, marker in ((low, -1, "v"), (high, 1, "^")):
                open_end = ~np.isfinite(end)
                ax.plot(x[open_end], value[open_end] + sign * OPEN_BAR, marker, color=color, ms=4)
            half = np.maximum((high - low) / 2, 1e-6)
            finite = np.isfinite(value) & np.isfinite(half)
            if finite.sum() >= 3:
                a, b, error = weighted_trend(x[finite], value[finite], half[finite])
                line = np.array([0.0, x.max()])
                ax.plot(line, a + b * line, "--", color=color, lw=0.8, label=f"  trend → {a:.2f} ± {error:.2f}")
            elif finite.sum() == 2:  # the line through both, extrapolated; nothing tests its linearity
                a, b, error = weighted_trend(x[finite], value[finite], half[finite])
                line = np.array([0.0, x.max()])
                ax.plot(line, a + b * line, ":", color=color, lw=0.8,
                        label=f"  2 sizes, linear → {a:.2f} ± {error:.2f} (assumed)")
        for reference in references:
            ax.axhline(reference, color="0.6", lw=0.6, ls=":")
        ax.set_xlim(left=-0.002)
        ax.set_xticks([0.0] + [m ** -0.5 for m in sizes], ["∞"] + [str(m) for m in sizes], fontsize=7)
        ax.set_xlabel(r"N (axis linear in $1/\sqrt{N} \propto 1/L$)")
        ax.set_ylabel(label)
        ax.legend(fontsize=6)
    axes[0].set_title("(a) pressure exponent ν", fontsize=9)
    axes[1].set_title("(b) variance exponent η", fontsize=9)
    axes[2].set_title("(c) torque exponent α (μ > 0 only)", fontsize=9)
