"""Power-law exponents with bootstrap confidence intervals over samples.

* nu from C_ring_11(k) ~ k^-nu at low k, and from the average of the 11, 12, 21, 22
  block as the paper does (Sec. IV.B);
* eta from V_P(R) ~ R^-eta, Eq. (eqvar), as a log slope (the paper's estimator, biased
  on a finite grid), and as 2 - nu_V where nu_V fits the measured V_P^(k!=0) to the V_P
  that C_ring_11 ~ k^-nu produces on the same grid and filter
  (:class:`analysis.variance.GridVarianceModel`): unbiased for a power law, so that
  nu + eta = 2 becomes a test;
* the low-k exponent alpha of the torque autocorrelation C_ring_44 ~ k^alpha
  (hyperuniform when alpha > 0).

Each fit is a least-squares line through (log x, log y) over a window [x_lo, x_hi];
its interval comes from resampling the samples with replacement: the expanded percentile
bootstrap (Hesterberg, Am. Stat. 69, 371 (2015)), whose tail level is set so that
a normal statistic gets the Student-t interval with the sqrt(n/(n-1)) correction, because
the plain percentile interval undercovers over the 10-20 samples of a study (measured:
0.845-0.91 for a nominal 95 % over 10 samples, the expanded one 0.90-0.945;
benchmarks/interval_coverage.py, docs/analysis-files.md).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar
from scipy.stats import norm, t


@dataclass(frozen=True)
class Exponent:
    value: float  # the fitted exponent on all samples
    low: float  # lower end of the confidence interval
    high: float  # upper end
    confidence: float  # e.g. 0.95
    n_points: int  # points in the fit window
    window: tuple[float, float]
    # Monte Carlo standard errors of the ends, from the finite number of resamples
    # (quantile_mc_error): how far another draw of the resamples could move them
    low_mc: float = 0.0
    high_mc: float = 0.0


def log_slope(x: np.ndarray, y: np.ndarray) -> float:
    """Least-squares slope of log y against log x; NaN if any y <= 0."""
    if np.any(y <= 0):
        return float("nan")
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


GRID_MODEL_BOUNDS = (-1.0, 4.0)  # nu_V searched here: C_ring_11 from k^1 (steep hyperuniform) to k^-4


def grid_model_exponent(model: Callable[[float, np.ndarray], np.ndarray], inside: np.ndarray,
                        y: np.ndarray, bounds: tuple[float, float] = GRID_MODEL_BOUNDS) -> float:
    """The nu whose model curve ``model(nu, inside)`` (up to an amplitude) fits y best in
    log space, least squares; NaN if any y <= 0; -inf or +inf where the best fit lies at a
    bound (the data ask for an exponent beyond the range searched, so the estimate is only
    a bound, and an interval reaching it is open on that side)."""
    if np.any(y <= 0):
        return float("nan")
    log_y = np.log(y)

    def cost(nu: float) -> float:
        residual = log_y - np.log(model(nu, inside))
        return float(np.sum((residual - residual.mean()) ** 2))

    best = float(minimize_scalar(cost, bounds=bounds, method="bounded", options={"xatol": 1e-6}).x)
    at_bound = 1e-4 * (bounds[1] - bounds[0])
    if best - bounds[0] < at_bound:
        return float("-inf")
    if bounds[1] - best < at_bound:
        return float("inf")
    return best


def expanded_tail(confidence: float, units: int) -> float:
    """The lower tail probability of the expanded percentile interval over ``units``
    resampled units (samples or seed pairs): Phi(-sqrt(n/(n-1)) t_{n-1}(1 - alpha/2)),
    alpha = 1 - confidence; it tends to alpha/2 as n grows (0.0086 for n = 10 at 95 %)."""
    if units < 2:
        raise ValueError(f"a bootstrap interval needs at least 2 resampled units, got {units}")
    alpha = 1 - confidence
    return float(norm.cdf(-np.sqrt(units / (units - 1)) * t.ppf(1 - alpha / 2, units - 1)))


def percentile_interval(draws: np.ndarray, confidence: float, units: int | None) -> tuple[float, float] | None:
    """The central ``confidence`` interval of the bootstrap draws over ``units`` resampled
    units, expanded for small samples (``expanded_tail``; ``units=None``: the plain
    percentile interval, for comparison); draws may be infinite (a fit at a bound), and an
    end falling among them is infinite.  None if no draw is a number."""
    draws = np.asarray(draws, dtype=float)
    draws = draws[~np.isnan(draws)]
    if draws.size == 0:
        return None
    tail = (1 - confidence) / 2 if units is None else expanded_tail(confidence, units)
    # no interpolation: it would turn an end next to an infinite draw into NaN
    low, high = np.quantile(draws, [tail, 1 - tail], method="inverted_cdf")
    return float(low), float(high)


def quantile_mc_error(draws: np.ndarray, q: float) -> float:
    """The Monte Carlo standard error of the ``q``-quantile of ``draws`` (B bootstrap
    resamples): half the distance between the order statistics one binomial standard
    deviation, sqrt(B q (1 - q)), either side of its rank B q.  For a normal
    statistic it tends to sqrt(q (1 - q) / B) / phi(z_q) standard deviations (0.042 at
    q = 0.025, B = 4000).  Infinite where a neighbouring draw is infinite; NaN draws are
    dropped, as in :func:`percentile_interval`."""
    x = np.asarray(draws, dtype=float)
    x = np.sort(x[~np.isnan(x)])
    b = x.size
    if b < 2:
        return float("nan")
    spread = np.sqrt(b * q * (1 - q))
    lower = int(np.clip(np.floor(b * q - spread), 0, b - 1))
    upper = int(np.clip(np.ceil(b * q + spread), 0, b - 1))
    if not (np.isfinite(x[lower]) and np.isfinite(x[upper])):
        return float("inf")
    return float((x[upper] - x[lower]) / 2)


def interval_mc_errors(draws: np.ndarray, confidence: float, units: int) -> tuple[float, float]:
    """The Monte Carlo standard errors of the two ends of :func:`percentile_interval`
    (expanded, over ``units`` resampled units)."""
    tail = expanded_tail(confidence, units)
    return quantile_mc_error(draws, tail), quantile_mc_error(draws, 1 - tail)


def bootstrap_draws(x: np.ndarray, per_sample: np.ndarray, statistic: Callable[[np.ndarray], np.ndarray],
                    window: tuple[float, float], sign: float = -1.0, *, resamples: int, seed: int = 0,
                    estimator: Callable[[np.ndarray, np.ndarray], float] | None = None
                    ) -> tuple[float, np.ndarray, int]:
    """The exponent of ``bootstrap_exponent`` on all samples, its ``resamples`` bootstrap
    draws, and the number of points in the window."""
    inside = (x >= window[0]) & (x <= window[1])
    if inside.sum() < 2:
        raise ValueError(f"fit window {window} holds {inside.sum()} points; need at least 2")
    if estimator is None:
        def estimator(mask, y):
            return log_slope(x[mask], y)
    value = sign * estimator(inside, statistic(per_sample)[inside])
    rng = np.random.default_rng(seed)
    s = per_sample.shape[0]
    draws = np.array([sign * estimator(inside, statistic(per_sample[rng.integers(0, s, s)])[inside])
                      for _ in range(resamples)])
    return value, draws, int(inside.sum())


def bootstrap_exponent(x: np.ndarray, per_sample: np.ndarray, statistic: Callable[[np.ndarray], np.ndarray],
                       window: tuple[float, float], sign: float = -1.0, *, confidence: float,
                       resamples: int, seed: int = 0,
                       estimator: Callable[[np.ndarray, np.ndarray], float] | None = None) -> Exponent:
    """Exponent sign * d log y / d log x with y = statistic(per_sample rows), per_sample
    of shape (S, ...); the bootstrap redraws the S rows.  ``estimator(inside, y_inside)``
    replaces the log slope (e.g. a grid-model fit; ``sign`` then applies to its value)."""
    value, draws, points = bootstrap_draws(x, per_sample, statistic, window, sign, resamples=resamples, seed=seed,
                                           estimator=estimator)
    interval = percentile_interval(draws, confidence, per_sample.shape[0])
    if interval is None:
        raise ValueError("no bootstrap resample gave a positive quantity to fit")
    low, high = interval
    low_mc, high_mc = interval_mc_errors(draws, confidence, per_sample.shape[0])
    return Exponent(value=value, low=low, high=high, confidence=confidence,
                    n_points=points, window=(float(window[0]), float(window[1])), low_mc=low_mc, high_mc=high_mc)


def paired_exponent_difference(first: tuple[np.ndarray, np.ndarray, tuple[float, float]],
                               second: tuple[np.ndarray, np.ndarray, tuple[float, float]], sign: float = -1.0,
                               *, confidence: float, resamples: int, seed: int = 0
                               ) -> tuple[float, float, float, float, float]:
    """exponent(first) - exponent(second), each ``(x, rows, window)``: sign * d log y / d log x
    of the rows' mean over the window.  Rows are paired (row i of both from the same seed);
    the bootstrap redraws the pairs jointly, so what a pair shares (its start state)
    cancels.  Returns (value, low, high, low_mc, high_mc): the interval's ends with their
    Monte Carlo standard errors (:func:`interval_mc_errors`)."""
    (x1, rows1, w1), (x2, rows2, w2) = first, second
    if rows1.shape[0] != rows2.shape[0]:
        raise ValueError(f"paired rows differ in number: {rows1.shape[0]} and {rows2.shape[0]}")
    in1, in2 = (x1 >= w1[0]) & (x1 <= w1[1]), (x2 >= w2[0]) & (x2 <= w2[1])
    if min(in1.sum(), in2.sum()) < 2:
        raise ValueError(f"fit windows {w1}, {w2} hold {in1.sum()}, {in2.sum()} points; need at least 2")

    def delta(pick):
        return sign * (log_slope(x1[in1], rows1[pick].mean(axis=0)[in1])
                       - log_slope(x2[in2], rows2[pick].mean(axis=0)[in2]))

    s = rows1.shape[0]
    rng = np.random.default_rng(seed)
    draws = [delta(rng.integers(0, s, s)) for _ in range(resamples)]
    low, high = percentile_interval(draws, confidence, s) or (np.nan, np.nan)
    return (delta(np.arange(s)), low, high, *interval_mc_errors(draws, confidence, s))


def paired_mean_difference(first: dict[int, float], second: dict[int, float], confidence: float,
                           resamples: int, seed: int = 0) -> tuple[float, float, float, int]:
    """Mean over the seeds both ensembles share of first[s] - second[s], with its
    expanded percentile bootstrap interval over those seeds (resampled jointly: the pairs share
    their start state), and the number of pairs."""
    common = sorted(set(first) & set(second))
    if len(common) < 2:
        raise ValueError(f"a paired contrast needs >= 2 shared seeds, got {len(common)}")
    d = np.array([first[s] - second[s] for s in common])
    rng = np.random.default_rng(seed)
    draws = d[rng.integers(0, len(d), size=(resamples, len(d)))].mean(axis=1)
    low, high = percentile_interval(draws, confidence, len(d))
    return float(d.mean()), low, high, len(common)
