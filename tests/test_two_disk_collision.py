"""Two-disk collisions without damping: velocity Verlet keeps the energy to O(dt^2).

Only frictionless collisions are checked here.  With friction the energy is not an
invariant of the law itself (the Mindlin stiffness k_t' sqrt(Delta R) changes with the
overlap), and in discrete time a contact's history starts and stops at whole steps,
which changes the final energy by O(dt) (onset) and O(dt^1/2) (the spring energy left
at the last overlapping step); so no O(dt^2) statement holds for it."""

from __future__ import annotations

import numpy as np
import pytest

from engine.state import DiskState
from engine_helpers import lammps_with, law

SPEED = 0.5  # relative approach speed; the Hertz collision lasts ~0.0115 time units


def collision_energy(dt: float, offset: float, mu: float = 0.0, model: str = "A") -> np.ndarray:
    """Total energy (translational + rotational with I = m R^2/2 + elastic) at every step."""
    start = [[2.0, 3.0], [2.0 + np.sqrt(0.845**2 - offset**2), 3.0 + offset]]  # 0.005 apart
    state = DiskState(positions=np.array(start), radii=np.array([0.35, 0.49]),
                      box=(8.0, 6.0), velocities=np.array([[SPEED / 2, 0.0], [-SPEED / 2, 0.0]]),
                      omegas=np.array([3.0, -1.0]))
    lmp = lammps_with(state, law(model, mu=mu, gamma_n=0.0, gamma_t=0.0), timestep=dt)
    for command in ("compute w all property/atom omegaz",
                    "variable er atom 0.25*mass*radius*radius*c_w*c_w",
                    "compute erot all reduce sum v_er",
                    "thermo_modify norm no",
                    "variable etot equal pe+ke+c_erot",
                    "fix record all vector 1 v_etot"):
        lmp.command(command)
    steps = int(round(0.04 / dt))
    lmp.command(f"run {steps}")
    energy = np.array([lmp.extract_fix("record", 0, 1, k) for k in range(steps)])
    contacts = lmp.get_thermo("c_contacts[1]")
    lmp.close()
    assert contacts == 0  # the disks separated again
    return energy


@pytest.mark.parametrize("offset", [0.0, 0.4])
def test_frictionless_collision_conserves_energy_to_second_order(offset):
    errors = []
    for dt in (2e-4, 1e-4, 5e-5):
        energy = collision_energy(dt, offset, mu=0.0)
        errors.append(np.max(np.abs(energy - energy[0])) / energy[0])
    assert errors[0] < 2e-3
    for coarse, fine in zip(errors[:-1], errors[1:], strict=True):
        assert 3.0 < coarse / fine < 5.0  # halving dt divides the error by ~4
