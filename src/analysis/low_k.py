"""Where a low-k excess of the pressure correlations sits: in the box's lowest shells,
or at a fixed wavenumber.

The statistic is the 11, 12, 21, 22 block of C_ring (Eq. mech: four estimates of
C_ring_11 in a balanced packing; the paper fits it, Sec. IV.B) per sample and shell,
over the ensemble's <P>^2 (held fixed in the bootstrap: the samples' pressures spread
by ~2 %; it cancels from every ratio below and sets the scale of C alone).  Every excess is measured against a power
law fitted on other shells of the same box, so that a uniform C ~ k^-nu, whatever nu,
gives 1 (a plain ratio of the lowest shell to the rest would exceed 1 for any nu > 0):

* shell 1 over the trend: shell 1 over the power law through shells 2..m of the nu
  window, extrapolated to shell 1's k;
* the shells below k0 (the largest box): shells 1..b, whose mean k lies below a smaller
  box's shell-1 k, each over the power law on that smaller box's trend band (like for
  like with its excess), and together over the power law of shells b+1..m at their k,
  averaged; at the paper's N = 16000, b = 3: shells 1-3 (k = 0.071-0.179) below N = 2048's
  0.198, against k = 0.353-0.998;
* the fixed-k comparison of a large box with a smaller one at k0 = the smaller box's
  shell-1 k: the smaller box's shell 1 over its trend (its excess, e), and the large
  box's C at k0 (log-log interpolation between the two shells around k0, neither of them
  its shell 1) over its own power law fitted on the k band of the smaller box's shells
  2..m (X).  An excess that stays at k0 gives X = e > 1; one that moves with the box gives
  X = 1 < e.  Each box is measured against its own trend, so amplitudes that differ
  between sizes (a pressure, a packing fraction) cancel.

Each number has its expanded percentile bootstrap interval over samples (analysis.fits),
two ensembles resampled independently.  Shell-mean k stands for the shell (the shell
average of a steep C lies a few per cent above C at the mean k), alike at every size.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import xarray as xr

from analysis.fits import percentile_interval

MIN_TREND_SHELLS = 2  # a power law through fewer shells is a line through one point
MIN_BAND_SHELLS = 3  # a trend on another box's band, extrapolated further, through 3 shells at least
UNDEFINED_TOLERANCE = 0.01  # the share of undefined bootstrap draws beyond which an interval is flagged


@dataclass(frozen=True)
class ShellRows:
    """One ensemble's block C_ring per sample and shell over <P>^2 [length^2], the
    shell-mean k [1/length] and the number of shells of its nu window counted from shell 1
    (0 where that window does not start at shell 1)."""
    shell_k: np.ndarray  # (shells,)
    rows: np.ndarray  # (samples, shells)
    window: int
    n_particles: int


@dataclass(frozen=True)
class Ratio:
    """A ratio [1] on all samples, the ends of its confidence interval, and how many
    bootstrap draws were undefined (a non-positive mean where a log is taken), left out."""
    value: float
    low: float
    high: float
    undefined: int = 0
    resamples: int = 0

    def unreliable(self) -> bool:
        """More than UNDEFINED_TOLERANCE of the draws undefined: the interval, conditioned
        on the draws left, leans towards larger values."""
        return self.undefined > UNDEFINED_TOLERANCE * self.resamples

    def text(self) -> str:
        dropped = ""
        if self.undefined:
            dropped = (f" (unreliable: {self.undefined} of {self.resamples} draws undefined)" if self.unreliable()
                       else f" ({self.undefined} draws undefined)")
        return f"{self.value:.2f} [{self.low:.2f}, {self.high:.2f}]{dropped}"

    def holds(self, x: float) -> bool:
        return bool(self.low <= x <= self.high)


def shell_rows(ds: xr.Dataset) -> ShellRows:
    """The block C_ring per sample and shell of an ensemble (formats.ensemble) over its
    <P>^2, with the shells of its nu window."""
    k = ds["shell_k"].values
    lo, hi = ds.attrs["nu_block_window"]
    inside = np.flatnonzero((k >= lo) & (k <= hi))
    window = int(inside.size) if inside.size and inside[0] == 0 else 0
    return ShellRows(k, ds["C_pressure_block_per_sample"].values / float(ds.attrs["pressure_mean"]) ** 2,
                     window, int(ds.attrs["n_particles"]))


def unmeasurable(rows: ShellRows) -> str | None:
    """Why the excess of ``rows`` cannot be measured (None if it can): a trend needs
    MIN_TREND_SHELLS shells of the nu window beside shell 1, a bootstrap 2 samples."""
    if rows.window < MIN_TREND_SHELLS + 1:
        return (f"the ν window holds {rows.window} shells from shell 1; shell 1 and a trend need "
                f"{MIN_TREND_SHELLS + 1}")
    if rows.rows.shape[0] < 2:
        return f"{rows.rows.shape[0]} sample; a bootstrap needs 2"
    return None


def _checked(rows: ShellRows) -> ShellRows:
    problem = unmeasurable(rows)
    if problem:
        raise ValueError(f"N = {rows.n_particles}: {problem}")
    return rows


def power_law(shell_k: np.ndarray, mean: np.ndarray, shells: slice) -> Callable[[np.ndarray], np.ndarray] | None:
    """The least-squares power law through (log k, log mean) of ``shells`` (a 0-based
    slice), as a function of k; None if a value there is not positive."""
    y = mean[shells]
    if np.any(y <= 0):
        return None
    slope, intercept = np.polyfit(np.log(shell_k[shells]), np.log(y), 1)
    return lambda k: np.exp(intercept + slope * np.log(k))


def over_trend(shell_k: np.ndarray, mean: np.ndarray, test: slice, trend: slice) -> float:
    """The mean over the shells ``test`` of mean / (the power law of the shells ``trend``)
    at each one's k [1]; NaN where the trend is undefined."""
    law = power_law(shell_k, mean, trend)
    if law is None:
        return float("nan")
    return float(np.mean(mean[test] / law(shell_k[test])))


