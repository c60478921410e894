"""Verdicts on the paper's claims: for each claim, the statistic measured, the test that
decides it, and a verdict — supported, contradicted, or undecided at this N and sample
count — with the reason.  The rules are in ``docs/verdicts.md``.

Inputs are ensemble files' attributes and shell arrays (``analysis.ensemble``); all
intervals are the ensembles' bootstrap intervals at their confidence level.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.stats import norm

SUPPORTED, CONTRADICTED, UNDECIDED = "supported", "contradicted", "undecided"
# the smallest anomaly worth the name: half the paper's nu = 1 (and eta = 2 - nu)
SMALLEST_ANOMALY = 0.5
FEW_PAIRS = 5  # fewer seed pairs leave a percentile bootstrap unreliable (as analysis.ensemble warns)


@dataclass(frozen=True)
class Verdict:
    claim: str  # the paper's claim and where it is made
    statistic: str  # what was measured, with its interval
    test: str  # the rule that decides
    verdict: str  # SUPPORTED, CONTRADICTED or UNDECIDED
    reason: str


def _interval(attrs: dict, name: str) -> tuple[float, float, float]:
    return float(attrs[name]), float(attrs[f"{name}_low"]), float(attrs[f"{name}_high"])


def _text(name: str, value: float, low: float, high: float) -> str:
    return f"{name} = {value:.2f} [{low:.2f}, {high:.2f}]"


def anomalous_pressure(attrs: dict, label: str) -> Verdict:
    """nu > 0 for mu = 1 (Sec. IV.B), from the 11, 12, 21, 22 block as the paper fits."""
    value, low, high = _interval(attrs, "nu_block")
    test = f"interval above 0: supported; below {SMALLEST_ANOMALY}: contradicted"
    if low > 0:
        return Verdict(f"C̊₁₁ diverges as k → 0 (ν > 0), {label}", _text("ν_block", value, low, high), test,
                       SUPPORTED, "the interval excludes ν ≤ 0")
    if high < SMALLEST_ANOMALY:
        return Verdict(f"C̊₁₁ diverges as k → 0 (ν > 0), {label}", _text("ν_block", value, low, high), test,
                       CONTRADICTED, f"the interval excludes any ν ≥ {SMALLEST_ANOMALY}")
    return Verdict(f"C̊₁₁ diverges as k → 0 (ν > 0), {label}", _text("ν_block", value, low, high), test,
                   UNDECIDED, "the interval holds both 0 and anomalous values")


def exponent_near(attrs: dict, name: str, symbol: str, expected: float, claim: str) -> Verdict:
    """The exponent ``name`` is ``expected``: its interval holds it (supported) or not."""
    value, low, high = _interval(attrs, name)
    test = f"interval holds {expected:g}: supported; excludes it: contradicted"
    if low <= expected <= high:
        width = high - low
        if width > 2 * SMALLEST_ANOMALY:
            return Verdict(claim, _text(symbol, value, low, high), test, UNDECIDED,
                           f"the interval holds {expected:g} but is {width:.2f} wide: too wide to tell")
        return Verdict(claim, _text(symbol, value, low, high), test, SUPPORTED, f"the interval holds {expected:g}")
    return Verdict(claim, _text(symbol, value, low, high), test, CONTRADICTED, f"the interval excludes {expected:g}")


def positive_exponent(attrs: dict, name: str, symbol: str, claim: str) -> Verdict:
    value, low, high = _interval(attrs, name)
    test = "interval above 0: supported; below 0: contradicted"
    if low > 0:
        return Verdict(claim, _text(symbol, value, low, high), test, SUPPORTED, "the interval excludes α ≤ 0")
    if high < 0:
        return Verdict(claim, _text(symbol, value, low, high), test, CONTRADICTED, "the interval excludes α ≥ 0")
    return Verdict(claim, _text(symbol, value, low, high), test, UNDECIDED, "the interval holds 0")


def difference(first: dict, second: dict, name: str, symbol: str, claim: str, expected_sign: float) -> Verdict:
    """first - second of two independent ensembles, with the intervals' half-widths combined
    in quadrature (normal approximation); the claim is that it has ``expected_sign``."""
    a, a_lo, a_hi = _interval(first, name)
    b, b_lo, b_hi = _interval(second, name)
    delta = a - b
    half = float(np.hypot((a_hi - a_lo) / 2, (b_hi - b_lo) / 2))
    low, high = delta - half, delta + half
    statistic = _text(f"Δ{symbol}", delta, low, high) + " (independent ensembles)"
    test = "interval of the difference on the claimed side of 0: supported; on the other: contradicted"
    return _signed_difference(claim, statistic, test, delta, low, high, expected_sign)


def _signed_difference(claim: str, statistic: str, test: str, delta: float, low: float, high: float,
                       expected_sign: float) -> Verdict:
    """The claim that a difference has ``expected_sign``: its interval on that side of 0."""
    if low * high > 0 and np.sign(delta) == np.sign(expected_sign):
        return Verdict(claim, statistic, test, SUPPORTED, "the difference excludes 0, with the claimed sign")
    if low * high > 0:
        return Verdict(claim, statistic, test, CONTRADICTED, "the difference excludes 0, with the other sign")
    return Verdict(claim, statistic, test, UNDECIDED, "the difference's interval holds 0")


def paired_difference(contrast: tuple[float, float, float, int], symbol: str, claim: str,
                      expected_sign: float) -> Verdict:
    """A seed-paired difference (value, low, high, pairs) with the claimed sign."""
    delta, low, high, pairs = contrast
    statistic = _text(f"Δ{symbol}", delta, low, high) + f" (seed-paired, {pairs} pairs)"
    test = "paired interval on the claimed side of 0: supported; on the other: contradicted"
    if pairs < FEW_PAIRS:
        return Verdict(claim, statistic, test, UNDECIDED, f"{pairs} pairs: a bootstrap over so few is unreliable")
    return _signed_difference(claim, statistic, test, delta, low, high, expected_sign)


def convention_insensitive(contrast: tuple[float, float, float, int], claim: str, anomaly: str) -> Verdict:
    """A convention of the contact law (the rolling law, Eq. rotation against LAMMPS's)
    leaves nu_block as it is, an equivalence test on the seed-paired difference (value,
    low, high, pairs): supported where the interval lies within +-SMALLEST_ANOMALY (it
    excludes any change worth the name, even if it also excludes 0), contradicted where it
    lies beyond (it excludes every smaller change), else undecided; ``anomaly``: the two
    ensembles' own anomaly verdicts, for the statistic."""
    delta, low, high, pairs = contrast
    margin = SMALLEST_ANOMALY
    statistic = _text("Δν_block", delta, low, high) + f" (seed-paired, {pairs} pairs); anomaly verdicts: {anomaly}"
    test = f"paired interval within ±{margin:g}: supported; beyond ±{margin:g}: contradicted"
    if not (np.isfinite(low) and np.isfinite(high)):
        return Verdict(claim, statistic, test, UNDECIDED, "no finite bootstrap interval")
    if pairs < FEW_PAIRS:
        return Verdict(claim, statistic, test, UNDECIDED, f"{pairs} pairs: a bootstrap over so few is unreliable")
    if -margin < low and high < margin:
        small = " (a small change is significant)" if low > 0 or high < 0 else ""
        return Verdict(claim, statistic, test, SUPPORTED,
                       f"the interval excludes any change of {margin:g} or more (half the paper's ν){small}")
    if low >= margin or high <= -margin:
        return Verdict(claim, statistic, test, CONTRADICTED,
                       f"the interval excludes every change smaller than {margin:g}: the convention changes ν")
    return Verdict(claim, statistic, test, UNDECIDED, f"the interval holds changes both below and above {margin:g}")


def off_diagonal_blocks_vanish(c: np.ndarray, e: np.ndarray, confidence: float) -> Verdict:
    """Eq. (axial3): the 13, 14, 23, 24 radial entries vanish at every shell.  Bonferroni:
    the largest |z| of the 4 x n_shell entries against the two-sided normal quantile at
    (1 - confidence) / (2 m)."""
    pairs = [(0, 2), (0, 3), (1, 2), (1, 3)]
    z = np.concatenate([np.abs(c[a, b].real) / np.maximum(e[a, b].real, 1e-300) for a, b in pairs])
    m = z.size
    threshold = float(norm.ppf(1 - (1 - confidence) / (2 * m)))
    statistic = f"max |z| = {z.max():.2f} over {m} entries (13, 14, 23, 24 × shells)"
    test = f"Bonferroni: max |z| below {threshold:.2f} (two-sided, family-wise {100 * (1 - confidence):.0f} %)"
    if z.max() < threshold:
        return Verdict("off-diagonal blocks vanish (Eq. axial3, Fig. 4)", statistic, test, SUPPORTED,
                       "no entry differs from 0 beyond the family-wise threshold")
    return Verdict("off-diagonal blocks vanish (Eq. axial3, Fig. 4)", statistic, test, CONTRADICTED,
                   f"{int(np.sum(z >= threshold))} entries exceed the threshold")


# the smallest excess of long-wavelength density fluctuations worth the name (beyond the paper)
SMALLEST_EXCESS = 0.2


def dilute_density_excess(log_ratio: tuple[float, float, float, int], packing_fraction: float,
                          shells: tuple[int, int]) -> Verdict:
    """Beyond the paper (a mechanism for Sec. IV.D's claim that the anomaly forms before
    jamming; issue 11): friction builds excess long-wavelength density fluctuations,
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
    the largest relative differences among C̊₁₁, C̊₁₂, C̊₂₂ and between C̊₃₃, C̊₄₄, over shells.
    The torque entries are compared relative to the larger of the two, or to C̊₁₁ where
    both are at round-off (mu = 0: no torques)."""
    c = c.real
    scale_p = np.maximum(np.abs(c[0, 0]), 1e-300)
    scale_t = np.maximum(np.maximum(np.abs(c[2, 2]), np.abs(c[3, 3])), 1e-12 * scale_p)
    return {"C11 vs C22": float(np.max(np.abs(c[0, 0] - c[1, 1]) / scale_p)),
            "C11 vs C12": float(np.max(np.abs(c[0, 0] - c[0, 1]) / scale_p)),
            "C33 vs C44": float(np.max(np.abs(c[2, 2] - c[3, 3]) / scale_t))}


def paper_verdicts(frictional: dict, model_b: dict, frictionless: dict, switch: dict,
                   shells: tuple[np.ndarray, np.ndarray], confidence: float,
                   switch_contrast: tuple[float, float, float, int] | None = None) -> list[Verdict]:
    """Every claim of the paper the study tests, in the paper's order; the dicts are the
    ensembles' attributes, ``shells`` the frictional ensemble's C_radial_shell and error,
    ``switch_contrast`` the seed-paired nu_block(switch) - nu_block(standard) with its
    interval and number of pairs (independent ensembles where None)."""
    switch_claim = "the friction switch removes the anomaly: ν(switch) < ν(standard) (Sec. IV.C, Fig. 9)"
    return [
        anomalous_pressure(frictional, "μ = 1, model A"),
        anomalous_pressure(model_b, "μ = 1, model B"),
        exponent_near(frictional, "nu_block", "ν_block", 1.0, "ν ≈ 1 for μ = 1, model A (Sec. IV.B)"),
        exponent_near(model_b, "nu_block", "ν_block", 1.0, "ν ≈ 1 for μ = 1, model B (Fig. 5a)"),
        exponent_near(frictionless, "nu", "ν", 0.0, "C̊₁₁ finite as k → 0 for μ = 0 (ν = 0 at the lowest shells)"),
        exponent_near(frictional, "eta_grid", "η_grid", 1.0, "η ≈ 1 with friction (Fig. 6)"),
        exponent_near(frictionless, "eta_grid", "η_grid", 2.0, "η ≈ 2 without friction (Fig. 7)"),
        difference(frictional, frictionless, "eta_grid", "η_grid", "η lower with friction than without (Figs. 6, 7)",
                   -1.0),
        exponent_near(frictional, "nu_plus_eta_grid", "ν + η_grid", 2.0, "ν = 2 − η, μ = 1 (Sec. IV.B)"),
        positive_exponent(frictional, "torque_alpha", "α", "torque hyperuniform: C̊₄₄ ~ k^α, α > 0 (Fig. 5b)"),
        (paired_difference(switch_contrast, "ν_block", switch_claim, -1.0) if switch_contrast is not None
         else difference(switch, frictional, "nu_block", "ν_block", switch_claim, -1.0)),
        exponent_near(switch, "nu_block", "ν_block", 0.0, "friction switch: normal pressure fluctuations (Fig. 9)"),
        off_diagonal_blocks_vanish(shells[0], shells[1], confidence),
    ]
