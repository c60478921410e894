"""Fit windows relative to the cell (analysis.windows)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from analysis.correlations import correlation_matrices
from analysis.windows import FitWindows, estimated_box_length, window_problems


def test_nu_window_holds_exactly_the_shells_asked_for():
    box, n_max = 27.0, 16
    k = 2 * np.pi * np.arange(-n_max, n_max + 1) / box
    shells = correlation_matrices(np.ones((2, 4, len(k), len(k)), dtype=complex)
                                  + np.random.default_rng(0).normal(size=(2, 4, len(k), len(k))), k, box).shell_k
    lo, hi = FitWindows((2, 6), (0.05, 0.25), 12).nu_window(box)
    assert list(np.nonzero((shells >= lo) & (shells <= hi))[0] + 1) == [2, 3, 4, 5, 6]


def test_eta_window_and_radii_scale_with_the_cell():
    windows = FitWindows((1, 4), (0.03, 0.25), 16)
    for box in (14.0, 106.0):
        r_lo, r_hi = windows.eta_window(box)
        assert (r_lo, r_hi) == pytest.approx((0.03 * box, 0.25 * box))
        radii = windows.radii(box)
        assert radii[0] == pytest.approx(min(1.0, r_lo)) and radii[-1] == pytest.approx(r_hi)


@pytest.mark.parametrize("windows,key", [
    (FitWindows((4, 2), (0.05, 0.25), 12), "analysis.nu_shells = [4, 2]"),
    (FitWindows((0, 3), (0.05, 0.25), 12), "analysis.nu_shells = [0, 3]"),
    (FitWindows((1, 40), (0.05, 0.25), 12), "exceeds n_max = 16"),
    (FitWindows((1, 4), (0.25, 0.05), 12), "analysis.eta_window_fraction = [0.25, 0.05]"),
    (FitWindows((1, 4), (0.2, 0.21), 12), "holds 0 of the 12 radii"),
])
def test_bad_or_empty_windows_are_named(windows, key):
    problems = window_problems(windows, n_max=16, box_length=14.0)
    assert any(key in problem for problem in problems), problems


def test_good_windows_pass_and_the_cell_estimate_is_close():
    assert window_problems(FitWindows((1, 16), (0.028, 0.236), 20), n_max=128, box_length=106.0) == []
    # the paper: N = 16000 in L ~ 106 at P = 10 (phi ~ 0.80 - 0.84)
    assert estimated_box_length(16000, 0.35, 0.49) == pytest.approx(106, rel=0.03)
    assert math.isfinite(estimated_box_length(64, 0.35, 0.49))


def test_a_k_cap_lowers_the_last_shell_with_the_cell():
    """analysis.nu_k_max: the paper's k in [2 pi / L, ~1] at every N."""
    windows = FitWindows((1, 8), (0.028, 0.236), 16, nu_k_max=1.0)
    assert windows.nu_shells_at(27.08) == (1, 4)  # N = 1024: 2 pi 4 / 27.08 = 0.93, 5 would be 1.16
    assert windows.nu_shells_at(38.3) == (1, 6)  # N = 2048
    assert windows.nu_shells_at(106.0) == (1, 8)  # the cap never raises the last shell
    assert windows.nu_shells_at(2 * math.pi * 5) == (1, 5)  # k = 1 exactly is inside
    assert FitWindows((1, 8), (0.028, 0.236), 16).nu_shells_at(27.08) == (1, 8)  # no cap
    lo, hi = windows.nu_window(27.08)
    assert hi == pytest.approx(2 * math.pi * 4.5 / 27.08)


def test_a_k_cap_that_leaves_one_shell_is_named():
    problems = window_problems(FitWindows((1, 8), (0.05, 0.25), 12, nu_k_max=0.5), n_max=16, box_length=14.0)
    assert any("analysis.nu_k_max = 0.5: leaves shells 1..1" in p for p in problems), problems
    assert window_problems(FitWindows((1, 8), (0.05, 0.25), 12, nu_k_max=1.0), n_max=16, box_length=14.0) == []
