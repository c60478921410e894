"""Where a low-k excess sits (analysis.low_k), on synthetic shells of known answer, at the
shell-mean k of the reference's boxes: one power law down to the box (no excess, whatever
nu), an excess of the box's lowest shell, one that moves with the box, a bulk rise at
fixed k, and the readings' other branches."""

import numpy as np
import pytest

from analysis.correlations import shell_index
from analysis.fits import expanded_tail
from analysis.low_k import (
    UNDEFINED_TOLERANCE,
    ShellRows,
    _bootstrap,
    band_shells,
    compared_at,
    excess_reading,
    interpolated_at,
    lowest_shells_excess,
    over_trend,
    power_law,
    shell_over_band_trend,
    shells_below,
    size_comparison,
)

NOISE = 0.05  # lognormal scatter of one sample's shell value
L1024, L2048, L16000 = 27.15, 38.37, 106.6  # the reference's mean box lengths


def shell_k(box: float, n_max: int = 48) -> np.ndarray:
    """The shell-mean k of shells 1..n_max on the study's grid k = 2 pi n / L (as
    analysis.correlations averages them)."""
    k = 2 * np.pi * np.arange(-n_max, n_max + 1) / box
    index = shell_index(k, box)
    kabs = np.hypot(*np.meshgrid(k, k, indexing="ij"))
    return np.array([kabs[index == s].mean() for s in range(1, n_max + 1)])


def window_of(box: float) -> int:
    """The reference's nu window: the shells with k <= 1 (shells 1-6 at N = 2048, 1-16 at 16000)."""
    return int(np.sum(shell_k(box) <= 1.0))


def rows_of(law, box: float, samples: int = 24, seed: int = 0, shell_one: float = 1.0,
            noise: float = NOISE) -> ShellRows:
    """Samples of law(k) with lognormal ``noise``, shell 1 times ``shell_one`` (an excess of the box)."""
    k = shell_k(box)
    rng = np.random.default_rng(seed)
    rows = law(k) * np.exp(noise * rng.normal(size=(samples, k.size)))
    rows[:, 0] *= shell_one
    return ShellRows(k, rows, window_of(box), int(box**2))


def power(nu: float):
    return lambda k: 0.6 * k ** (-nu)


def steeper_below(kb: float, nu_low: float):
    """k^-0.1 above k_b and k^-nu_low below, continuous: a bulk rise at fixed k."""
    return lambda k: np.where(k >= kb, k**-0.1, kb**-0.1 * (k / kb) ** -nu_low)


def test_the_windows_are_the_reference_s():
    assert [window_of(b) for b in (L1024, L2048, L16000)] == [4, 6, 16]
    assert shells_below(rows_of(power(0), L16000), shell_k(L2048)[0]) == 3  # k = 0.071-0.179 below 0.198


def test_power_law_and_interpolation():
    k = shell_k(L2048)
    y = 2.0 * k**-0.7
    assert power_law(k, y, slice(1, 6))(k[0]) == pytest.approx(y[0], rel=1e-12)
    k0 = 0.5 * (k[2] + k[3])
    far = y.copy()
    far[10:] = -1.0  # only the two shells around k0 enter
    assert interpolated_at(k, far, k0) == pytest.approx(2.0 * k0**-0.7, rel=1e-12)
    with pytest.raises(ValueError, match="outside the shells"):
        interpolated_at(k, y, 0.5 * k[0])


def test_over_trend_uses_exactly_the_shells_asked_for():
    """On arbitrary positive shells, against a fit written out here; the shells beyond the
    window are 100x off so that a trend reaching past it would show."""
    rng = np.random.default_rng(5)
    k = shell_k(L16000)
    y = rng.uniform(0.5, 2.0, k.size)
    y[16:] *= 100
    rows = ShellRows(k, np.tile(y, (3, 1)), 16, 16000)
    for below in (1, 3):
        slope, intercept = np.polyfit(np.log(k[below:16]), np.log(y[below:16]), 1)
        expected = np.mean(y[:below] / np.exp(intercept + slope * np.log(k[:below])))
        r = lowest_shells_excess(rows, below, 0.95, 20)
        assert r.value == pytest.approx(expected, rel=1e-12) and r.low == pytest.approx(expected, rel=1e-12)
    assert over_trend(k, y, slice(0, 1), slice(1, 16)) == pytest.approx(lowest_shells_excess(rows, 1, 0.95, 5).value)


