"""Where a low-k excess sits (analysis.low_k), on synthetic shells of known answer: one
power law down to the box, an excess carried by the box's lowest shell at every size,
and a bulk feature at fixed k that a small box sees in its lowest shell."""

import numpy as np
import pytest

from analysis.low_k import (
    ShellRows,
    excess_reading,
    fixed_k_comparison,
    interpolated_at,
    lowest_shell_excess,
    power_law_at,
    shells_below,
    shells_below_ratio,
)

SHELLS = 16
NOISE = 0.05  # lognormal scatter of one sample's shell value


def shell_k(box: float) -> np.ndarray:
    """Shell-mean k of shells 1..SHELLS of an L = box cell (1.2 x 2 pi n / L, as the
    reference's shell 1 sits at about 1.2 x 2 pi / L)."""
    return 1.2 * 2 * np.pi * np.arange(1, SHELLS + 1) / box


def rows_of(law, box: float, window: int, samples: int = 24, seed: int = 0, shell_one: float = 1.0) -> ShellRows:
    """Samples of law(k) with NOISE, shell 1 times ``shell_one`` (an excess of the box)."""
    k = shell_k(box)
    rng = np.random.default_rng(seed)
    rows = law(k) * np.exp(NOISE * rng.normal(size=(samples, k.size)))
    rows[:, 0] *= shell_one
    return ShellRows(k, rows, window, int(box**2))


def power_law(nu: float):
    return lambda k: 0.6 * k ** (-nu)


def broken_law(k: np.ndarray) -> np.ndarray:
    """k^-0.1 above k_b = 0.3 and k^-1.5 below, continuous: a bulk rise at fixed k."""
    kb = 0.3
    return np.where(k >= kb, k ** -0.1, kb ** -0.1 * (k / kb) ** -1.5)


def test_power_law_and_interpolation_are_exact_on_a_power_law():
    k = shell_k(38.0)
    y = 2.0 * k**-0.7
    assert power_law_at(k, y, slice(1, 6), k[0]) == pytest.approx(y[0], rel=1e-12)
    k0 = 0.5 * (k[2] + k[3])
    assert interpolated_at(k, y, k0) == pytest.approx(2.0 * k0**-0.7, rel=1e-12)
    with pytest.raises(ValueError, match="outside the shells"):
        interpolated_at(k, y, 0.5 * k[0])


def test_one_power_law_has_no_lowest_shell_excess_and_an_excess_is_recovered():
    plain = lowest_shell_excess(rows_of(power_law(0.4), 106.0, 16), 0.95, 400)
    assert plain.holds(1.0) and abs(plain.value - 1) < 0.05
    boxed = lowest_shell_excess(rows_of(power_law(0.4), 106.0, 16, shell_one=1.5), 0.95, 400)
    assert not boxed.holds(1.0) and boxed.holds(1.5) and boxed.value == pytest.approx(1.5, rel=0.05)


def test_shells_below_ratio_is_the_ratio_of_means_on_noiseless_shells():
    k = shell_k(106.0)
    law = power_law(1.0)(k)
    rows = ShellRows(k, np.tile(law, (4, 1)), 16, 16000)
    below = shells_below(rows, 0.198)
    assert below == int(np.sum(k < 0.198)) == 2
    ratio = shells_below_ratio(rows, below, 0.95, 50)
    expected = law[:2].mean() / law[2:16].mean()
    assert ratio.value == pytest.approx(expected, rel=1e-12)
    assert ratio.low == pytest.approx(expected, rel=1e-12) and ratio.high == pytest.approx(expected, rel=1e-12)
    with pytest.raises(ValueError, match="leave none"):
        shells_below_ratio(rows, 16, 0.95, 50)


def test_an_excess_of_the_small_box_that_moves_with_the_box():
    """Bulk k^-0.1 at both sizes, the small box's shell 1 x 1.4: the large box at k0 sits
    on the small box's trend, 1/1.4 of its shell 1."""
    small = rows_of(power_law(0.1), 38.0, 6, samples=16, seed=1, shell_one=1.4)
    large = rows_of(power_law(0.1), 106.0, 16, samples=8, seed=2)
    k0, over_shell_one, over_trend = fixed_k_comparison(large, small, 0.95, 400)
    assert k0 == pytest.approx(small.shell_k[0])
    assert over_shell_one.holds(1 / 1.4) and not over_shell_one.holds(1.0)
    assert over_trend.holds(1.0)
    assert excess_reading(over_shell_one, over_trend).startswith("moves with the box")


def test_a_bulk_rise_at_fixed_k_that_the_small_box_sees_in_its_lowest_shell():
    """The broken law at both sizes: the small box's shell 1 (k = 0.198 < k_b) is above its
    trend of shells 2-6 (k >= 0.4) by (0.198/0.3)^-1.4 ~ 1.8; the large box at k0 matches
    that shell, not the trend."""
    small = rows_of(broken_law, 38.0, 6, samples=16, seed=3)
    large = rows_of(broken_law, 106.0, 16, samples=8, seed=4)
    k0, over_shell_one, over_trend = fixed_k_comparison(large, small, 0.95, 400)
    expected = broken_law(np.array([k0]))[0] / power_law_at(small.shell_k, broken_law(small.shell_k),
                                                            slice(1, 6), k0)
    assert expected == pytest.approx(1.8, rel=0.05)
    assert over_shell_one.holds(1.0)
    assert not over_trend.holds(1.0) and over_trend.holds(expected)
    assert excess_reading(over_shell_one, over_trend).startswith("stays at k₀")


def test_too_short_a_window_is_refused():
    with pytest.raises(ValueError, match="needs m >= 3"):
        lowest_shell_excess(rows_of(power_law(0.1), 27.0, 2), 0.95, 50)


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

    data = {"conditions": {"a": {1024: size(27.0), 16000: size(106.0)}, "b": {2048: size(38.0), 16000: size(106.0)},
                           "c": {16000: size(106.0)}}}
    fig = plt.figure(figsize=low_k_sizes.SIZE)
    low_k_sizes.draw(fig, data)
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 3 and len(fig.axes) == 4
    assert [len(ax.containers) for ax in visible] == [2, 2, 1]  # one errorbar per size
    verticals = [[line for line in ax.get_lines() if line.get_linestyle() == ":"] for ax in visible]
    assert [len(v) for v in verticals] == [1, 1, 0]
    assert verticals[0][0].get_xdata()[0] == pytest.approx(shell_k(27.0)[0])
    plt.close(fig)
