"""Study tables: one row per packing, one row per ensemble, and the paper's claims beside
what a run measured."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import numpy as np
import xarray as xr

from engine.state import UNRECORDED
from formats.ensemble import read_ensemble
from formats.netcdf import read_attributes
from formats.packing import read_packing
from formats.structure import read_structure_file
from formats.tables import read_csv, write_csv, write_text

from .fits import paired_exponent_difference, paired_mean_difference
from .low_k import (
    MIN_BAND_SHELLS,
    MIN_TREND_SHELLS,
    ShellRows,
    compared_at,
    excess_reading,
    lowest_shells_excess,
    shell_over_band_trend,
    shell_rows,
    shells_below,
    shells_in_band,
    size_comparison,
    trend_band,
    unmeasurable,
)
from .packing_checks import final_state, packing_problems
from .packing_stats import LITERATURE, mean_interval, packing_statistics
from .structure import last_dilute_state, low_k_log_by_seed
from .verdicts import (
    AT_EDGE,
    CONTRADICTED,
    NOT_YET,
    SMALLEST_ANOMALY,
    SUPPORTED,
    UNDECIDED,
    Verdict,
    difference,
    dilute_density_excess,
    exponent_near,
    identity_violations,
    leaves_nu_unchanged,
    paper_verdicts,
)

# the claim of a seed-paired row: a choice does not move nu by the margin of its test
# (analysis.verdicts.leaves_nu_unchanged) or more
UNMOVED = f"does not move {{quantity}} by {SMALLEST_ANOMALY:g} or more"


PACKING_COLUMNS = ["path", "mu", "model", "protocol", "rolling", "final_state", "n_particles", "seed", "pressure",
                   "packing_fraction", "jamming_packing_fraction", "switch_packing_fraction", "max_force_residual",
                   "max_torque_residual", "n_contacts", "z", "z_no_rattlers", "rattler_fraction", "sliding_fraction",
                   "compression_cycles", "md_steps", "wall_seconds", "engine_code", "checks", "spectrum"]
# checks: analysis.packing_checks ("ok" or the problems; a packing taken as relaxed is not
# held to the balance tolerance, its residuals stand in their columns); engine_code: the file's engine_code_digest
STATISTICS = [("jamming_packing_fraction", "φ_J (first jammed state kept)"), ("packing_fraction", "φ at the target"),
              ("z", "z (all disks)"), ("z_no_rattlers", "z without rattlers"), ("rattler_fraction", "rattlers"),
              ("sliding_fraction", "sliding contacts"), ("max_force_residual", r"max \|F_i\| / mean contact force"),
              ("md_steps", "MD steps"), ("wall_seconds", "wall time [s]")]
# the statistics not printed to fixed decimals (analysis.summary.packing_statistics_lines)
SIGNIFICANT = {"max_force_residual": ".2g", "md_steps": ".3g", "wall_seconds": ".3g"}
EXPONENT_COLUMNS = ["mu", "model", "protocol", "n_particles", "n_samples", "nu", "nu_low", "nu_high",
                    "nu_block", "nu_block_low", "nu_block_high", "eta", "eta_low", "eta_high",
                    "torque_alpha", "torque_alpha_low", "torque_alpha_high", "nu_plus_eta",
                    "nu_variance", "nu_variance_low", "nu_variance_high", "eta_grid", "eta_grid_low", "eta_grid_high",
                    "nu_plus_eta_grid", "nu_plus_eta_grid_low", "nu_plus_eta_grid_high", "mean_pressure_variance",
                    "nu_shells", "nu_window", "nu_points", "eta_window_fraction", "eta_window", "eta_points",
                    "condition", "ensemble"]
WINDOW_COLUMNS = ("nu_shells", "nu_window", "eta_window_fraction", "eta_window")  # [first, last] pairs


def _window_text(window) -> str:
    """A [first, last] window as "first-last" (shells: integers; k in 1/length, R in length)."""
    if window is None:
        return ""
    return "-".join(f"{float(end):.4g}" for end in np.atleast_1d(window))


def packings_table(packings: Iterable[tuple[str, str]], out: Path, root: Path = Path(".")) -> None:
    """``packings``: (packing path, spectrum path) pairs relative to ``root``."""
    rows = []
    for packing, spectrum in packings:
        ds = read_packing(root / packing)
        attrs, sizes = dict(ds.attrs), dict(ds.sizes)
        problems = packing_problems(ds)
        rows.append(packing_statistics(ds) | {"checks": "; ".join(problems) if problems else "ok",
                     "path": packing, "mu": attrs["mu"], "model": attrs["model"], "protocol": attrs["protocol"],
                     "rolling": attrs["engine_rolling"], "final_state": final_state(attrs),
                     "n_particles": sizes["particle"], "seed": attrs["seed"], "pressure": attrs["pressure"],
                     "packing_fraction": attrs["packing_fraction"], "max_force_residual": attrs["max_force_residual"],
                     "max_torque_residual": attrs["max_torque_residual"], "n_contacts": sizes["contact"],
                     "spectrum": spectrum, "engine_code": attrs.get("engine_code_digest", UNRECORDED),
                     **{name: attrs.get(name) for name in ("jamming_packing_fraction", "switch_packing_fraction",
                                                          "compression_cycles", "md_steps", "wall_seconds")}})
    write_csv(rows, PACKING_COLUMNS, out)


def exponents_table(ensembles: Iterable[tuple[str, str]], out: Path, root: Path = Path(".")) -> None:
    """``ensembles``: (condition name, ensemble path) pairs."""
    rows = []
    for condition, path in ensembles:
        attrs = read_attributes(root / path)  # the fits are global attributes
        row = {name: attrs.get(name) for name in EXPONENT_COLUMNS}
        row.update({name: _window_text(attrs.get(name)) for name in WINDOW_COLUMNS})
        row.update(condition=condition, ensemble=path)
        rows.append(row)
    write_csv(rows, EXPONENT_COLUMNS, out)


# the per-sample shell rows, the fit window and the symbol of each exponent a seed-paired
# contrast can take: nu_block from the 11, 12, 21, 22 block, nu from C_ring_11 alone (the
# paper's own quantity; the two are one number in balanced samples, Eq. mech)
PAIRED_ROWS = {"nu_block": ("C_pressure_block_per_sample", "nu_block_window", "ν_block"),
               "nu": ("C11_radial_per_sample", "nu_window", "ν of C̊₁₁")}


def paired_nu_difference(first: xr.Dataset, second: xr.Dataset, confidence: float, resamples: int,
                         exponent: str = "nu_block") -> tuple[float, float, float, int, float, float] | None:
    """``exponent`` (nu_block or nu, :data:`PAIRED_ROWS`) of first minus that of second,
    seed-paired over the seeds both ensembles hold (conditions that share seeds share
    their start states: the friction switch against the standard protocol, one rolling law
    against the other), with its bootstrap interval, the number of pairs and the
    interval's ends' Monte Carlo errors, (value, low, high, pairs, low_mc, high_mc); None
    where the ensembles lack per-sample rows or share fewer than 2 seeds."""
    name, window, _ = PAIRED_ROWS[exponent]
    if name not in first or name not in second:
        return None
    seeds_a, seeds_b = list(first["sample_seed"].values), list(second["sample_seed"].values)
    common = sorted((set(seeds_a) & set(seeds_b)) - {-1})
    if len(common) < 2:
        return None
    rows_a = first[name].values[[seeds_a.index(s) for s in common]]
    rows_b = second[name].values[[seeds_b.index(s) for s in common]]
    value, low, high, low_mc, high_mc = paired_exponent_difference(
        (first["shell_k"].values, rows_a, tuple(first.attrs[window])),
        (second["shell_k"].values, rows_b, tuple(second.attrs[window])),
        confidence=confidence, resamples=resamples)
    return value, low, high, len(common), low_mc, high_mc


def rolling_sensitivity_lines(sensitivity: dict[str, tuple[xr.Dataset, xr.Dataset, str]], confidence: float,
                              resamples: int) -> list[str]:
    """Markdown: for each condition that differs from a role's condition only in its
    rolling convention (``sensitivity``: condition -> (its ensemble, that condition's
    ensemble at the same N, that condition's name), as read), whether the convention changes
    nu_block (analysis.verdicts.convention_insensitive), with the unpaired difference of
    the two whole ensembles beside it."""
    lines = ["", "## Sensitivity: the rolling convention", "",
             "The paper writes the tangential velocity and torques with the lever |r_ij|/2 on both grains "
             "(Eq. rotation) but says it ran LAMMPS/LIGGGHTS, whose granular pair styles use R_i ω_i + R_j ω_j and "
             "the levers R_i, R_j (`rolling: radius_weighted`). Each row compares one such condition with the "
             "condition it differs from in that alone, paired by seed (a seed fixes the initial placement of the "
             "disks; the compression from φ = 0.30 may decorrelate the pairs, so the pairing removes what it "
             "can, and the unpaired difference of the whole ensembles is given too).", "",
             "| claim | measured | test | verdict | reason |", "|---|---|---|---|---|"]
    for condition, (changed, standard, reference) in sensitivity.items():
        n = int(changed.attrs["n_particles"])
        claim = f"the rolling convention {UNMOVED.format(quantity='ν')}: {condition} against {reference}, N = {n}"
        lines.append(_nu_change_row(claim, "the convention", (condition, changed), (reference, standard),
                                    confidence, resamples))
    return lines


def _redraw_row(claim: str, lacking: str) -> str:
    """A claims row without a verdict: an ensemble lacks ``lacking`` (made by an older
    analysis)."""
    return f"| {claim} | an ensemble lacks {lacking} (made by an older analysis): redraw it | — | — | — |"


def _nu_change_row(claim: str, subject: str, changed: tuple[str, xr.Dataset], standard: tuple[str, xr.Dataset],
                   confidence: float, resamples: int, exponent: str = "nu_block") -> str:
    """A claims row: ``subject`` does not move ``exponent`` (nu_block or nu,
    :data:`PAIRED_ROWS`) by SMALLEST_ANOMALY or more (analysis.verdicts.leaves_nu_unchanged),
    the (name, ensemble) ``changed`` seed-paired with ``standard``, with the unpaired
    difference of the whole ensembles and each ensemble's own verdict on ν ≈ 1 for that
    exponent beside it."""
    (condition, a), (reference, b) = changed, standard
    rows, _, symbol = PAIRED_ROWS[exponent]
    if rows not in a or rows not in b:
        return _redraw_row(claim, f"`{rows}`")
    contrast = paired_nu_difference(a, b, confidence, resamples, exponent)
    if contrast is None:
        return f"| {claim} | no seed the two ensembles share | — | — | — |"
    near_one = "; ".join(f"{exponent_near(dict(ds.attrs), exponent, symbol, 1.0, '').verdict} ({name}, "
                         f"{int(ds.attrs['n_samples'])} samples)" for name, ds in ((reference, b), (condition, a)))
    anomaly = f"own verdicts on {symbol} ≈ 1: {near_one}"
    v = leaves_nu_unchanged(contrast, claim, anomaly, subject, symbol)
    unpaired = difference(dict(a.attrs), dict(b.attrs), exponent, symbol, claim, 1.0).statistic
    return f"| {v.claim} | {v.statistic}; unpaired: {unpaired} | {v.test} | **{v.verdict}** | {v.reason} |"


def _eta_near_one_row(claim: str, a: xr.Dataset, standard: tuple[str, xr.Dataset]) -> str:
    """A claims row: the test ensemble's own verdict on the paper's η ≈ 1 (Fig. 6), by
    η_grid as the main table decides it (analysis.verdicts.exponent_near), with the paper's
    estimator (the log slope of V_P, its k = 0 term included) and its verdict, and the
    reference's η_grid verdict, beside it: ``a`` the test's ensemble, ``standard`` the
    (name, ensemble) of the condition it varies."""
    reference, b = standard
    missing = sorted({name for ds in (a, b) for name in ("eta", "eta_grid") if name not in ds.attrs})
    if missing:
        return _redraw_row(claim, ", ".join(missing))

    def near_one(ds: xr.Dataset, name: str, symbol: str) -> Verdict:
        return exponent_near(dict(ds.attrs), name, symbol, 1.0, claim)

    v = near_one(a, "eta_grid", "η_grid")
    paper = near_one(a, "eta", "η")
    standard_verdict = near_one(b, "eta_grid", "η_grid")
    statistic = (f"{v.statistic}; the paper's η (V_P with k = 0): {paper.statistic}, {paper.verdict}; "
                 f"{reference}: {standard_verdict.statistic}, {standard_verdict.verdict}")
    return f"| {v.claim} | {statistic} | {v.test} | **{v.verdict}** | {v.reason} |"


def low_k_ratio(changed: xr.Dataset, reference: xr.Dataset, shells: int = 2) -> tuple[float, float]:
    """The mean C_ring_11 / <P>^2 over the lowest ``shells`` shells of ``changed`` over the
    same of ``reference`` [1], with its standard error (errors of the two independent
    ensembles, each from its shells' standard errors).  Over <P>^2 (the ensemble's
    pressure_mean), so that a test at another target pressure compares the fluctuations'
    size relative to the mean stress, not the stress scale."""
    def mean_and_error(ds: xr.Dataset) -> tuple[float, float]:
        scale = float(ds.attrs["pressure_mean"]) ** 2
        c = ds["C_radial_shell"].values[0, 0, :shells] / scale
        e = ds["C_radial_shell_error"].values[0, 0, :shells] / scale
        return float(np.mean(c)), float(np.sqrt(np.sum(e**2)) / len(c))

    (a, ea), (b, eb) = mean_and_error(changed), mean_and_error(reference)
    ratio = a / b
    return ratio, ratio * float(np.hypot(ea / a, eb / b))


def protocol_test_lines(tests: dict[str, tuple[xr.Dataset, xr.Dataset, str, str]], confidence: float,
                        resamples: int) -> list[str]:
    """Markdown: "What could make ν ≈ 1": for each test of a protocol choice the paper
    leaves open (``tests``: condition -> (its ensemble, the role condition's ensemble at
    the same N, that condition's name, the choice in words)), whether the choice moves
    nu_block by half the paper's nu or more, seed-paired, with the low-k C_ring_11 ratio, the
    spread of the samples' pressures and the balance of the test ensemble beside it; then
    the same for nu of C_ring_11, the paper's own quantity and the one residual forces
    steepen (Eq. div), which the block does not see (one number with nu_block in balanced
    packings, Eq. mech); then the test's own verdict on the paper's eta ~ 1 (Fig. 6)."""
    lines = ["", "## What could make ν ≈ 1: the protocol's unstated choices", "",
             "Each test changes one choice the paper leaves open and is seed-paired with the condition it "
             "varies (the same seeds: the same start states, unless the test changes the start). A verdict "
             f"'supported' says the choice does not move ν by {SMALLEST_ANOMALY:g} or more (the paired interval "
             f"excludes any change of {SMALLEST_ANOMALY:g}, half the paper's ν; a smaller change may still be "
             f"significant, and the reason says so); 'contradicted' says it moves ν by {SMALLEST_ANOMALY:g} or more. "
             f"Each ensemble's own verdict on ν ≈ 1 (its interval within {SMALLEST_ANOMALY:g} of 1) is in the "
             "measured column; "
             "the packing statistics and the diagnostics below list the "
             "tests too. The spectra of packings taken as relaxed (final_state: as_relaxed) are of the contact "
             "stress as it is (Eq. hardy, without a kinetic part), their residual forces included; the "
             "residual-force column gives the part of C̊₁₁ those forces make, from Eq. (div). The block does not "
             "see residual forces, C̊₁₁ does: each test has a second row for ν of C̊₁₁, the paper's quantity, which "
             "in balanced packings is one number with ν_block (Eq. mech). A third row gives the test's own "
             "verdict on the paper's η ≈ 1, by η_grid as in the main table: there 'supported' says the choice "
             "brings the paper's anomaly of η, 'contradicted' that it does not. Beside it is the paper's "
             "estimator (the log slope of V_P with its k = 0 term, a floor that the spread of the samples' "
             "pressures raises, which lowers η).", "",
             "| claim | measured | test | verdict | reason |", "|---|---|---|---|---|"]
    extra = ["", "| test | choice | N | ν_block | ν of C̊₁₁ | low-k C̊₁₁/⟨P⟩² over the reference's (shells 1–2) | "
             "residual-force term / C̊₁₁ (shells 1–2) | P spread | "
             r"balance: max \|C̊₁₁ − C̊₁₂\| / C̊₁₁ over the ν window |", "|---|---|---|---|---|---|---|---|---|"]
    for condition, (changed, standard, reference, choice) in tests.items():
        n = int(changed.attrs["n_particles"])
        for exponent, quantity in (("nu_block", "ν"), ("nu", "ν of C̊₁₁")):
            claim = f"{choice} {UNMOVED.format(quantity=quantity)}: {condition} against {reference}, N = {n}"
            lines.append(_nu_change_row(claim, "the choice", (condition, changed), (reference, standard),
                                        confidence, resamples, exponent))
        lines.append(_eta_near_one_row(f"η ≈ 1 with friction (Fig. 6), with {choice}: {condition}, N = {n}",
                                       changed, (reference, standard)))
        a = changed.attrs
        ratio, error = low_k_ratio(changed, standard)
        residual = float(np.mean(changed["C11_residual_force_shell"].values[:2]
                                 / changed["C_radial_shell"].values[0, 0, :2]))
        extra.append(f"| {condition} | {choice} | {n} | {a['nu_block']:.2f} [{a['nu_block_low']:.2f}, "
                     f"{a['nu_block_high']:.2f}] | {a['nu']:.2f} [{a['nu_low']:.2f}, {a['nu_high']:.2f}] | "
                     f"{ratio:.2f} ± {error:.2f} | {residual:.2g} | "
                     f"{100 * a['pressure_spread']:.2f} % | {a['balance_max_relative']:.2g} |")
    return lines + extra


def _shells_below_text(r: ShellRows, small: ShellRows, n_small: int, confidence: float, resamples: int) -> str:
    """The largest box's shells below k0 = the smaller box's shell-1 k: each over the trend
    on the smaller box's trend band (like for like with that box's excess), then together
    over the trend of the rest of the nu window."""
    k0 = small.shell_k[0]
    band = trend_band(small)
    b = shells_below(r, k0)
    held = shells_in_band(r, band)
    if held < MIN_BAND_SHELLS:
        return (f"{'shell 1' if b == 1 else f'shells 1–{b}'} below k₀ = {k0:.3g}; N = {n_small}'s trend band "
                f"(k = {band[0]:.3g}–{band[1]:.3g}) holds {held} of N = {r.n_particles}'s shells, too few for a trend "
                f"(the previous column has shell 1 over this box's own)")
    each = "; ".join(f"shell {i} (k = {r.shell_k[i - 1]:.3g}) "
                     f"{shell_over_band_trend(r, i, band, confidence, resamples).text()}" for i in range(1, b + 1))
    capped = min(b, r.window - MIN_TREND_SHELLS)
    together = (f"; shells 1–{capped} over the trend of {capped + 1}–{r.window}: "
                f"{lowest_shells_excess(r, capped, confidence, resamples).text()}" if capped > 1 else "")
    return (f"below k₀ = {k0:.3g}, each over the trend on k = {band[0]:.3g}–{band[1]:.3g} (N = {n_small}'s shells "
            f"2–{small.window}): {each}{together}")


def low_k_excess_lines(by_size: dict[str, dict[int, xr.Dataset]], confidence: float, resamples: int) -> list[str]:
    """Markdown: where the low-k excess sits (analysis.low_k), for each condition
    (``by_size``: condition -> {N: its ensemble}): per N, shell 1 over the trend of the
    other shells of the nu window, and at the largest N the shells below the smaller
    boxes' lowest k over the trend of the rest; then the largest N against each smaller
    one at the smaller box's lowest k."""
    pct = f"{100 * confidence:.0f} %"
    lines = ["", "## Where the low-k excess sits", "",
             "C̊ here is the 11, 12, 21, 22 block (as ν_block) over ⟨P⟩², per shell, each excess measured against "
             "a power law fitted on other shells of the same box (1 for any power law, whatever its ν). 'Shell 1 over "
             "the trend': shell 1 over the power law of shells 2–m of the ν window, extrapolated. At the largest N, "
             "each shell below k₀ (the smaller boxes' lowest shell-mean k) over the power law on the k band of that "
             "smaller box's shells 2–m (like for like with its excess), then those shells together over the trend of "
             "the rest of the ν window. Then, against each smaller box at k₀ = its shell-1 k: its excess e "
             "(its shell 1 over its trend) and the largest box's C̊ at k₀ (interpolated between its shells) over its "
             "own power law on the smaller box's trend band, X. An excess that stays at k₀ gives X = e > 1, one "
             "that moves with the box X = 1 < e; no reading unless e is significantly above 1. "
             f"Intervals: {pct} bootstrap over samples, the ensembles resampled independently (docs/verdicts.md).",
             "", "| condition | N | shell 1: k, C̊/⟨P⟩² | shell 1 over the trend of shells 2–m | "
             "the shells below k₀ over the trend |", "|---|---|---|---|---|"]
    pairs = ["", "| condition | N against N | k₀ (trend band) | smaller box: shell 1 over its trend, e | "
             "largest box at k₀ over its trend, X | X / e | reading |", "|---|---|---|---|---|---|---|"]
    for condition, sizes in by_size.items():
        rows = {n: shell_rows(ds) for n, ds in sorted(sizes.items())}
        largest = max(rows)
        measurable = {n: r for n, r in rows.items() if n != largest and not unmeasurable(r)}
        reach = min(measurable, key=lambda n: measurable[n].shell_k[0], default=None)  # the smallest k0
        for n, r in rows.items():
            problem = unmeasurable(r)
            if problem:
                lines.append(f"| {condition} | {n} | — | not measured: {problem} | — |")
                continue
            first = lowest_shells_excess(r, 1, confidence, resamples)
            below = "—"
            if n == largest and reach is not None:
                below = _shells_below_text(r, measurable[reach], reach, confidence, resamples)
            lines.append(f"| {condition} | {n} | {r.shell_k[0]:.3g}, {r.rows[:, 0].mean():.3g} | "
                         f"{first.text()} (m = {r.window}) | {below} |")
        for n, small in rows.items():
            if n == largest:
                continue
            problem = compared_at(rows[largest], small)
            if problem:
                pairs.append(f"| {condition} | {largest} against {n} | — | — | — | — | not compared: {problem} |")
                continue
            c = size_comparison(rows[largest], small, confidence, resamples)
            pairs.append(f"| {condition} | {largest} against {n} | {c.k0:.3g} ({c.band[0]:.3g}–{c.band[1]:.3g}) | "
                         f"{c.small_excess.text()} | {c.large_at_k0.text()} | {c.large_over_small.text()} | "
                         f"{excess_reading(c)} |")
    return lines + (pairs if len(pairs) > 3 else [])


def structure_verdict(frictional: Path, frictionless: Path, shells: tuple[int, int], confidence: float,
                      resamples: int) -> Verdict | None:
    """The beyond-the-paper row (analysis.structure): seed-paired low-k S(k) of mu = 1
    over mu = 0 at the last saved state both ensembles reached unjammed, over the pairs
    at the same packing fraction (before jamming both are compressed alike); None if
    there is no such state."""
    a, b = read_structure_file(frictional), read_structure_file(frictionless)
    if list(a["state"].values) != list(b["state"].values):
        return None
    candidates = [i for i in (last_dilute_state(a), last_dilute_state(b)) if i is not None]
    if len(candidates) < 2:
        return None
    state = min(candidates)
    first, second = low_k_log_by_seed(a, state, *shells), low_k_log_by_seed(b, state, *shells)
    same = {seed for seed in set(first) & set(second)
            if abs(first[seed][1] - second[seed][1]) <= 1e-9 * first[seed][1]}
    if len(same) < 2:
        return None
    log_ratio = paired_mean_difference({s: first[s][0] for s in same}, {s: second[s][0] for s in same},
                                       confidence, resamples)
    phi = float(np.mean([first[s][1] for s in same]))
    return dilute_density_excess(log_ratio, phi, shells)


def packing_statistics_lines(packings_csv: Path, entries: list[tuple[str, str, int]],
                             confidence: float) -> list[str]:
    """Markdown: the packing statistics of each (label, condition, N) of ``entries`` (means
    with Student-t intervals over packings), then the published values to compare with."""
    table = read_csv(packings_csv)
    pct = f"{100 * confidence:.0f}%"
    lines = ["", f"## Packing statistics (means with {pct} intervals over packings)", "",
             "φ_J is φ of the first jammed relaxed state kept: it lies on the grid of compression stages "
             "(Δφ ≈ 0.008 near φ = 0.8 with stages of 5·10⁻³ strain), so it is an upper bound on the jamming "
             "point, to that resolution. Rattlers: removed iteratively, fewer than 3 contacts for μ = 0 and "
             "fewer than 2 with friction. Sliding: |F_t| ≥ (1 − 10⁻⁶) μ|F_n| (model B approaches the limit "
             "smoothly, so it counts the contacts within ~10⁻³ of it in Δt/t*).", "",
             "| condition | N | packings | " + " | ".join(label for _, label in STATISTICS) + " |",
             "|---|---|---|" + "---|" * len(STATISTICS)]
    for role_name, condition, n_particles in entries:
        rows = [r for r in table if Path(r["path"]).parts[-3] == condition and int(r["n_particles"]) == n_particles]
        if not rows:
            continue
        cells = []
        for column, _ in STATISTICS:
            values = np.array([float(r[column]) for r in rows if r[column] not in ("", "nan")])
            mean, low, high = mean_interval(values, confidence)
            if column.endswith("fraction"):  # a fraction's interval stays within [0, 1]
                low, high = max(low, 0.0), min(high, 1.0)
            elif column in SIGNIFICANT:  # positive quantities
                low = max(low, 0.0)
            form = SIGNIFICANT.get(column, ".4f" if "packing_fraction" in column else ".3f")
            cells.append(f"{mean:{form}} [{low:{form}}, {high:{form}}]")
        lines.append(f"| {condition} ({role_name}) | {n_particles} | {len(rows)} | " + " | ".join(cells) + " |")
    lines += ["", "Published values at jamming onset (P → 0, rattlers removed) for frictionless 50:50 bidisperse "
              "disks of diameter ratio 1.4, as here, and an approximate range for frictional disks from "
              "compression protocols (other size distributions and protocols: a guide, not a test; "
              "analysis.packing_stats). At the target P = 10, φ and z lie a little above the onset values "
              "(z − z_J ~ P^(1/3) for Hertz contacts):", ""]
    lines += [f"- {mu}: {values} — {source}" for mu, (values, source) in LITERATURE.items()]
    failing = [r for r in table if r.get("checks", "ok") != "ok"]
    lines += ["", f"Packing checks (analysis.packing_checks: balance within the final tolerance, the Coulomb "
              f"bound, compression only, a final relaxation; a packing taken as relaxed is held to all but the "
              f"balance and the final relaxation): {len(table) - len(failing)} of {len(table)} "
              "packings pass" + ("." if not failing else "; failing:"), ""]
    lines += [f"- {r['path']}: {r['checks']}" for r in failing]
    return lines


def _shells_k_text(ds: xr.Dataset, window: str) -> str:
    """The shells a fit window holds, by the mean k of the first and last (the fit's
    abscissae, 1/length), and their number; the window attribute itself is the shells'
    bin edges, |n| from n_first - 1/2 to n_last + 1/2."""
    k = ds["shell_k"].values
    lo, hi = ds.attrs[window]
    used = k[(k >= lo) & (k <= hi)]
    return f"shell-mean k = {used.min():.3g}-{used.max():.3g}, {used.size} shells"


def _windows_line(ds: xr.Dataset) -> str:
    """The fit windows of an ensemble, relative and absolute, with their points."""
    a = ds.attrs
    nu_shells = _window_text(a.get("nu_shells")) or "—"
    eta_fraction = _window_text(a.get("eta_window_fraction")) or "—"
    relative = "the other conditions' differ by their L alone" if a.get("nu_shells") is not None else \
        "windows given in absolute units: the other conditions share them"
    return (f"Fit windows of the frictional ensemble (N = {a.get('n_particles')}, L = {float(a['box_length']):.1f}; "
            f"{relative}): ν over shells {nu_shells} "
            f"({_shells_k_text(ds, 'nu_window')}); α over "
            f"{_shells_k_text(ds, 'torque_alpha_window')}; η and η_grid "
            f"over R/L = {eta_fraction} (R = {_window_text(a.get('eta_window'))}, {a.get('eta_points')} radii).")


def diagnostics_lines(checked: list[tuple[str, xr.Dataset]]) -> list[str]:
    """The claims table's section on what could fake an anomaly (analysis.diagnostics):
    the longitudinal part of C_ring_11 and its residual-force term in the lowest shell,
    the balance check C_ring_11 = C_ring_12 over the nu window, the spread of the samples'
    pressures, the paper's eta (the log slope of V_P with its k = 0 term) beside eta_grid,
    and the spread that would bring that eta to 1."""
    lines = ["", "## Diagnostics: what could fake an anomaly (analysis.diagnostics; not claims)", "",
             "Residual forces add to C̊₁₁ a longitudinal part, C̊₁₁ minus the 11, 12, 21, 22 block (which does "
             "not see them), whose square term A⟨|k̂·f|²⟩/(4k²) comes from the net contact forces f(k) of Eq. (div) "
             "and grows as k⁻²; the balance check C̊₁₁ = C̊₁₂ (Eq. mech) is given over the ν window as the largest "
             "|C̊₁₁ − C̊₁₂| in standard errors and relative to C̊₁₁ (roundoff alone gives a z of order 1). The "
             "spread of the samples' mean pressures is a floor under V_P (its k = 0 term) that flattens the "
             "paper's estimator η, the log slope of V_P; the last column is the spread that would bring that η "
             "to 1 on the η window (0: already at or below 1).", "",
             "| condition | N | (C̊₁₁ − block)/C̊₁₁, shell 1 | residual-force term/C̊₁₁, shell 1 | "
             r"max \|C̊₁₁ − C̊₁₂\|: z, relative | P spread | η (V_P with k = 0) | η_grid | P spread for η = 1 |",
             "|---|---|---|---|---|---|---|---|---|"]
    for label, ds in checked:
        a = ds.attrs
        c11 = float(ds["C_radial_shell"].values[0, 0, 0])
        longitudinal = float(ds["C11_longitudinal_shell"].values[0]) / c11
        residual = float(ds["C11_residual_force_shell"].values[0]) / c11
        lines.append(f"| {label} | {a.get('n_particles')} | {longitudinal:.2g} | {residual:.2g} | "
                     f"{a['balance_max_z']:.2g}, {a['balance_max_relative']:.2g} | {100 * a['pressure_spread']:.2f} % | "
                     f"{a['eta']:.2f} [{a['eta_low']:.2f}, {a['eta_high']:.2f}] | "
                     f"{a['eta_grid']:.2f} [{a['eta_grid_low']:.2f}, {a['eta_grid_high']:.2f}] | "
                     f"{100 * a['pressure_spread_for_eta_1']:.1f} % |")
    return lines


def _headline(verdict: Verdict) -> str:
    """A verdict for the claims table's first paragraph, in bold; one undecided only because
    an end lies at its threshold (analysis.verdicts, "at the edge") says so."""
    edge = " (at the edge: an end of its interval lies within its Monte Carlo error of the threshold, see its row)"
    return f"**{verdict.verdict}**" + (edge if verdict.reason.startswith(AT_EDGE) else "")


def claims_markdown(ensembles: dict[str, Path], roles: dict[str, str], out: Path, confidence: float,
                    structures: dict[str, Path] | None, low_shells: tuple[int, int], resamples: int,
                    packings_csv: Path | None = None,
                    sensitivity: dict[str, tuple[Path, Path, str]] | None = None,
                    tests: dict[str, tuple[Path, Path, str, str]] | None = None,
                    not_yet_run: dict[str, str] | None = None,
                    smaller: dict[str, dict[int, Path]] | None = None) -> None:
    """The paper's claims with verdicts (``analysis.verdicts``, rules in docs/verdicts.md),
    for the largest size of each role, then the numerical checks of Eq. (mech).

    ``ensembles``: condition name -> ensemble file; ``roles``: frictional, frictional_B,
    frictionless, switch -> condition name (the frictional role at least: the claims of a
    role left out, one a study in progress has not finished, are "not yet run"); ``sensitivity``: the conditions that differ
    from a role's condition only in the rolling convention -> (their ensemble at their
    largest N, that condition's at that N, its name); ``tests``: the tests of a protocol
    choice -> (their ensemble, the role condition's at that N, its name, the choice);
    ``not_yet_run``: the comparisons of this N whose packings are not all made yet -> what
    each varies (listed as such, so that none vanishes without a trace); ``smaller``: a
    role's condition -> {N: its ensemble} at the sizes below the largest, for where the
    low-k excess sits across sizes (low_k_excess_lines)."""
    opened: dict[str, xr.Dataset] = {}

    def ensemble(path: Path) -> xr.Dataset:  # each file read once (a role's may also be a sensitivity reference)
        if str(path) not in opened:
            opened[str(path)] = read_ensemble(path)
        return opened[str(path)]

    data = {condition: ensemble(path) for condition, path in ensembles.items()}
    rolled = {condition: (ensemble(changed), ensemble(reference_path), reference)
              for condition, (changed, reference_path, reference) in (sensitivity or {}).items()}
    tested = {condition: (ensemble(changed), ensemble(reference_path), reference, choice)
              for condition, (changed, reference_path, reference, choice) in (tests or {}).items()}
    by_role = {role: data[condition] for role, condition in roles.items()}
    frictional = by_role["frictional"]
    shells = (frictional["C_radial_shell"].values, frictional["C_radial_shell_error"].values)
    verdicts = paper_verdicts(*(dict(by_role[r].attrs) if r in by_role else None
                                for r in ("frictional", "frictional_B", "frictionless", "switch")), shells, confidence,
                              paired_nu_difference(by_role["switch"], frictional, confidence, resamples)
                              if "switch" in by_role else None)
    counts = {v: sum(1 for x in verdicts if x.verdict == v) for v in (SUPPORTED, CONTRADICTED, UNDECIDED, NOT_YET)}
    excess, size_a, size_b = (_headline(verdicts[i]) for i in (0, 2, 3))  # paper_verdicts' order
    sizes = sorted({int(ds.attrs["n_particles"]) for ds in by_role.values()})
    samples = sorted({int(ds.attrs["n_samples"]) for ds in by_role.values()})
    pct = f"{100 * confidence:.0f}%"
    lines = [
        "# The paper's claims, with verdicts",
        "",
        f"At N = {', '.join(map(str, sizes))} with {', '.join(map(str, samples))} samples per condition: "
        f"{counts[SUPPORTED]} supported, {counts[CONTRADICTED]} contradicted, {counts[UNDECIDED]} undecided"
        + (f", {counts[NOT_YET]} not yet run (their ensembles at this N are not finished)" if counts[NOT_YET] else "")
        + ". "
        f"The paper's anomaly, C̊₁₁ ~ k^-ν with ν ≈ 1 for μ = 1, is {size_a} for model A and "
        f"{size_b} for model B here; a long-wavelength excess of any size (ν > 0, model A) is "
        f"{excess}.",
        "",
        f"Intervals are {pct} bootstrap intervals over samples; how each verdict is decided: docs/verdicts.md. "
        "ν: C̊₁₁(k) ~ k^-ν over the ν window (ν_block: the 11, 12, 21, 22 block, as the paper fits); "
        "η_grid: V_P(R) fitted by the V_P a power law gives on the same grid (docs/analysis-files.md); "
        "α: C̊₄₄(k) ~ k^α. A verdict holds for this N, these windows and this compression rate; "
        "'undecided' means: not at this N and sample count. The paper's claims are about N = 16000 "
        "and its slow compression. The ν = 2 − η row checks that C̊₁₁ is one power law from the ν "
        "window down to the wavenumbers the V_P window weighs (V_P is a filtered sum of C̊₁₁, "
        "Eq. eqvar): a consistency check, not evidence for the anomaly beyond the ν rows.",
        "",
        _windows_line(frictional),
        "",
        "| claim (paper) | measured | test | verdict | reason |",
        "|---|---|---|---|---|",
    ]
    lines += [f"| {v.claim} | {v.statistic} | {v.test} | **{v.verdict}** | {v.reason} |" for v in verdicts]
    by_size = {condition: {int(ds.attrs["n_particles"]): ds,
                           **{n: ensemble(path) for n, path in (smaller or {}).get(condition, {}).items()}}
               for condition, ds in ((roles[r], by_role[r]) for r in by_role)}
    lines += low_k_excess_lines(by_size, confidence, resamples)
    beyond = (structure_verdict(structures["frictional"], structures["frictionless"], low_shells, confidence,
                                resamples) if structures and "frictionless" in structures else None)
    if beyond is not None:
        lines += ["", "## Beyond the paper: where do the correlations form? (analysis.structure)", "",
                  "A hypothesis, not a claim of the paper: its Sec. IV.D says the anomalous stress correlations "
                  "build up while the dilute system is compressed; this row asks whether friction also leaves "
                  "excess long-wavelength density fluctuations there. The friction switch's dilute phase is the "
                  "frictionless one (μ = 0 until jamming, same seeds), so μ = 1 against μ = 0 is also standard "
                  "against switch. A verdict here does not decide Sec. IV.D.", "",
                  "| claim | measured | test | verdict | reason |", "|---|---|---|---|---|",
                  f"| {beyond.claim} | {beyond.statistic} | {beyond.test} | **{beyond.verdict}** | {beyond.reason} |"]
    if rolled:
        lines += rolling_sensitivity_lines(rolled, confidence, resamples)
    if tested:
        lines += protocol_test_lines(tested, confidence, resamples)
    if not_yet_run:
        lines += ["", "## Comparisons not yet run at this N", "",
                  "Their packings at this N are not all made yet:", ""]
        lines += [f"- {condition}: {varied}" for condition, varied in not_yet_run.items()]
    if packings_csv is not None:
        entries = [(role, condition, max(sizes)) for role, condition in roles.items()]
        role_of = {condition: role for role, condition in roles.items()}
        varied = ([(name, ds, reference, "rolling sensitivity") for name, (ds, _, reference) in rolled.items()]
                  + [(name, ds, reference, "test") for name, (ds, _, reference, _) in tested.items()])
        for name, ds, reference, kind in varied:  # each beside its reference at its N
            n = int(ds.attrs["n_particles"])
            if (role_of[reference], reference, n) not in entries:
                entries.append((role_of[reference], reference, n))
            entries.append((f"{kind} of {reference}", name, n))
        lines += packing_statistics_lines(packings_csv, entries, confidence)
    lines += ["", "## Numerical checks (identities of Eq. mech, exact in every balanced sample; not claims)", "",
              "Largest relative difference over shells of the shell-averaged radial entries (the off-diagonal "
              "ones relative to √(C̊₁₁ C̊₃₃), their Cauchy–Schwarz bound; the off-diagonal claim above "
              "tests C̊₁₃ alone because these are one number).", "",
              "| condition | N | C̊₁₁ vs C̊₂₂ | C̊₁₁ vs C̊₁₂ | C̊₃₃ vs C̊₄₄ | C̊₃₃ vs C̊₃₄ | C̊₁₃ vs C̊₁₄ | C̊₁₃ vs C̊₂₃ |",
              "|---|---|---|---|---|---|---|---|"]
    checked = [(f"{roles[role]} ({role})", ds) for role, ds in by_role.items()]
    checked += [(f"{condition} (rolling sensitivity)", ds) for condition, (ds, _, _) in rolled.items()]
    checked += [(f"{condition} (test)", ds) for condition, (ds, _, _, _) in tested.items()]
    for label, ds in checked:
        checks = identity_violations(ds["C_radial_shell"].values)
        lines.append(f"| {label} | {ds.attrs.get('n_particles')} | {checks['C11 vs C22']:.2g} | "
                     f"{checks['C11 vs C12']:.2g} | {checks['C33 vs C44']:.2g} | {checks['C33 vs C34']:.2g} | "
                     f"{checks['C13 vs C14']:.2g} | {checks['C13 vs C23']:.2g} |")
    lines += diagnostics_lines(checked)
    write_text(lines, out)


def workflow_commit(checkout: Path, listed: int = 5) -> str:
    """"workflow commit <sha>", with the uncommitted changes to the checkout holding
    ``checkout`` named (up to ``listed`` paths).  The study's outputs under results/ are not
    changes to the workflow: a run writes them, and the committed reference study's are
    untracked until committed, so they do not count."""
    import subprocess

    def git(*args: str) -> str:
        return subprocess.run(["git", *args], capture_output=True, text=True, check=True,
                              cwd=checkout).stdout

    try:
        commit = git("rev-parse", "HEAD").strip()
        changed = [line[3:] for line in git("status", "--porcelain", "--", ":/", ":(top,exclude)results").splitlines()]
    except (OSError, subprocess.CalledProcessError):
        return "workflow commit: unknown (not a git checkout)"
    if not changed:
        return f"workflow commit {commit}"
    more = f", and {len(changed) - listed} more" if len(changed) > listed else ""
    return f"workflow commit {commit}, with uncommitted changes to {', '.join(changed[:listed])}{more}"


def provenance_markdown(config: dict, out: Path) -> None:
    """Software versions, the workflow's git commit and the run's configuration."""
    import platform
    from importlib.metadata import PackageNotFoundError, version

    import yaml

    lines = ["# Provenance", "", f"- Python {platform.python_version()} on {platform.platform()}"]
    for package in ("stress-correlations", "lammps", "mpich", "numpy", "scipy", "xarray", "netCDF4", "finufft",
                    "matplotlib", "snakemake"):
        try:
            lines.append(f"- {package} {version(package)}")
        except PackageNotFoundError:
            lines.append(f"- {package}: not installed")
    lines.append(f"- {workflow_commit(Path(__file__).resolve().parent)}")
    lines += ["", "## Configuration", "", "```yaml", yaml.safe_dump(dict(config), sort_keys=False).rstrip(), "```"]
    write_text(lines, out)