def test_size_comparison_uses_exactly_the_shells_asked_for():
    """Noiseless arbitrary shells against fits written out here: e from N = 2048's shells
    2-6, X from N = 16000's shells on k in [k(2), k(6)] of N = 2048, interpolated between
    the two shells around k0; every shell outside those 100x off."""
    rng = np.random.default_rng(6)
    ks, kl = shell_k(L2048), shell_k(L16000)
    ys, yl = rng.uniform(0.5, 2.0, ks.size), rng.uniform(0.5, 2.0, kl.size)
    ys[6:] *= 100
    band = (kl >= ks[1]) & (kl <= ks[5])
    around = np.flatnonzero(kl >= ks[0])[0] - 1 + np.arange(2)
    yl[~band & ~np.isin(np.arange(kl.size), around)] *= 100
    small, large = (ShellRows(ks, np.tile(ys, (4, 1)), 6, 2048), ShellRows(kl, np.tile(yl, (4, 1)), 16, 16000))

    def fit(k, y, k0):
        slope, intercept = np.polyfit(np.log(k), np.log(y), 1)
        return np.exp(intercept + slope * np.log(k0))

    k0 = ks[0]
    e = ys[0] / fit(ks[1:6], ys[1:6], k0)
    at_k0 = np.exp(np.interp(np.log(k0), np.log(kl[around]), np.log(yl[around])))
    x = at_k0 / fit(kl[band], yl[band], k0)
    c = size_comparison(large, small, 0.95, 20)
    assert c.small_excess.value == pytest.approx(e, rel=1e-12)
    assert c.large_at_k0.value == pytest.approx(x, rel=1e-12)
    assert c.large_over_small.value == pytest.approx(x / e, rel=1e-12)


@pytest.mark.parametrize("nu", [-0.12, 0.19, 0.6])
def test_one_power_law_has_no_excess_whatever_its_nu(nu):
    """A plain ratio of shells 1-3 to shells 4-16 would be 1.34 at nu = 0.19: the trend
    statistic is 1 for any nu."""
    rows = rows_of(power(nu), L16000, samples=8, seed=1)
    for below in (1, 3):
        r = lowest_shells_excess(rows, below, 0.95, 400)
        assert r.holds(1.0) and abs(r.value - 1) < 0.1
    plain = rows.rows.mean(axis=0)
    if nu == 0.19:
        assert plain[:3].mean() / plain[3:16].mean() == pytest.approx(1.34, abs=0.05)


def test_an_excess_of_the_lowest_shell_is_recovered():
    r = lowest_shells_excess(rows_of(power(0.2), L16000, shell_one=1.5), 1, 0.95, 400)
    assert not r.holds(1.0) and r.holds(1.5) and r.value == pytest.approx(1.5, rel=0.05)


def comparison(large: ShellRows, small: ShellRows):
    c = size_comparison(large, small, 0.95, 400)
    return c, excess_reading(c)


def test_an_excess_that_moves_with_the_box():
    """Bulk k^-0.2 at both sizes, N = 2048's shell 1 x 1.5: N = 16000 at k0 = 0.198 follows
    its trend, X = 1 and X / e = 1/1.5."""
    small = rows_of(power(0.2), L2048, samples=16, seed=1, shell_one=1.5)
    large = rows_of(power(0.2), L16000, samples=8, seed=2)
    c, reading = comparison(large, small)
    assert c.k0 == pytest.approx(shell_k(L2048)[0])
    assert c.small_excess.holds(1.5) and not c.small_excess.holds(1.0)
    assert c.large_at_k0.holds(1.0) and c.large_over_small.holds(1 / 1.5) and not c.large_over_small.holds(1.0)
    assert reading.startswith("moves with the box")


