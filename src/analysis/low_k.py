"""Where a low-k excess of the pressure correlations sits: in the box's lowest shells,
or at a fixed wavenumber.

The statistic is the 11, 12, 21, 22 block of C_ring (Eq. mech: four estimates of
C_ring_11 in a balanced packing; the paper fits it, Sec. IV.B) per sample and shell,
over the ensemble's <P>^2, so that sizes and pressures compare.  Three numbers, each
with its expanded percentile bootstrap interval over samples (analysis.fits):

* the lowest-shell excess: shell 1 over the power law fitted to shells 2..m of the nu
  window, extrapolated to shell 1's k (1 for one power law down to the box; an excess
  carried by the box's lowest mode alone makes it > 1 at every N);
* the shells-below ratio: the mean over the shells below a wavenumber k0 over the mean of
  the rest of the nu window (the paper's N = 16000 against the reach of smaller boxes:
  shells 1-3, k ~ 0.06-0.18, below the N = 2048 lowest shell's k0 = 0.198);
* the fixed-k comparison of a large box with a small one at k0 = the small box's shell 1:
  the large box's value at k0 (log-log interpolation between its shells) over the small
  box's shell 1 (1 if the small box's excess is a bulk feature at that k), and over the
  small box's own power law of shells 2..m extrapolated to k0 (1 if the small box's
  excess moves with its box, so that the large box at k0 sees only the bulk trend).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from analysis.fits import percentile_interval


@dataclass(frozen=True)
class ShellRows:
    """One ensemble's block C_ring per sample and shell over <P>^2 [length^2], the
    shell-mean k [1/length] and the number of shells of its nu window (shells 1..window)."""
    shell_k: np.ndarray  # (shells,)
    rows: np.ndarray  # (samples, shells)
    window: int
    n_particles: int


@dataclass(frozen=True)
class Ratio:
    value: float  # on all samples
    low: float  # the ends of the confidence interval
    high: float

    def text(self) -> str:
        return f"{self.value:.2f} [{self.low:.2f}, {self.high:.2f}]"

    def holds(self, x: float) -> bool:
        return bool(self.low <= x <= self.high)


MIN_TREND_SHELLS = 2  # the power law of shells 2..m needs two of them at least


def _checked(rows: ShellRows) -> ShellRows:
    if rows.window < MIN_TREND_SHELLS + 1:
        raise ValueError(f"N = {rows.n_particles}: the nu window holds {rows.window} shells from shell 1; a power "
                         f"law through shells 2..m needs m >= {MIN_TREND_SHELLS + 1}")
    if rows.rows.shape[0] < 2:
        raise ValueError(f"N = {rows.n_particles}: {rows.rows.shape[0]} sample; a bootstrap needs at least 2")
    return rows


def power_law_at(shell_k: np.ndarray, mean: np.ndarray, shells: slice, k0: float) -> float:
    """The least-squares power law through (log k, log mean) of ``shells`` (0-based slice),
    evaluated at k0; NaN if a value is not positive."""
    y = mean[shells]
    if np.any(y <= 0):
        return float("nan")
    slope, intercept = np.polyfit(np.log(shell_k[shells]), np.log(y), 1)
    return float(np.exp(intercept + slope * np.log(k0)))


def interpolated_at(shell_k: np.ndarray, mean: np.ndarray, k0: float) -> float:
    """The mean at k0, linear in (log k, log mean) between the two shells around it."""
    if not shell_k[0] <= k0 <= shell_k[-1]:
        raise ValueError(f"k0 = {k0:.4g} lies outside the shells' k = {shell_k[0]:.4g}..{shell_k[-1]:.4g}")
    if np.any(mean <= 0):
        return float("nan")
    return float(np.exp(np.interp(np.log(k0), np.log(shell_k), np.log(mean))))


def _bootstrap(samples: list[np.ndarray], statistic: Callable[..., float], confidence: float,
               resamples: int, seed: int = 0) -> Ratio:
    """statistic(mean of each ensemble's rows), on all samples and over ``resamples``
    draws that resample each ensemble's samples independently; the expanded interval
    counts the smallest ensemble's samples."""
    rng = np.random.default_rng(seed)
    value = statistic(*(rows.mean(axis=0) for rows in samples))
    draws = np.array([statistic(*(rows[rng.integers(0, len(rows), len(rows))].mean(axis=0) for rows in samples))
                      for _ in range(resamples)])
    interval = percentile_interval(draws, confidence, min(len(rows) for rows in samples))
    if interval is None:
        raise ValueError("no bootstrap draw gave a positive mean to fit")
    return Ratio(value, *interval)


def lowest_shell_excess(shells: ShellRows, confidence: float, resamples: int) -> Ratio:
    """Shell 1 over the power law of shells 2..window extrapolated to shell 1's k [1]."""
    s = _checked(shells)
    trend = slice(1, s.window)
    return _bootstrap([s.rows], lambda m: m[0] / power_law_at(s.shell_k, m, trend, s.shell_k[0]),
                      confidence, resamples)


def shells_below(shells: ShellRows, k0: float) -> int:
    """How many of the lowest shells have a shell-mean k below k0 (at least 1)."""
    return max(1, int(np.sum(shells.shell_k[:shells.window] < k0)))


def shells_below_ratio(shells: ShellRows, below: int, confidence: float, resamples: int) -> Ratio:
    """The mean over shells 1..below over the mean over shells below+1..window [1]."""
    s = _checked(shells)
    if not 1 <= below < s.window:
        raise ValueError(f"N = {s.n_particles}: {below} shells below k0 leave none of the {s.window} of the nu "
                         "window to compare with")
    return _bootstrap([s.rows], lambda m: m[:below].mean() / m[below:s.window].mean(), confidence, resamples)


def fixed_k_comparison(large: ShellRows, small: ShellRows, confidence: float,
                       resamples: int) -> tuple[float, Ratio, Ratio]:
    """(k0, the large box at k0 over the small box's shell 1, the large box at k0 over
    the small box's power law of shells 2..window at k0), k0 = the small box's shell-1 k."""
    a, b = _checked(large), _checked(small)
    k0 = float(b.shell_k[0])
    trend = slice(1, b.window)

    def over_shell_one(m_large, m_small):
        return interpolated_at(a.shell_k, m_large, k0) / m_small[0]

    def over_trend(m_large, m_small):
        return interpolated_at(a.shell_k, m_large, k0) / power_law_at(b.shell_k, m_small, trend, k0)

    return (k0, _bootstrap([a.rows, b.rows], over_shell_one, confidence, resamples),
            _bootstrap([a.rows, b.rows], over_trend, confidence, resamples))


def excess_reading(over_shell_one: Ratio, over_trend: Ratio) -> str:
    """Which reading of a small box's lowest-shell excess the fixed-k comparison allows:
    at a fixed k (the large box at k₀ matches the small box's shell 1, not its trend), with
    the box (the reverse), or neither told apart."""
    bulk, box = over_shell_one.holds(1.0), over_trend.holds(1.0)
    if bulk and not box:
        return "stays at k₀: a bulk feature at that k (the small box's trend is excluded)"
    if box and not bulk:
        return "moves with the box: at k₀ the large box follows the small box's trend, not its shell 1"
    if bulk and box:
        return "cannot tell: the small box's shell 1 and its trend agree within the errors at k₀"
    return "neither: the large box at k₀ matches neither the small box's shell 1 nor its trend"
