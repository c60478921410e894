"""Run a short trajectory of a random overlapping system on however many MPI ranks this
script is started with, and save forces, torques and histories (rank 0).

    mpiexec -n 2 python tests/mpi_trajectory.py OUT.npz
"""

from __future__ import annotations

import sys

import numpy as np

from engine.lammps_system import read_forces, read_state, world_rank, world_size
from engine.runtime import finalize_mpi
from engine_helpers import lammps_with, law, random_overlapping_state


def main(out: str, steps: int = 200) -> None:
    state = random_overlapping_state(seed=21, rows=12, spacing=0.84, noise=0.02, history_scale=0.01)
    state.velocities *= 0.1
    lmp = lammps_with(state, law("B", mu=0.5), timestep=1e-5)
    lmp.command("comm_modify cutoff 2.5")
    lmp.command(f"run {steps}")
    after = read_state(lmp)
    force, torque = read_forces(lmp)
    if world_rank(lmp) == 0:
        np.savez(out, force=force, torque=torque, positions=after.positions, partners=after.partners,
                 shear=after.tangential_displacement, nprocs=world_size(lmp))
    lmp.close()


if __name__ == "__main__":
    main(sys.argv[1])
    finalize_mpi()  # no rank's exit may end rank 0 while it saves