def interpolated_at(shell_k: np.ndarray, mean: np.ndarray, k0: float) -> float:
    """The mean at k0, linear in (log k, log mean) between the two shells around it; NaN
    if either is not positive."""
    if not shell_k[0] <= k0 <= shell_k[-1]:
        raise ValueError(f"k0 = {k0:.4g} lies outside the shells' k = {shell_k[0]:.4g}..{shell_k[-1]:.4g}")
    right = int(np.searchsorted(shell_k, k0))
    pair = slice(max(right - 1, 0), right + 1)
    if np.any(mean[pair] <= 0):
        return float("nan")
    return float(np.exp(np.interp(np.log(k0), np.log(shell_k[pair]), np.log(mean[pair]))))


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
    if interval is None or not np.isfinite(value):
        raise ValueError("the statistic is undefined on the samples (a non-positive shell mean)")
    return Ratio(float(value), *interval, undefined=int(np.isnan(draws).sum()), resamples=resamples)


def lowest_shells_excess(shells: ShellRows, below: int, confidence: float, resamples: int) -> Ratio:
    """Shells 1..below, each over the power law of shells below+1..window at its k,
    averaged [1]: 1 for any power law down to the box."""
    s = _checked(shells)
    if not 1 <= below <= s.window - MIN_TREND_SHELLS:
        raise ValueError(f"N = {s.n_particles}: {below} lowest shells leave fewer than {MIN_TREND_SHELLS} of the "
                         f"{s.window} of the nu window for the trend")
    test, trend = slice(0, below), slice(below, s.window)
    return _bootstrap([s.rows], lambda m: over_trend(s.shell_k, m, test, trend), confidence, resamples)


def trend_band(shells: ShellRows) -> tuple[float, float]:
    """The k band [1/length] of a box's trend: the shell-mean k of its shells 2 and m."""
    return float(shells.shell_k[1]), float(shells.shell_k[shells.window - 1])


def _inside(shells: ShellRows, band: tuple[float, float]) -> np.ndarray:
    return np.flatnonzero((shells.shell_k >= band[0]) & (shells.shell_k <= band[1]))


def shells_in_band(shells: ShellRows, band: tuple[float, float]) -> int:
    """How many shells have a mean k in ``band`` [1/length]."""
    return int(_inside(shells, band).size)


def band_shells(shells: ShellRows, band: tuple[float, float]) -> slice:
    """The shells whose mean k lies in ``band`` [1/length], as a slice (MIN_BAND_SHELLS
    at least)."""
    inside = _inside(shells, band)
    if inside.size < MIN_BAND_SHELLS:
        raise ValueError(f"N = {shells.n_particles}: {inside.size} shells in k = {band[0]:.3g}-{band[1]:.3g}; "
                         f"a trend on a band needs {MIN_BAND_SHELLS}")
    return slice(int(inside[0]), int(inside[-1]) + 1)


