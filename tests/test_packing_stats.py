"""Rattlers, coordination and sliding contacts of analysis.packing_stats on networks of known answer."""

from __future__ import annotations

import numpy as np
import pytest

from analysis.packing_stats import mean_interval, rattler_mask, sliding_fraction


def test_rattlers_are_removed_until_none_is_left():
    """A triangle 0-1-2 with disk 3 hanging on 0 and disk 4 alone: with friction (two
    contacts hold a disk) 3 and 4 rattle; without (three needed) the triangle goes too,
    once 3 is gone."""
    i, j = np.array([0, 0, 1, 0]), np.array([1, 2, 2, 3])
    assert list(np.nonzero(rattler_mask(i, j, 5, 2))[0]) == [3, 4]
    assert rattler_mask(i, j, 5, 3).all()
    # a square of four disks each touching the other three is frictionlessly stable
    i4, j4 = np.array([0, 0, 0, 1, 1, 2]), np.array([1, 2, 3, 2, 3, 3])
    assert not rattler_mask(i4, j4, 4, 3).any()


def test_sliding_contacts_are_those_at_the_coulomb_limit():
    branch = np.array([[1.0, 0.0], [0.0, 2.0], [1.0, 1.0]])
    normal = branch / np.linalg.norm(branch, axis=1)[:, None]
    tangent = np.column_stack([-normal[:, 1], normal[:, 0]])
    f_n, f_t = np.array([-2.0, -1.0, -3.0]), np.array([0.5 * 2.0, -1.0, 0.999 * 3.0])  # |F_t|/|F_n| 0.5, 1, 0.999
    force = f_n[:, None] * normal + f_t[:, None] * tangent
    assert sliding_fraction(branch, force, 0.5) == 1.0  # every one at or above 0.5 (the first at it)
    assert sliding_fraction(branch, force, 0.9995) == pytest.approx(1 / 3)
    assert sliding_fraction(branch, force, 1.0) == pytest.approx(1 / 3)  # only the 2nd, at exactly 1
    assert sliding_fraction(branch, force, 0.0) == 0.0


def test_mean_interval_is_the_student_t_interval():
    values = np.array([1.0, 2.0, 3.0, 4.0])
    mean, low, high = mean_interval(values, 0.95)
    assert mean == 2.5 and high - mean == pytest.approx(3.182446 * np.std(values, ddof=1) / 2, rel=1e-6)


def test_weighted_trend_recovers_a_line_and_weighs_by_the_errors():
    from analysis.figures.finite_size import weighted_trend

    x = np.array([0.01, 0.02, 0.04, 0.08])
    a, b, error = weighted_trend(x, 1.0 - 5.0 * x, np.full(4, 0.1))
    assert a == pytest.approx(1.0) and b == pytest.approx(-5.0) and error > 0
    # an outlier with a huge error bar barely moves the intercept
    y = 1.0 - 5.0 * x
    y[-1] += 10.0
    a, _, _ = weighted_trend(x, y, np.array([0.1, 0.1, 0.1, 1e4]))
    assert a == pytest.approx(1.0, abs=1e-6)


def test_finite_size_figure_draws_intervals_that_exclude_their_estimate(tmp_path):
    """A percentile interval may exclude its estimate, a cell may be empty, an interval open
    and an estimate infinite (grid fits at their bound): the figure is still drawn (bars
    clipped at 0, the empty row left out, open ends with arrowheads, the infinite estimate
    named in a note), with a trend for 3 sizes; mu = 0's torque alpha is not drawn."""
    import csv

    from analysis.figures import make

    names = ("nu_block", "eta_grid", "torque_alpha")
    rows = []
    for n, nu in ((1024, 0.5), (2048, 0.7), (4096, 0.8)):
        row = {"condition": "frictional_A", "mu": 1.0, "n_particles": n}
        for name in names:
            row |= {name: nu, f"{name}_low": nu + 0.05, f"{name}_high": nu + 0.3}  # excludes the estimate
        rows.append(row)
    rows.append({"condition": "frictionless", "mu": 0.0, "n_particles": 1024, **{name: "" for name in names}})
    # open intervals and an estimate at the grid fit's bound (eta_grid = 2 - inf), and mu = 0's round-off alpha
    for n, value in ((1024, 1.9), (2048, float("-inf"))):
        rows.append({"condition": "frictionless_open", "mu": 0.0, "n_particles": n,
                     **{name: value for name in names}, **{f"{name}_low": float("-inf") for name in names},
                     **{f"{name}_high": 2.2 for name in names}})
    path = tmp_path / "exponents.csv"
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=sorted({k for r in rows for k in r}))
        writer.writeheader()
        writer.writerows(rows)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from analysis.figures import finite_size

    data = finite_size.read({"exponents": path}, {})
    fig = plt.figure(figsize=finite_size.SIZE)
    finite_size.draw(fig, data)
    eta_axis, torque_axis = fig.axes[1], fig.axes[2]
    assert any("frictionless_open: N = 2048" in t.get_text() for t in eta_axis.texts)
    assert not any("frictionless" in str(line.get_label()) for line in torque_axis.get_lines() + torque_axis.containers)
    plt.close(fig)
    make("finite_size", {"exponents": path}, {}, tmp_path / "finite_size")
    assert (tmp_path / "finite_size.pdf").stat().st_size > 0 and (tmp_path / "finite_size.png").stat().st_size > 0


def test_every_figure_module_has_the_uniform_parts_and_draws_data_without_files():
    """analysis.figures: SIZE, read(inputs, params) and draw(fig, data) in every module;
    draw takes data of any origin (here built in memory, no file read)."""
    import importlib
    import inspect

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from analysis.figures import FIGURES

    for name in FIGURES:
        module = importlib.import_module(f"analysis.figures.{name}")
        assert len(module.SIZE) == 2, name
        assert list(inspect.signature(module.read).parameters) == ["inputs", "params"], name
        assert list(inspect.signature(module.draw).parameters) == ["fig", "data"], name
    trace = importlib.import_module("analysis.figures.protocol_trace")
    kinds = np.array(["relax", "compress", "relax", "final"])
    columns = {"kind": kinds, "pressure": np.array([0.0, 0.0, 3.0, 10.0]), "contacts": np.array([0, 10, 40, 50]),
               "packing_fraction": np.array([0.5, 0.6, 0.8, 0.81])}
    fig = plt.figure(figsize=trace.SIZE)
    trace.draw(fig, {"made in memory": ({"n_particles": 32, "mu": 1.0, "protocol": "standard",
                                         "target_pressure": 10.0}, columns)})
    assert len(fig.axes) == 2 and fig.axes[0].get_lines()
    plt.close(fig)


def test_a_log_axis_labels_the_decades_alone_where_the_data_span_many():
    """figures.common.log_axis: 1, 2, 5 x 10^n over a short range (a decade or less may hold
    no power of ten to label), powers of ten alone over seven decades (the torque spectrum
    of Fig. 5b), where 1-2-5 labels would overlap."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from analysis.figures.common import log_axes

    def labelled_ticks(y):
        fig, ax = plt.subplots()
        ax.plot([0.1, 8.0], y)
        log_axes(ax)
        low, high = ax.get_ylim()
        ticks = [t for t in ax.yaxis.get_major_locator()() if low <= t <= high]
        plt.close(fig)
        return np.array(ticks)

    short = labelled_ticks([20.0, 90.0])
    assert np.allclose(short, [20.0, 50.0])
    wide = labelled_ticks([1e-7, 2.0])
    assert len(wide) >= 7 and np.allclose(np.log10(wide), np.round(np.log10(wide)))
