"""The restitution of Eq. (forces)'s normal law (engine.contact_law.normal_restitution):
what gamma_n' means for a collision, on which the restitution test of the protocol rests."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from engine.contact_law import normal_restitution
from engine.params import engine_parameters

LAW = engine_parameters({}).law()
R1, R2 = 0.35, 0.49


def with_damping(gamma: float):
    return dataclasses.replace(LAW, gamma_n=gamma)


def test_an_undamped_collision_is_elastic():
    for speed in (1e-1, 1e-3, 1e-5):
        assert normal_restitution(with_damping(0.0), R1, R2, speed) == pytest.approx(1.0, abs=1e-9)


def test_restitution_depends_on_gamma_and_speed_through_gamma_v_to_the_fifth():
    """Scaling of a damping ~ sqrt(Delta) with Hertz: e(gamma', v) = e(2 gamma', v / 32)."""
    for gamma, speed in ((50.0, 1e-3), (4600.0, 1e-2), (20000.0, 1e-4)):
        assert normal_restitution(with_damping(gamma), R1, R2, speed) == pytest.approx(
            normal_restitution(with_damping(2 * gamma), R1, R2, speed / 32), abs=1e-8)


def test_weak_damping_loses_the_energy_its_force_dissipates_on_the_elastic_path():
    """First order in gamma': 1 - e = W / (2 E), W = int (gamma'/2) sqrt(Delta R) (dDelta/dt)^2 dt
    along the undamped collision (fixed-step RK4 here), E = m* v^2 / 2, m* = 1/2."""
    speed, gamma = 1e-3, 5.0
    reduced_radius, reduced_mass = R1 * R2 / (R1 + R2), 0.5

    def rate(y):
        overlap = max(y[0], 0.0)
        return np.array([y[1], -LAW.kn * np.sqrt(overlap * reduced_radius) * overlap / reduced_mass])

    y, dt, work = np.array([0.0, speed]), 2e-6, 0.0
    while True:
        k1 = rate(y)
        k2 = rate(y + dt / 2 * k1)
        k3 = rate(y + dt / 2 * k2)
        k4 = rate(y + dt * k3)
        step = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if step[0] < 0:
            break
        mid = 0.5 * (y + step)
        work += 0.5 * gamma * np.sqrt(mid[0] * reduced_radius) * mid[1] ** 2 * dt
        y = step
    expected = work / (2 * 0.5 * reduced_mass * speed**2)
    assert 1 - normal_restitution(with_damping(gamma), R1, R2, speed) == pytest.approx(expected, rel=2e-2)


def test_the_reference_damping_is_nearly_elastic_and_the_test_value_gives_0_9():
    """config/engine.yaml's gamma_n' = 50: e > 0.995 at every impact speed up to 0.1; the
    restitution test's 4600 (config/reference.yaml): e = 0.90 at 1e-3."""
    assert all(normal_restitution(LAW, R1, R2, v) > 0.995 for v in (1e-1, 1e-3, 1e-5))
    assert normal_restitution(with_damping(4600.0), R1, R2, 1e-3) == pytest.approx(0.90, abs=0.005)


def test_a_bad_speed_is_refused():
    with pytest.raises(ValueError, match="impact_speed must be > 0"):
        normal_restitution(LAW, R1, R2, 0.0)