def test_a_bulk_rise_at_fixed_k_stays_at_k0():
    """C steepens below k = 0.3 at both sizes: N = 2048's shell 1 (0.198) is above its trend
    of shells 2-6 (k >= 0.35) by (0.198/0.3)^-1.4 ~ 1.8, and so is N = 16000 at k0."""
    law = steeper_below(0.3, 1.5)
    small = rows_of(law, L2048, samples=16, seed=3)
    large = rows_of(law, L16000, samples=8, seed=4)
    c, reading = comparison(large, small)
    expected = (c.k0 / 0.3) ** -1.4
    assert expected == pytest.approx(1.79, abs=0.03)
    assert c.small_excess.holds(expected) and c.large_at_k0.holds(expected)
    assert c.large_over_small.holds(1.0) and not c.large_at_k0.holds(1.0)
    assert reading.startswith("stays at k₀")


def test_the_other_readings():
    no_excess = rows_of(power(0.2), L2048, samples=16, seed=5)
    assert comparison(rows_of(power(0.2), L16000, seed=6), no_excess)[1].startswith("no reading")
    small = rows_of(power(0.2), L2048, samples=40, seed=7, shell_one=1.15)  # e = 1.18 [1.15, 1.21]
    vague = rows_of(power(0.2), L16000, samples=8, seed=10, noise=0.3)  # X within +-30 %: holds 1 and 1.18
    c, reading = comparison(vague, small)
    assert c.large_at_k0.holds(1.0) and c.large_at_k0.holds(c.small_excess.value) and reading.startswith("cannot tell")
    other = rows_of(steeper_below(0.3, 3.0), L16000, samples=8, seed=9)  # X ~ 3.5 at k0 against e = 1.18
    assert comparison(other, small)[1].startswith("neither")


def test_a_deficit_of_the_smaller_box_gives_no_reading():
    """N = 2048's shell 1 significantly below its trend (x 0.7): nothing to follow, whatever
    the larger box does at k0."""
    small = rows_of(power(0.2), L2048, samples=40, seed=15, shell_one=0.7)
    for large in (rows_of(power(0.2), L16000, samples=8, seed=16),
                  rows_of(power(0.2), L16000, samples=8, seed=17, shell_one=0.5)):
        c, reading = comparison(large, small)
        assert c.small_excess.high < 1 and reading.startswith("no reading")


def test_each_shell_over_the_trend_of_a_band():
    """N = 16000's shells 1-3 each over the power law of its shells on N = 2048's trend band,
    against a fit written out here (shells outside the band 100x off, except the one tested)."""
    rng = np.random.default_rng(18)
    kl, ks = shell_k(L16000), shell_k(L2048)
    band = (ks[1], ks[5])
    inside = (kl >= band[0]) & (kl <= band[1])
    y = rng.uniform(0.5, 2.0, kl.size)
    y[~inside] *= 100
    rows = ShellRows(kl, np.tile(y, (3, 1)), 16, 16000)
    assert band_shells(rows, band) == slice(int(np.flatnonzero(inside)[0]), int(np.flatnonzero(inside)[-1]) + 1)
    slope, intercept = np.polyfit(np.log(kl[inside]), np.log(y[inside]), 1)
    for shell in (1, 2, 3):
        expected = y[shell - 1] / np.exp(intercept + slope * np.log(kl[shell - 1]))
        assert shell_over_band_trend(rows, shell, band, 0.95, 10).value == pytest.approx(expected, rel=1e-12)
    with pytest.raises(ValueError, match="lies in the trend band"):
        shell_over_band_trend(rows, int(np.flatnonzero(inside)[0]) + 1, band, 0.95, 10)
    with pytest.raises(ValueError, match="a trend on a band needs 3"):
        band_shells(rows, (kl[3] * 1.001, kl[5]))


