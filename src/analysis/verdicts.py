"""Verdicts on the paper's claims: for each claim, the statistic measured, the test that
decides it, and a verdict — supported, contradicted, or undecided at this N and sample
count — with the reason.  The rules are in ``docs/verdicts.md``.

Inputs are ensemble files' attributes and shell arrays (``analysis.ensemble``); all
intervals are the ensembles' (expanded percentile) bootstrap intervals at their
confidence level.  A claim that a quantity has a value ("nu about 1") is an equivalence
test, within +-SMALLEST_ANOMALY of it; a claim of a sign is a significance test.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.stats import t as student_t

SUPPORTED, CONTRADICTED, UNDECIDED = "supported", "contradicted", "undecided"
NOT_YET = "not yet run"  # a claim whose ensembles a study in progress does not have yet
# the smallest anomaly worth the name: half the paper's nu = 1 (and eta = 2 - nu)
SMALLEST_ANOMALY = 0.5
FEW_PAIRS = 5  # fewer seed pairs leave a percentile bootstrap unreliable (as analysis.ensemble warns)
FEW_SAMPLES = FEW_PAIRS  # the same for the samples of one ensemble
# an interval's end closer to a test's threshold than this many of its Monte Carlo standard
# errors (analysis.fits.quantile_mc_error) decides nothing: another draw of the bootstrap
# resamples, not the data, could move it to the other side
EDGE_MC_ERRORS = 2.0
AT_EDGE = "at the edge"  # how the reason of such a verdict begins (the claims table's headline reads it)


@dataclass(frozen=True)
class Verdict:
    claim: str  # the paper's claim and where it is made
    statistic: str  # what was measured, with its interval
    test: str  # the rule that decides
    verdict: str  # SUPPORTED, CONTRADICTED or UNDECIDED
    reason: str


def _interval(attrs: dict, name: str) -> tuple[float, float, float]:
    return float(attrs[name]), float(attrs[f"{name}_low"]), float(attrs[f"{name}_high"])


def _mc_errors(attrs: dict, name: str) -> tuple[float, float]:
    """The Monte Carlo standard errors of the interval's ends (0 for an ensemble file
    written before they were recorded: its ends are then taken as exact)."""
    return float(attrs.get(f"{name}_low_mc", 0.0)), float(attrs.get(f"{name}_high_mc", 0.0))


def _at_edge(end: float, mc_error: float, threshold: float) -> str | None:
    """The reason an interval's ``end`` decides nothing against ``threshold``, or None:
    within EDGE_MC_ERRORS of its Monte Carlo standard error ``mc_error``."""
    if abs(end - threshold) < EDGE_MC_ERRORS * mc_error:
        return (f"{AT_EDGE}: the interval's end {end:.4f} lies within {EDGE_MC_ERRORS:g} Monte Carlo standard "
                f"errors (±{mc_error:.2g}, from the number of bootstrap resamples) of the threshold {threshold:g}")
    return None


def _one_sided(claim: str, statistic: str, test: str, outcome: str, reason: str, end: float, mc_error: float,
               threshold: float) -> Verdict:
    """``outcome`` with ``reason``, decided by ``end`` against ``threshold``; undecided where
    that end lies at the edge (:func:`_at_edge`)."""
    edge = _at_edge(end, mc_error, threshold)
    return Verdict(claim, statistic, test, UNDECIDED if edge else outcome, edge or reason)


def _text(name: str, value: float, low: float, high: float) -> str:
    return f"{name} = {value:.2f} [{low:.2f}, {high:.2f}]"


def _too_few(attrs: dict) -> str | None:
    """The reason a verdict on this ensemble is undecided for its sample count, or None."""
    samples = int(attrs.get("n_samples", 0))
    if samples < FEW_SAMPLES:
        return f"{samples} samples: a bootstrap over so few is unreliable"
    return None


def anomalous_pressure(attrs: dict, label: str) -> Verdict:
    """nu > 0 for mu = 1 (Sec. IV.B), from the 11, 12, 21, 22 block as the paper fits."""
    value, low, high = _interval(attrs, "nu_block")
    low_mc, high_mc = _mc_errors(attrs, "nu_block")
    claim, statistic = f"C̊₁₁ diverges as k → 0 (ν > 0), {label}", _text("ν_block", value, low, high)
    test = f"interval above 0: supported; below {SMALLEST_ANOMALY}: contradicted"
    if few := _too_few(attrs):
        return Verdict(claim, statistic, test, UNDECIDED, few)
    if low > 0:
        return _one_sided(claim, statistic, test, SUPPORTED, "the interval excludes ν ≤ 0", low, low_mc, 0.0)
    if high < SMALLEST_ANOMALY:
        return _one_sided(claim, statistic, test, CONTRADICTED, f"the interval excludes any ν ≥ {SMALLEST_ANOMALY}",
                          high, high_mc, SMALLEST_ANOMALY)
    return Verdict(claim, statistic, test, UNDECIDED, "the interval holds both 0 and anomalous values")


def _equivalence(low: float, high: float, centre: float, margin: float) -> str:
    """The equivalence test of an interval [low, high] against centre +- margin:
    SUPPORTED inside (centre - margin, centre + margin), CONTRADICTED wholly outside it
    (at or beyond either end), else UNDECIDED.  An infinite end never lies inside, and may
    lie outside."""
    if centre - margin < low and high < centre + margin:
        return SUPPORTED
    if low >= centre + margin or high <= centre - margin:
        return CONTRADICTED
    return UNDECIDED


def _equivalence_verdict(claim: str, statistic: str, test: str, interval: tuple[float, float], centre: float,
                         margin: float, reasons: dict[str, str], mc_errors: tuple[float, float] = (0.0, 0.0)
                         ) -> Verdict:
    """The verdict of the equivalence test of ``interval`` against centre +- margin
    (:func:`_equivalence`), with the reason that ``reasons`` gives for its outcome;
    undecided where an end that decides lies at the edge of its threshold (``_at_edge``,
    ``mc_errors``: the ends' Monte Carlo standard errors)."""
    low, high = interval
    outcome = _equivalence(low, high, centre, margin)
    if outcome == SUPPORTED:
        deciding = [(low, mc_errors[0], centre - margin), (high, mc_errors[1], centre + margin)]
    elif outcome == CONTRADICTED:
        deciding = [(low, mc_errors[0], centre + margin) if low >= centre + margin
                    else (high, mc_errors[1], centre - margin)]
    else:
        deciding = []
    for end, mc_error, threshold in deciding:
        if edge := _at_edge(end, mc_error, threshold):
            return Verdict(claim, statistic, test, UNDECIDED, edge)
    return Verdict(claim, statistic, test, outcome, reasons[outcome])


def exponent_near(attrs: dict, name: str, symbol: str, expected: float, claim: str) -> Verdict:
    """The exponent ``name`` is ``expected``: an equivalence test with the margin
    SMALLEST_ANOMALY.  Supported where the interval lies within expected +- margin (it
    excludes any departure worth the name), contradicted where it lies wholly outside (it
    excludes every value that close), else undecided."""
    value, low, high = _interval(attrs, name)
    lo, hi = expected - SMALLEST_ANOMALY, expected + SMALLEST_ANOMALY
    test = f"interval inside ({lo:g}, {hi:g}): supported; wholly outside: contradicted"
    statistic = _text(symbol, value, low, high)
    if few := _too_few(attrs):
        return Verdict(claim, statistic, test, UNDECIDED, few)
    if np.isnan(low) or np.isnan(high):
        return Verdict(claim, statistic, test, UNDECIDED, "no bootstrap interval")
    # an open end (a grid fit at its bound, +-inf) is never inside and may be outside
    return _equivalence_verdict(claim, statistic, test, (low, high), expected, SMALLEST_ANOMALY, {
        SUPPORTED: f"the interval excludes any departure from {expected:g} of {SMALLEST_ANOMALY:g} or more",
        CONTRADICTED: f"the interval excludes every value within {SMALLEST_ANOMALY:g} of {expected:g}",
        UNDECIDED: f"the interval holds values both within and beyond {SMALLEST_ANOMALY:g} of {expected:g}"},
        _mc_errors(attrs, name))


def positive_exponent(attrs: dict, name: str, symbol: str, claim: str) -> Verdict:
    value, low, high = _interval(attrs, name)
    test = "interval above 0: supported; below 0: contradicted"
    if few := _too_few(attrs):
        return Verdict(claim, _text(symbol, value, low, high), test, UNDECIDED, few)
    low_mc, high_mc = _mc_errors(attrs, name)
    if low > 0:
        return _one_sided(claim, _text(symbol, value, low, high), test, SUPPORTED, "the interval excludes α ≤ 0",
                          low, low_mc, 0.0)
    if high < 0:
        return _one_sided(claim, _text(symbol, value, low, high), test, CONTRADICTED, "the interval excludes α ≥ 0",
                          high, high_mc, 0.0)
    return Verdict(claim, _text(symbol, value, low, high), test, UNDECIDED, "the interval holds 0")


def difference(first: dict, second: dict, name: str, symbol: str, claim: str, expected_sign: float) -> Verdict:
    """first - second of two ensembles treated as independent, with the intervals'
    half-widths combined in quadrature (normal approximation); the claim is that it has
    ``expected_sign``.  Conditions of one study share seeds (start states); a positive
    correlation that leaves makes the quadrature sum an overestimate, so the test errs on
    the side of undecided."""
    a, a_lo, a_hi = _interval(first, name)
    b, b_lo, b_hi = _interval(second, name)
    delta = a - b
    half = float(np.hypot((a_hi - a_lo) / 2, (b_hi - b_lo) / 2))
    low, high = delta - half, delta + half
    statistic = _text(f"Δ{symbol}", delta, low, high) + " (unpaired, half-widths in quadrature)"
    test = "interval of the difference on the claimed side of 0: supported; on the other: contradicted"
    if few := _too_few(first) or _too_few(second):
        return Verdict(claim, statistic, test, UNDECIDED, few)
    if not (np.isfinite(low) and np.isfinite(high)):
        return Verdict(claim, statistic, test, UNDECIDED,
                       "an interval is open (a grid fit at its bound) or missing: no finite difference")
    return _signed_difference(claim, statistic, test, low, high, expected_sign)


def _signed_difference(claim: str, statistic: str, test: str, low: float, high: float,
                       expected_sign: float, mc_errors: tuple[float, float] = (0.0, 0.0)) -> Verdict:
    """The claim that a difference has ``expected_sign``: its interval on that side of 0;
    undecided where the end nearer 0 lies at the edge (``mc_errors``: the ends' Monte Carlo
    standard errors, 0 where none were measured)."""
    if not low * high > 0:  # written so, a NaN end (no bootstrap interval) decides nothing
        return Verdict(claim, statistic, test, UNDECIDED, "the difference's interval holds 0")
    outcome, reason = ((SUPPORTED, "the difference excludes 0, with the claimed sign")
                       if np.sign(low) == np.sign(expected_sign)
                       else (CONTRADICTED, "the difference excludes 0, with the other sign"))
    end, mc_error = (low, mc_errors[0]) if low > 0 else (high, mc_errors[1])
    return _one_sided(claim, statistic, test, outcome, reason, end, mc_error, 0.0)


def _paired(contrast: tuple) -> tuple[float, float, float, int, tuple[float, float]]:
    """A seed-paired contrast (value, low, high, pairs[, low_mc, high_mc]) with its ends'
    Monte Carlo errors (0 where the contrast gives none: its ends are then taken as exact)."""
    delta, low, high, pairs, *mc = contrast
    return delta, low, high, int(pairs), (float(mc[0]), float(mc[1])) if mc else (0.0, 0.0)


def paired_difference(contrast: tuple, symbol: str, claim: str, expected_sign: float) -> Verdict:
    """A seed-paired difference (value, low, high, pairs[, low_mc, high_mc]) with the claimed
    sign."""
    delta, low, high, pairs, mc_errors = _paired(contrast)
    statistic = _text(f"Δ{symbol}", delta, low, high) + f" (seed-paired, {pairs} pairs)"
    test = "paired interval on the claimed side of 0: supported; on the other: contradicted"
    if pairs < FEW_PAIRS:
        return Verdict(claim, statistic, test, UNDECIDED, f"{pairs} pairs: a bootstrap over so few is unreliable")
    return _signed_difference(claim, statistic, test, low, high, expected_sign, mc_errors)


def leaves_nu_unchanged(contrast: tuple, claim: str, anomaly: str,
                        subject: str = "the convention", symbol: str = "ν_block") -> Verdict:
    """A choice (``subject``: a convention of the contact law, the rolling law of Eq.
    rotation against LAMMPS's; or a choice of the protocol the paper leaves open) leaves
    the exponent ``symbol`` (nu_block, or nu of C_ring_11) as it is, an equivalence test on
    the seed-paired difference (value, low, high, pairs[, low_mc, high_mc]: the ends' Monte
    Carlo errors, for the edge rule of :func:`_equivalence_verdict`): supported where the interval lies
    within +-SMALLEST_ANOMALY (it excludes any change worth the name, even if it also
    excludes 0), contradicted where it lies beyond (it excludes every smaller change: the
    choice moves nu by half the paper's nu or more), else undecided; ``anomaly``: the two
    ensembles' own verdicts on the anomaly, as text, for the statistic."""
    delta, low, high, pairs, mc_errors = _paired(contrast)
    margin = SMALLEST_ANOMALY
    statistic = _text(f"Δ{symbol}", delta, low, high) + f" (seed-paired, {pairs} pairs); {anomaly}"
    test = f"paired interval within ±{margin:g}: supported; beyond ±{margin:g}: contradicted"
    if not (np.isfinite(low) and np.isfinite(high)):
        return Verdict(claim, statistic, test, UNDECIDED, "no finite bootstrap interval")
    if pairs < FEW_PAIRS:
        return Verdict(claim, statistic, test, UNDECIDED, f"{pairs} pairs: a bootstrap over so few is unreliable")
    small = " (a small change is significant)" if low > 0 or high < 0 else ""
    return _equivalence_verdict(claim, statistic, test, (low, high), 0.0, margin, {
        SUPPORTED: f"the interval excludes any change of {margin:g} or more (half the paper's ν){small}",
        CONTRADICTED: f"the interval excludes every change smaller than {margin:g}: {subject} changes ν",
        UNDECIDED: f"the interval holds changes both below and above {margin:g}"}, mc_errors)


def off_diagonal_blocks_vanish(c: np.ndarray, e: np.ndarray, confidence: float, samples: int) -> Verdict:
    """Eq. (axial3): the 13, 14, 23, 24 radial entries vanish at every shell.  By Eq. (mech)
    the four are one number in every sample (sigma_1 = sigma_2 and sigma_3 = sigma_4 in
    the radial frame), so the family is the n_shell values of C_ring_13 (the mean of the
    four, which averages their round-off).  Each z = value / standard error over
    ``samples`` samples is Student-t with samples - 1 degrees of freedom under the null;
    Bonferroni: the largest |z| against t_{S-1}(1 - (1 - confidence) / (2 n_shell))."""
    pairs = [(0, 2), (0, 3), (1, 2), (1, 3)]
    value = np.mean([c[a, b].real for a, b in pairs], axis=0)
    error = np.mean([e[a, b].real for a, b in pairs], axis=0)
    z = np.abs(value) / np.maximum(error, 1e-300)
    m = z.size
    claim = "off-diagonal blocks vanish (Eq. axial3, Fig. 4)"
    statistic = f"max |z| = {z.max():.2f} over the {m} shells of C̊₁₃ (= C̊₁₄ = C̊₂₃ = C̊₂₄ by Eq. mech)"
    if samples < FEW_SAMPLES:
        return Verdict(claim, statistic, "Bonferroni over the shells, Student t", UNDECIDED,
                       f"{samples} samples: too few for a test")
    threshold = float(student_t.ppf(1 - (1 - confidence) / (2 * m), samples - 1))
    test = (f"Bonferroni: max |z| below {threshold:.2f} (Student t, {samples - 1} degrees of freedom, two-sided, "
            f"family-wise {100 * (1 - confidence):.0f} %)")
    if z.max() < threshold:
        return Verdict(claim, statistic, test, SUPPORTED, "no shell differs from 0 beyond the family-wise threshold")
    return Verdict(claim, statistic, test, CONTRADICTED, f"{int(np.sum(z >= threshold))} shells exceed the threshold")


# the smallest excess of long-wavelength density fluctuations worth the name (beyond the paper)
SMALLEST_EXCESS = 0.2


def dilute_density_excess(log_ratio: tuple[float, float, float, int], packing_fraction: float,
                          shells: tuple[int, int]) -> Verdict:
    """Beyond the paper (a mechanism for Sec. IV.D's claim that the anomaly forms before
    jamming): friction builds excess long-wavelength density fluctuations,
    ln S_low(mu = 1) - ln S_low(mu = 0) > 0, seed-paired at equal packing fraction.  Both
    members of a pair start from the same random state, so the test asks what friction
    changed along the compression; a null result does not contradict Sec. IV.D, whose
    claim concerns the stress, not the density."""
    value, low, high, pairs = log_ratio
    claim = (f"hypothesis (a mechanism for Sec. IV.D, not a claim of the paper): friction builds excess "
             f"long-wavelength density fluctuations before jamming; S(k) at shells {shells[0]}–{shells[1]}, "
             f"μ = 1 A over μ = 0, at φ = {packing_fraction:.3f}, the last saved state both reach unjammed")
    statistic = (f"S ratio = {np.exp(value):.2f} [{np.exp(low):.2f}, {np.exp(high):.2f}] "
                 f"({pairs} seed pairs, same start states)")
    threshold = 1 + SMALLEST_EXCESS
    test = (f"ratio interval above {threshold:g}: supported; below {threshold:g}: contradicted "
            f"(at least {FEW_PAIRS} pairs)")
    if pairs < FEW_PAIRS:
        return Verdict(claim, statistic, test, UNDECIDED, f"{pairs} pairs: a bootstrap over so few is unreliable")
    if low > np.log(threshold):
        return Verdict(claim, statistic, test, SUPPORTED,
                       f"the interval holds only excesses of {100 * SMALLEST_EXCESS:.0f} % or more")
    if high < np.log(threshold):
        excess = "a significant but small excess" if low > 0 else "no excess beyond the noise"
        return Verdict(claim, statistic, test, CONTRADICTED,
                       f"{excess}: the interval excludes an excess of {100 * SMALLEST_EXCESS:.0f} % or more")
    return Verdict(claim, statistic, test, UNDECIDED, f"the interval holds excesses below and above "
                   f"{100 * SMALLEST_EXCESS:.0f} %")


def identity_violations(c: np.ndarray) -> dict[str, float]:
    """Numerical checks of Eq. (mech), which hold in every balanced sample (not claims):
    the largest relative differences among C̊₁₁, C̊₁₂, C̊₂₂, among C̊₃₃, C̊₃₄, C̊₄₄, and among the
    off-diagonal C̊₁₃, C̊₁₄, C̊₂₃ (relative to sqrt(C̊₁₁ C̊₃₃), their Cauchy-Schwarz bound), over shells.
    The torque entries are compared relative to the larger of the two, or to C̊₁₁ where
    both are at round-off (mu = 0: no torques)."""
    c = c.real
    scale_p = np.maximum(np.abs(c[0, 0]), 1e-300)
    scale_t = np.maximum(np.maximum(np.abs(c[2, 2]), np.abs(c[3, 3])), 1e-12 * scale_p)
    scale_x = np.sqrt(scale_p * scale_t)  # |C13| <= sqrt(C11 C33) (Cauchy-Schwarz)
    return {"C11 vs C22": float(np.max(np.abs(c[0, 0] - c[1, 1]) / scale_p)),
            "C11 vs C12": float(np.max(np.abs(c[0, 0] - c[0, 1]) / scale_p)),
            "C33 vs C44": float(np.max(np.abs(c[2, 2] - c[3, 3]) / scale_t)),
            "C33 vs C34": float(np.max(np.abs(c[2, 2] - c[2, 3]) / scale_t)),
            "C13 vs C14": float(np.max(np.abs(c[0, 2] - c[0, 3]) / scale_x)),
            "C13 vs C23": float(np.max(np.abs(c[0, 2] - c[1, 2]) / scale_x))}


def not_yet(claim: str, missing: list[str]) -> Verdict:
    """The row of a claim whose ensembles are not all there yet (a study in progress)."""
    return Verdict(claim, "—", "—", NOT_YET, f"no {', '.join(missing)} ensemble at this N yet")


def paper_verdicts(frictional: dict, model_b: dict | None, frictionless: dict | None, switch: dict | None,
                   shells: tuple[np.ndarray, np.ndarray], confidence: float,
                   switch_contrast: tuple | None = None) -> list[Verdict]:
    """Every claim of the paper the study tests, in the paper's order; the dicts are the
    ensembles' attributes (None for a role whose ensemble is not there yet: its claims get
    a "not yet" row), ``shells`` the frictional ensemble's C_radial_shell and error,
    ``switch_contrast`` the seed-paired nu_block(switch) - nu_block(standard) with its
    interval, number of pairs and the ends' Monte Carlo errors (independent ensembles
    where None)."""
    roles = {"model B": model_b, "frictionless": frictionless, "friction-switch": switch}
    switch_claim = "the friction switch removes the anomaly: ν(switch) < ν(standard) (Sec. IV.D, Fig. 9)"
    rows = [  # (claim, the roles it needs besides the frictional one, its verdict for that claim)
        ("C̊₁₁ diverges as k → 0 (ν > 0), μ = 1, model A", [], lambda c: anomalous_pressure(frictional, "μ = 1, model A")),
        ("C̊₁₁ diverges as k → 0 (ν > 0), μ = 1, model B", ["model B"],
         lambda c: anomalous_pressure(model_b, "μ = 1, model B")),
        ("ν ≈ 1 for μ = 1, model A (Sec. IV.B)", [], lambda c: exponent_near(frictional, "nu_block", "ν_block", 1.0, c)),
        ("ν ≈ 1 for μ = 1, model B (Fig. 5a)", ["model B"], lambda c: exponent_near(model_b, "nu_block", "ν_block", 1.0, c)),
        ("C̊₁₁ finite as k → 0 for μ = 0 (ν = 0 at the lowest shells)", ["frictionless"],
         lambda c: exponent_near(frictionless, "nu", "ν", 0.0, c)),
        ("η ≈ 1 with friction (Fig. 6)", [], lambda c: exponent_near(frictional, "eta_grid", "η_grid", 1.0, c)),
        ("η ≈ 2 without friction (Fig. 7)", ["frictionless"],
         lambda c: exponent_near(frictionless, "eta_grid", "η_grid", 2.0, c)),
        ("η lower with friction than without (Figs. 6, 7)", ["frictionless"],
         lambda c: difference(frictional, frictionless, "eta_grid", "η_grid", c, -1.0)),
        ("ν = 2 − η, μ = 1 (Sec. IV.C)", [], lambda c: exponent_near(frictional, "nu_plus_eta_grid", "ν + η_grid", 2.0, c)),
        ("torque hyperuniform: C̊₄₄ ~ k^α, α > 0 (Fig. 5b)", [],
         lambda c: positive_exponent(frictional, "torque_alpha", "α", c)),
        (switch_claim, ["friction-switch"],
         lambda c: (paired_difference(switch_contrast, "ν_block", c, -1.0) if switch_contrast is not None
                    else difference(switch, frictional, "nu_block", "ν_block", c, -1.0))),
        ("friction switch: normal pressure fluctuations (Fig. 9)", ["friction-switch"],
         lambda c: exponent_near(switch, "nu_block", "ν_block", 0.0, c)),
        ("", [], lambda c: off_diagonal_blocks_vanish(shells[0], shells[1], confidence, int(frictional["n_samples"]))),
    ]
    verdicts = []
    for claim, needs, verdict in rows:
        missing = [name for name in needs if roles[name] is None]
        verdicts.append(not_yet(claim, missing) if missing else verdict(claim))
    return verdicts
