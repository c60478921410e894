"""The C++ plugin's forces and torques against the independent NumPy reference."""

from __future__ import annotations

import numpy as np
import pytest

from engine.cell import PeriodicCell
from engine.contact_law import evaluate_contacts, net_force_and_torque
from engine.lammps_system import read_forces, read_state
from engine_helpers import lammps_with, law, random_overlapping_state

CASES = [("A", 1.0), ("B", 1.0), ("A", 0.0), ("B", 0.0), ("A", 0.3), ("B", 0.3)]


def relative_error(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.mark.parametrize("model,mu", CASES)
@pytest.mark.parametrize("cap", ["elastic", "total"])
def test_setup_forces_match_reference(model, mu, cap):
    """At the set-up of a run (history read, not advanced) forces agree to 1e-10."""
    state = random_overlapping_state(seed=11)
    contact_law = law(model, mu, cap)
    lmp = lammps_with(state, contact_law)
    lmp.command("run 0")
    force, torque = read_forces(lmp)
    lmp.close()

    pairs = PeriodicCell(state.box).overlapping_pairs(state.positions, state.radii)
    assert len(pairs) > 20
    contacts = evaluate_contacts(pairs, state.positions, state.velocities, state.omegas, state.radii,
                                 state.box, state.pair_tangential_displacement(pairs), contact_law)
    if mu > 0:
        assert contacts.sliding.any() and not contacts.sliding.all()
    ref_force, ref_torque = net_force_and_torque(contacts, state.n_particles)
    assert relative_error(force, ref_force) < 1e-10
    if mu > 0:
        assert relative_error(torque, ref_torque) < 1e-10
    else:
        assert np.all(torque == 0.0)


@pytest.mark.parametrize("model,mu", CASES)
@pytest.mark.parametrize("rolling", ["paper", "radius_weighted"])
def test_one_step_history_update_matches_reference(model, mu, rolling):
    """After one MD step: the history advanced by Eq. (rotation) (or its radius-weighted
    variant) and the forces and torques agree."""
    state = random_overlapping_state(seed=5)
    contact_law = law(model, mu, rolling=rolling)
    dt = 1e-5
    lmp = lammps_with(state, contact_law, timestep=dt)
    lmp.command("run 1")
    after = read_state(lmp)
    force, torque = read_forces(lmp)
    lmp.close()

    # the plugin saw the step-1 positions with the half-step velocities of velocity Verlet
    v_half = after.velocities - 0.5 * dt * force
    inertia = 0.5 * after.radii**2
    w_half = after.omegas - 0.5 * dt * torque / inertia
    pairs_before = PeriodicCell(state.box).overlapping_pairs(state.positions, state.radii)
    pairs = PeriodicCell(after.box).overlapping_pairs(after.positions, after.radii)
    assert np.array_equal(pairs, pairs_before)  # no contact made or lost in one step
    contacts = evaluate_contacts(pairs, after.positions, v_half, w_half, after.radii, after.box,
                                 state.pair_tangential_displacement(pairs), contact_law, dt=dt, update_history=True)
    ref_force, ref_torque = net_force_and_torque(contacts, after.n_particles)
    assert relative_error(force, ref_force) < 1e-10
    if mu > 0:
        assert relative_error(torque, ref_torque) < 1e-10
        stored = after.pair_tangential_displacement(pairs)
        expected = contacts.tangential_displacement
        assert np.max(np.abs(stored - expected)) < 1e-10 * np.max(np.abs(expected))
        # both grains of a contact keep the same history (to round-off: a contact across
        # the periodic boundary is evaluated from two images)
        mirrored = after.pair_tangential_displacement(pairs[:, ::-1])
        assert np.max(np.abs(mirrored - stored)) < 1e-14 * np.max(np.abs(stored))


def test_radius_weighted_torques_use_each_grains_radius():
    """With radius-weighted rolling the torque on each grain of a contact is -R F_t: the two
    grains of a bidisperse contact get torques in the ratio of their radii."""
    state = random_overlapping_state(seed=11)
    contact_law = law("A", 1.0, rolling="radius_weighted")
    pairs = PeriodicCell(state.box).overlapping_pairs(state.positions, state.radii)
    contacts = evaluate_contacts(pairs, state.positions, state.velocities, state.omegas, state.radii,
                                 state.box, state.pair_tangential_displacement(pairs), contact_law)
    mixed = state.radii[pairs[:, 0]] != state.radii[pairs[:, 1]]
    assert mixed.any()
    ratio = contacts.torque_on_i[mixed] / contacts.torque_on_j[mixed]
    assert np.allclose(ratio, state.radii[pairs[mixed, 0]] / state.radii[pairs[mixed, 1]], rtol=1e-12)
    paper = evaluate_contacts(pairs, state.positions, state.velocities, state.omegas, state.radii, state.box,
                              state.pair_tangential_displacement(pairs), law("A", 1.0))
    assert np.array_equal(paper.torque_on_i, paper.torque_on_j)