def test_undefined_draws_are_counted_and_flagged():
    """A trend shell whose mean turns negative in the draws that repeat one negative sample:
    those draws are left out, counted, and past UNDEFINED_TOLERANCE the interval is flagged."""
    rows = rows_of(power(0.0), L2048, samples=6, seed=19)
    rows.rows[-1, 1] = -3.0  # shell 2: mean (5 x 0.6 - 3) / 6 > 0 only just
    r = lowest_shells_excess(rows, 1, 0.95, 400)
    assert 0 < r.undefined < 400 and r.resamples == 400
    assert r.undefined > UNDEFINED_TOLERANCE * 400 and r.unreliable()
    assert f"unreliable: {r.undefined} of 400 draws undefined" in r.text()


def test_both_ensembles_are_resampled_and_the_smaller_sets_the_tails():
    """X / e has a spread when either ensemble alone is noisy (each is resampled), and two
    ensembles' interval takes the tails of the smaller one's sample count."""
    noisy_small = rows_of(power(0.2), L2048, samples=16, seed=10, shell_one=1.5)
    exact_small = ShellRows(noisy_small.shell_k, np.tile(noisy_small.rows.mean(axis=0), (16, 1)),
                            noisy_small.window, noisy_small.n_particles)
    noisy_large = rows_of(power(0.2), L16000, samples=8, seed=12)
    exact_large = rows_of(power(0.2), L16000, samples=8, seed=11, noise=0.0)
    for large, small in ((exact_large, noisy_small), (noisy_large, exact_small)):
        r = size_comparison(large, small, 0.95, 400).large_over_small
        assert r.high - r.low > 0.01
    exact = size_comparison(exact_large, exact_small, 0.95, 100).large_over_small
    assert exact.high - exact.low < 1e-9
    many = rows_of(power(0.2), L2048, samples=40, seed=13).rows
    alone = _bootstrap([many], lambda a: a[0], 0.95, 2000)
    paired = _bootstrap([many, many[:4]], lambda a, b: a[0], 0.95, 2000)
    assert expanded_tail(0.95, 4) < expanded_tail(0.95, 40) / 3
    assert paired.high - paired.low > 1.3 * (alone.high - alone.low)


def test_the_interval_is_the_percentile_one():
    """A skewed statistic (the ratio of two noisy means over 5 samples): its interval is not
    symmetric about the value."""
    rows = rows_of(power(0.0), L2048, samples=5, seed=14, noise=0.8)
    r = _bootstrap([rows.rows], lambda m: m[0] / m[1], 0.95, 2000)
    assert (r.high - r.value) > 1.3 * (r.value - r.low)


def test_what_cannot_be_measured_is_refused():
    with pytest.raises(ValueError, match="shell 1 and a trend need 3"):
        lowest_shells_excess(ShellRows(shell_k(L1024), np.ones((4, 48)), 2, 1024), 1, 0.95, 50)
    with pytest.raises(ValueError, match="for the trend"):
        lowest_shells_excess(rows_of(power(0), L2048), 5, 0.95, 50)
    problem = compared_at(rows_of(power(0), L2048), rows_of(power(0), L1024))
    assert "below the larger box's shell 2" in problem


def test_the_figure_draws_each_condition_with_its_sizes():
    """analysis.figures.low_k_sizes from data made in memory: one panel per condition, one
    curve per size, a dotted vertical at each smaller box's lowest shell."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from analysis.figures import low_k_sizes

    def size(box):
        k = shell_k(box)
        return {"k": k, "mean": 0.6 * k**-0.2, "error": 0.01 * k**-0.2, "samples": 8, "label": "μ = 1.0, N = 1"}

    data = {"conditions": {"a": {1024: size(L1024), 16000: size(L16000)}, "b": {2048: size(L2048), 16000: size(L16000)},
                           "c": {16000: size(L16000)}}}
    fig = plt.figure(figsize=low_k_sizes.SIZE)
    low_k_sizes.draw(fig, data)
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 3 and len(fig.axes) == 4
    assert [len(ax.containers) for ax in visible] == [2, 2, 1]  # one errorbar per size
    verticals = [[line for line in ax.get_lines() if line.get_linestyle() == ":"] for ax in visible]
    assert [len(v) for v in verticals] == [1, 1, 0]
    assert verticals[0][0].get_xdata()[0] == pytest.approx(shell_k(L1024)[0])
    plt.close(fig)