def shell_over_band_trend(shells: ShellRows, shell: int, band: tuple[float, float], confidence: float,
                          resamples: int) -> Ratio:
    """Shell ``shell`` (1-based) over the power law of the shells in the k band ``band``
    [1/length], at its k [1]: at the largest N, each shell below a smaller box's lowest k
    against the trend on that box's own trend band, like for like with its excess."""
    s = _checked(shells)
    trend = band_shells(s, band)
    if shell - 1 >= trend.start:
        raise ValueError(f"N = {s.n_particles}: shell {shell} lies in the trend band")
    test = slice(shell - 1, shell)
    return _bootstrap([s.rows], lambda m: over_trend(s.shell_k, m, test, trend), confidence, resamples)


def shells_below(shells: ShellRows, k0: float) -> int:
    """How many of the lowest shells have a shell-mean k below k0 (at least 1)."""
    return max(1, int(np.sum(shells.shell_k[:shells.window] < k0)))


@dataclass(frozen=True)
class SizeComparison:
    """A large box against a smaller one at k0, the smaller box's shell-1 k [1/length]:
    the smaller box's excess (shell 1 over its trend), the large box's C at k0 over its
    own trend on the same k band, and their ratio."""
    k0: float
    band: tuple[float, float]  # [1/length]: the smaller box's shells 2..m
    small_excess: Ratio
    large_at_k0: Ratio
    large_over_small: Ratio


def compared_at(large: ShellRows, small: ShellRows) -> str | None:
    """Why ``large`` cannot be compared with ``small`` at the smaller box's shell-1 k (None
    if it can): k0 must lie between two shells of the large box above its shell 1 (the
    shell whose own excess is in question), and its trend band must hold 2 of its shells."""
    for box in (large, small):
        problem = unmeasurable(box)
        if problem:
            return f"N = {box.n_particles}: {problem}"
    k0 = small.shell_k[0]
    if k0 < large.shell_k[1]:
        return (f"k₀ = {k0:.3g} lies below the larger box's shell 2 (k = {large.shell_k[1]:.3g}): its value there "
                "would lean on its own shell 1")
    if shells_in_band(large, trend_band(small)) < MIN_BAND_SHELLS:
        return f"the larger box has fewer than {MIN_BAND_SHELLS} shells in the smaller box's trend band"
    return None


def size_comparison(large: ShellRows, small: ShellRows, confidence: float, resamples: int) -> SizeComparison:
    """The large box against the smaller one at k0 (SizeComparison; compared_at must allow it)."""
    problem = compared_at(large, small)
    if problem:
        raise ValueError(f"N = {large.n_particles} against {small.n_particles}: {problem}")
    k0 = float(small.shell_k[0])
    band = trend_band(small)
    large_trend = band_shells(large, band)
    small_test, small_trend = slice(0, 1), slice(1, small.window)

    def at_k0(m_large: np.ndarray) -> float:
        law = power_law(large.shell_k, m_large, large_trend)
        return float("nan") if law is None else interpolated_at(large.shell_k, m_large, k0) / float(law(k0))

    def excess(m_small: np.ndarray) -> float:
        return over_trend(small.shell_k, m_small, small_test, small_trend)

    return SizeComparison(
        k0, band,
        small_excess=_bootstrap([small.rows], excess, confidence, resamples),
        large_at_k0=_bootstrap([large.rows], at_k0, confidence, resamples),
        large_over_small=_bootstrap([large.rows, small.rows], lambda a, b: at_k0(a) / excess(b), confidence,
                                    resamples))


def excess_reading(c: SizeComparison) -> str:
    """Which reading of the smaller box's lowest-shell excess the comparison allows: none
    where that box's shell 1 is not significantly above its trend (e's interval reaches 1 or
    lies below it: nothing to follow); 'stays at k0' where the large box has an excess at k0
    (X excludes 1) as large as the smaller box's (X / e holds 1); 'moves with the box' for
    the reverse; 'cannot tell' where both readings fit; 'neither' where neither does."""
    if c.small_excess.low <= 1.0:
        return "no reading: the smaller box's shell 1 is not significantly above its trend, so there is no excess to follow"
    at_k0, same = not c.large_at_k0.holds(1.0), c.large_over_small.holds(1.0)
    if at_k0 and same:
        return "stays at k₀: the larger box has the smaller box's excess at k₀"
    if not at_k0 and not same:
        return "moves with the box: the larger box follows its trend at k₀, below the smaller box's excess"
    if not at_k0 and same:
        return "cannot tell: at k₀ the larger box is consistent both with its trend and with the smaller box's excess"
    return "neither: the larger box has an excess at k₀ of another size than the smaller box's"
