"""Shared builders for the engine tests: small random disk systems with histories."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

from analysis.packing_checks import contact_components
from engine.cell import PeriodicCell
from engine.contact_law import LawParameters
from engine.lammps_system import create_system
from engine.runtime import start_lammps
from engine.state import DiskState, StabilityChecks

# Loose checks: the tests build strongly overlapping configurations on purpose.
TEST_CHECKS = StabilityChecks(steps_per_collision=1.0, max_overlap=0.9, check_every=1)


def law(model: str = "A", mu: float = 1.0, cap: str = "elastic", gamma_n: float = 30.0,
        gamma_t: float = 20.0, rolling: str = "paper") -> LawParameters:
    return LawParameters(kn=2e6, kt=2e6, gamma_n=gamma_n, gamma_t=gamma_t, mu=mu, model=model, cap=cap,
                         rolling=rolling)


def random_overlapping_state(seed: int, rows: int = 8, spacing: float = 0.82, noise: float = 0.04,
                             history_scale: float = 0.08) -> DiskState:
    """Bidisperse disks on a perturbed triangular lattice (radii drawn at random), so that
    many pairs overlap by 0 to ~0.2, with random velocities, spins and histories.

    Histories are drawn up to ``history_scale``, which puts part of the contacts beyond
    the Coulomb limit (t* = mu Delta k_n/k_t is 0.02 to 0.2 for mu = 1 at these overlaps)."""
    rng = np.random.default_rng(seed)
    n = rows * rows
    col, row = np.meshgrid(np.arange(rows), np.arange(rows))
    lattice = np.stack([(col + 0.5 * (row % 2)) * spacing, row * spacing * np.sqrt(3) / 2], axis=-1)
    positions = lattice.reshape(n, 2) + rng.normal(0.0, noise, size=(n, 2))
    box = (rows * spacing, rows * spacing * np.sqrt(3) / 2)
    radii = rng.permutation(np.where(np.arange(n) % 2 == 0, 0.35, 0.49))
    state = DiskState(positions=np.mod(positions, box), radii=radii, box=box,
                      velocities=rng.normal(0.0, 0.3, size=(n, 2)), omegas=rng.normal(0.0, 1.0, size=n))
    fill = np.zeros(n, dtype=int)
    for i, j in PeriodicCell(state.box).overlapping_pairs(positions, radii):
        value = rng.uniform(-history_scale, history_scale)
        for a, b in ((i, j), (j, i)):
            state.partners[a, fill[a]] = b + 1
            state.tangential_displacement[a, fill[a]] = value
            fill[a] += 1
    return state


def lammps_with(state: DiskState, contact_law: LawParameters, timestep: float = 1e-5,
                integrate_rotation: bool = True):
    lmp = start_lammps()
    create_system(lmp, state, contact_law, TEST_CHECKS, timestep, integrate_rotation=integrate_rotation)
    return lmp


def contact_force_components(ds) -> tuple[np.ndarray, np.ndarray]:
    """Normal and tangential components (F_n, F_t) of each contact force of a packing
    file, along the branch vector and its rotation by +90 degrees."""
    return contact_components(ds["branch"].values, ds["force"].values)


TESTS = Path(__file__).resolve().parent
MPIEXEC = Path(sys.prefix) / "bin" / "mpiexec"


def simulate_on_two_ranks(out: Path, prelude: str = "", timeout: float = 300) -> subprocess.CompletedProcess:
    """engine.simulate as mpiexec runs it on 2 ranks (64 disks, seed 7, tests/fast_engine.yaml),
    after ``prelude`` (Python run first in each rank, e.g. to patch a function); its output
    captured, its exit status left to the caller."""
    script = f"{prelude}\nimport runpy, sys\nsys.argv = ['engine.simulate'] + sys.argv[1:]\n" \
             "runpy.run_module('engine.simulate', run_name='__main__')\n"
    return subprocess.run([str(MPIEXEC), "-n", "2", sys.executable, "-c", script, "--n-particles", "64", "--seed", "7",
                           "--out", str(out), "--config", str(TESTS / "fast_engine.yaml"), "--quiet"],
                          capture_output=True, text=True, timeout=timeout, cwd=TESTS)
