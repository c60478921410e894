"""The final measurement of a packing: the contact list rebuilt by the NumPy reference law
(``engine.contact_law``) from LAMMPS's positions, velocities and stored histories, and the
exact residuals of mechanical equilibrium, Eq. (total).  A balanced packing is measured
static (velocities and spins set to zero first); a packing taken as relaxed
(``final_state: as_relaxed``) as it is, moving."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import lammps_system as system
from .cell import PeriodicCell
from .contact_law import Contacts, LawParameters, evaluate_contacts
from .state import DiskState


@dataclass
class StaticPacking:
    state: DiskState
    contacts: Contacts
    net_force: np.ndarray  # (N, 2) [force], as LAMMPS summed it
    net_torque: np.ndarray  # (N,) [force length]
    pressure: float  # virial (1/2A) sum_c F_ij . r_ij [force/length]
    packing_fraction: float  # sum pi R^2 / A
    max_force_residual: float  # max_i |F_i| / mean_c |F_ij|
    max_torque_residual: float  # max_i |tau_i| / mean_c |tau_ij| (0 without friction)


def measure_static_packing(lmp, law: LawParameters) -> StaticPacking:
    """Stop every grain and measure the static state (its forces are then those of
    mechanical equilibrium, free of damping terms)."""
    system.stop_motion(lmp)
    state = system.read_state(lmp)
    net_force, net_torque = system.read_forces(lmp)
    return _measured(state, net_force, net_torque, law)


def measure_packing_as_relaxed(lmp, law: LawParameters, damping: float, spin_damping: float) -> StaticPacking:
    """Measure the current state as it is, grains moving: its velocities and spins are
    kept, its contact forces include their damping terms (Eq. forces at the current
    relative velocities), and its net force and torque are the contacts' sums, Eq. (total)
    (LAMMPS's, with the added drag -``damping`` v and -``spin_damping`` w taken back out),
    so that the residuals measure how far the contact forces are from balance."""
    system.refresh(lmp)
    state = system.read_state(lmp)
    force, torque = system.read_forces(lmp)
    net_force = force + damping * state.velocities
    net_torque = torque + spin_damping * state.omegas
    return _measured(state, net_force, net_torque, law)


def _measured(state, net_force: np.ndarray, net_torque: np.ndarray, law: LawParameters) -> StaticPacking:
    pairs = PeriodicCell(state.box).overlapping_pairs(state.positions, state.radii)
    contacts = evaluate_contacts(pairs, state.positions, state.velocities, state.omegas, state.radii,
                                 state.box, state.pair_tangential_displacement(pairs), law)
    area = state.box[0] * state.box[1]
    force = contacts.force
    mean_force = float(np.mean(np.hypot(force[:, 0], force[:, 1])))
    mean_torque = float(np.mean(np.abs(contacts.torque))) if law.mu > 0 else 0.0
    return StaticPacking(
        state=state, contacts=contacts, net_force=net_force, net_torque=net_torque,
        pressure=float(np.sum(force * contacts.branch) / (2.0 * area)),
        packing_fraction=float(np.pi * np.sum(state.radii**2) / area),
        max_force_residual=float(np.max(np.hypot(net_force[:, 0], net_force[:, 1])) / mean_force),
        max_torque_residual=float(np.max(np.abs(net_torque)) / mean_torque) if mean_torque > 0 else 0.0,
    )
