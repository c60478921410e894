"""Numerical stress tests: extreme but legal inputs, the Coulomb limit in a closed system,
determinism on MPI ranks.  (The slow ones, a timestep sweep to instability and the
largest N, are in the benchmark target: rules/benchmarks.smk.)"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from engine.cell import PeriodicCell
from engine.contact_law import evaluate_contacts
from engine.lammps_system import read_forces, read_state
from engine.simulate import make_packing, parameters_from_args
from engine.state import DiskState
from engine_helpers import contact_force_components, lammps_with, law, random_overlapping_state, simulate_on_two_ranks
from formats.packing import read_packing

TESTS = Path(__file__).resolve().parent
FAST = TESTS / "fast_engine.yaml"


def assert_valid_packing(ds, params) -> None:
    """Mechanical equilibrium, target pressure, Coulomb limit on every contact."""
    assert ds.attrs["max_force_residual"] <= params.final_force_tolerance
    assert ds.attrs["max_torque_residual"] <= params.final_force_tolerance
    assert abs(ds.attrs["pressure"] / params.target_pressure - 1) <= params.pressure_tolerance
    fn, ft = contact_force_components(ds)
    assert np.all(fn > 0)
    assert np.all(np.abs(ft) <= params.mu * fn + 1e-13 * np.abs(fn))


@pytest.mark.parametrize("settings,n", [
    (["mu=10"], 64),                       # Coulomb limit far away: almost no sliding
    (["mu=10", "model=B"], 64),
    (["target_pressure=1000"], 64),        # overlaps ~20 times those at P = 10, still legal
    (["target_pressure=1"], 64),
    ([], 50),                              # a system smaller than any study's
], ids=["mu10_A", "mu10_B", "P1000", "P1", "N50"])
def test_extreme_legal_inputs_give_valid_packings(tmp_path, settings, n):
    params = parameters_from_args(FAST, settings)
    out = tmp_path / "packing.nc"
    make_packing(params, n, 3, out, verbose=False)
    ds = read_packing(out)
    assert ds.sizes["particle"] == n
    assert_valid_packing(ds, params)
    if params.target_pressure > 100:
        overlap = ds["overlap"].values / np.minimum(*(ds["radius"].values[ds[c].values] for c in ("contact_i", "contact_j")))
        assert overlap.max() < params.max_overlap


def hexagonal_start(rows: int, gap: float) -> DiskState:
    """Bidisperse disks on a triangular lattice whose spacing leaves ``gap`` between two
    large disks: the densest overlap-free start of this size (phi ~ 0.68 at gap 1e-3)."""
    spacing = 2 * 0.49 + gap
    col, row = np.meshgrid(np.arange(rows), np.arange(rows))
    positions = np.stack([(col + 0.5 * (row % 2)) * spacing, row * spacing * np.sqrt(3) / 2], axis=-1).reshape(-1, 2)
    box = (rows * spacing, rows * spacing * np.sqrt(3) / 2)
    radii = np.random.default_rng(0).permutation(np.where(np.arange(rows * rows) % 2 == 0, 0.35, 0.49))
    return DiskState(positions=positions + 0.5 * gap, radii=radii, box=box)


def test_densest_overlap_free_start_still_gives_a_valid_packing(tmp_path):
    """The smallest cell that holds the disks: a lattice start with 1e-3 gaps."""
    params = parameters_from_args(FAST, [])
    start = hexagonal_start(8, 1e-3)
    phi_start = np.pi * np.sum(start.radii**2) / (start.box[0] * start.box[1])
    assert phi_start > 0.68
    out = tmp_path / "packing.nc"
    make_packing(params, start.n_particles, 0, out, start=start, verbose=False)
    assert_valid_packing(read_packing(out), params)


def test_random_start_too_dense_is_refused_with_the_value(tmp_path):
    params = parameters_from_args(FAST, ["initial_packing_fraction=0.54"])
    with pytest.raises(ValueError, match="at packing fraction 0.54; use a more dilute start"):
        make_packing(params, 64, 3, tmp_path / "packing.nc", verbose=False)
    assert list(tmp_path.iterdir()) == []


def spring_energy(model: str, shear: np.ndarray, kt: np.ndarray, tstar: np.ndarray) -> np.ndarray:
    """Elastic energy of the tangential spring at fixed overlap, |Delta^(t)| <= t*:
    model A (1/2) k t^2; model B the integral of Eq. (Ft), k (t^2/2 + |t|^3/3t* - t^4/4t*^2)."""
    a = np.abs(shear)
    if model == "A":
        return 0.5 * kt * a**2
    return kt * (0.5 * a**2 + a**3 / (3 * tstar) - a**4 / (4 * tstar**2))


@pytest.mark.parametrize("model", ["A", "B"])
def test_slip_rule_never_exceeds_the_cap_nor_creates_energy(model):
    """Closed, undamped frictional system (no contact damping, no drag), 300 steps: at
    every step and contact |F_t| <= mu F_n, and the slip rule only shortens the
    tangential spring (same sign, |t_new| <= |t_trial|, with t_trial the history
    advanced by Eq. (rotation) without slip), so it only ever removes elastic energy."""
    dt, mu = 1e-5, 0.3
    contact_law = law(model, mu=mu, gamma_n=0.0, gamma_t=0.0)
    no_slip = law(model, mu=1e12, gamma_n=0.0, gamma_t=0.0)
    before = random_overlapping_state(seed=4, history_scale=0.0)
    lmp = lammps_with(before, contact_law, timestep=dt)
    lmp.command("run 0")
    slips, dissipated, worst_cap = 0, 0.0, 0.0
    for _ in range(300):
        lmp.command("run 1 pre no post no")
        after = read_state(lmp)
        force, torque = read_forces(lmp)
        v_half = after.velocities - 0.5 * dt * force  # what the plugin saw (velocity Verlet)
        w_half = after.omegas - 0.5 * dt * torque / (0.5 * after.radii**2)
        pairs = PeriodicCell(after.box).overlapping_pairs(after.positions, after.radii)
        old = before.pair_tangential_displacement(pairs)
        trial = evaluate_contacts(pairs, after.positions, v_half, w_half, after.radii, after.box, old, no_slip,
                                  dt=dt, update_history=True).tangential_displacement
        stored = after.pair_tangential_displacement(pairs)
        now = evaluate_contacts(pairs, after.positions, after.velocities, after.omegas, after.radii, after.box,
                                stored, contact_law)
        cap = mu * 2e6 * np.sqrt(now.overlap * after.radii[pairs[:, 0]] * after.radii[pairs[:, 1]]
                                 / (after.radii[pairs[:, 0]] + after.radii[pairs[:, 1]])) * now.overlap
        worst_cap = max(worst_cap, float(np.max(np.abs(now.tangential_force) / cap)))
        scale = 1e-12 * np.abs(trial) + 1e-18
        assert np.all(np.abs(stored) <= np.abs(trial) + scale)
        assert np.all(stored * trial >= 0)
        kt = 2e6 * np.sqrt(now.overlap * after.radii[pairs[:, 0]] * after.radii[pairs[:, 1]]
                           / (after.radii[pairs[:, 0]] + after.radii[pairs[:, 1]]))
        tstar = cap / kt
        slipped = np.abs(stored) < np.abs(trial) - scale
        slips += int(slipped.sum())
        # model B's spring saturates at t* (its energy is flat beyond); model A's does not
        within = np.minimum(np.abs(trial), tstar) if model == "B" else np.abs(trial)
        loss = spring_energy(model, within, kt, tstar) - spring_energy(model, stored, kt, tstar)
        assert np.all(loss >= -1e-10 * spring_energy(model, within, kt, tstar) - 1e-30)
        dissipated += float(loss[slipped].sum())
        before = after
    lmp.close()
    assert worst_cap <= 1 + 1e-12
    assert worst_cap > 1 - 1e-9  # contacts do reach the cap
    assert slips > 100 and dissipated > 0


def run_simulate_on_two_ranks(out: Path) -> None:
    run = simulate_on_two_ranks(out)
    assert run.returncode == 0, run.stdout + run.stderr


@pytest.mark.slow  # MPI ranks in subprocesses
def test_two_ranks_are_deterministic_bitwise(tmp_path):
    run_simulate_on_two_ranks(tmp_path / "first.nc")
    run_simulate_on_two_ranks(tmp_path / "second.nc")
    first, second = read_packing(tmp_path / "first.nc"), read_packing(tmp_path / "second.nc")
    for name in ("position", "force", "tangential_displacement", "net_force"):
        assert np.array_equal(first[name].values, second[name].values), name
