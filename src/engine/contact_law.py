"""NumPy implementation of the paper's contact law, independent of the C++ plugin.

Lemaître, Mondal, Procaccia & Roy, PRB 103, 054110 (2021), Sec. II.  For a contact
between disks i and j (r_ij = r_i - r_j, minimum image; n_ij = r_ij/|r_ij|; t_ij = n_ij
rotated by +pi/2; Delta = D_ij - |r_ij| > 0; R_ij = R_i R_j/(R_i + R_j)):

* history, Eq. (rotation): dDt/dt = v_ij . t_ij - (w_i + w_j) |r_ij| / 2
* normal force, Eq. (forces): F_n = k_n' sqrt(Delta R_ij) Delta - gamma_n' sqrt(Delta R_ij) v_n / 2
* tangential force, Eq. (forces): F_t = -k_t' sqrt(Delta R_ij) Dt - gamma_t' sqrt(Delta R_ij) v_t / 2,
  bounded by the Coulomb limit Eq. (Coulomb) |F_t| <= mu F_n, reached abruptly (model A:
  capped, history rescaled so that the spring force equals the cap) or smoothly (model B,
  Eq. (Ft): spring -k_t' sqrt(Delta R_ij) [1 + |u| - u^2] Dt with u = Dt/t*, t* = cap/k_t);
* torque, Eq. (total): tau_ij = -(r_ij x F_t) . e_z / 2 = -|r_ij| F_t / 2, on i and on j.

``rolling = "paper"`` is that law (Eq. rotation with the lever arm |r_ij|/2).  For a
sensitivity test, ``"radius_weighted"`` is the convention of LAMMPS's and LIGGGHTS's
granular styles, which the paper says it ran with: the contact point lies at R_i from
i and R_j from j, so that v_t = v_ij . t_ij - (R_i w_i + R_j w_j) and the torques are
tau_i = -R_i F_t on i and tau_j = -R_j F_t on j.

F_ij is the force exerted by j on i.  Units: the study's (mass 1 per disk, lengths as
the radii, time 1/sqrt(k_n) of the paper).  This module is the reference that the plugin
is tested against and the code that turns a final LAMMPS state into the contact list
written to the packing file.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .cell import PeriodicCell


@dataclass(frozen=True)
class LawParameters:
    """Contact-law constants (values and reasons in ``config/engine.yaml``)."""

    kn: float  # k_n'  [force / length^(3/2)]
    kt: float  # k_t'  [force / length^(3/2)]
    gamma_n: float  # gamma_n' [mass / (time length^(1/2))]
    gamma_t: float  # gamma_t' [mass / (time length^(1/2))]
    mu: float  # Coulomb coefficient
    model: str  # "A" (abrupt Coulomb limit) or "B" (smooth, Eq. Ft)
    cap: str  # "elastic": mu k_n Delta; "total": mu (elastic + damping) normal force
    rolling: str = "paper"  # "paper": lever |r_ij|/2 on both; "radius_weighted": R_i on i, R_j on j


@dataclass
class Contacts:
    """Per-contact quantities; arrays indexed by contact, each contact once (i < j)."""

    i: np.ndarray  # (nc,) int, 0-based particle index
    j: np.ndarray  # (nc,) int
    branch: np.ndarray  # (nc, 2) r_ij = r_i - r_j (minimum image)
    overlap: np.ndarray  # (nc,) Delta^(n) = D_ij - |r_ij|
    normal_force: np.ndarray  # (nc,) F_n along n_ij (elastic + damping)
    tangential_force: np.ndarray  # (nc,) F_t along t_ij
    tangential_displacement: np.ndarray  # (nc,) Delta^(t) after the update (and slip rescaling)
    sliding: np.ndarray  # (nc,) bool, |F_t| at the Coulomb limit
    lever_i: np.ndarray | None = None  # (nc,) lever arm of the torque on i (None: |r_ij|/2, the paper's)
    lever_j: np.ndarray | None = None  # (nc,) and on j

    @property
    def force(self) -> np.ndarray:
        """F_ij, force on i from j, (nc, 2)."""
        n, t = self.unit_vectors()
        return self.normal_force[:, None] * n + self.tangential_force[:, None] * t

    @property
    def torque(self) -> np.ndarray:
        """tau_ij = -|r_ij| F_t / 2, applied to both i and j, (nc,) (the paper's law; with
        ``radius_weighted`` rolling the mean of the torques on i and j)."""
        return 0.5 * (self.torque_on_i + self.torque_on_j)

    @property
    def torque_on_i(self) -> np.ndarray:
        lever = 0.5 * np.hypot(self.branch[:, 0], self.branch[:, 1]) if self.lever_i is None else self.lever_i
        return -lever * self.tangential_force

    @property
    def torque_on_j(self) -> np.ndarray:
        lever = 0.5 * np.hypot(self.branch[:, 0], self.branch[:, 1]) if self.lever_j is None else self.lever_j
        return -lever * self.tangential_force

    def unit_vectors(self) -> tuple[np.ndarray, np.ndarray]:
        r = np.hypot(self.branch[:, 0], self.branch[:, 1])
        n = self.branch / r[:, None]
        t = np.stack([-n[:, 1], n[:, 0]], axis=1)
        return n, t


def evaluate_contacts(
    pairs: np.ndarray,
    positions: np.ndarray,
    velocities: np.ndarray,
    omegas: np.ndarray,
    radii: np.ndarray,
    box: tuple[float, float],
    tangential_displacement: np.ndarray,
    law: LawParameters,
    dt: float = 0.0,
    update_history: bool = False,
) -> Contacts:
    """Forces of the contacts ``pairs`` (nc, 2) with stored histories ``tangential_displacement`` (nc,).

    With ``update_history`` the history is first advanced by one step ``dt`` of
    Eq. (rotation), as the plugin does inside a time step; without it the forces are
    those of the current state (as LAMMPS computes them at the set-up of a run).
    """
    i, j = pairs[:, 0], pairs[:, 1]
    branch = PeriodicCell(box).minimum_image(positions[i] - positions[j])
    r = np.hypot(branch[:, 0], branch[:, 1])
    n = branch / r[:, None]
    t = np.stack([-n[:, 1], n[:, 0]], axis=1)
    overlap = radii[i] + radii[j] - r
    if np.any(overlap <= 0):
        raise ValueError("evaluate_contacts: a pair given as a contact does not overlap")
    reff = radii[i] * radii[j] / (radii[i] + radii[j])
    root = np.sqrt(overlap * reff)
    kn, kt = law.kn * root, law.kt * root
    gn, gt = law.gamma_n * root, law.gamma_t * root

    vij = velocities[i] - velocities[j]
    vn = np.einsum("ij,ij->i", vij, n)
    if law.rolling == "paper":
        lever_i = lever_j = None
        vt = np.einsum("ij,ij->i", vij, t) - 0.5 * (omegas[i] + omegas[j]) * r
    elif law.rolling == "radius_weighted":
        lever_i, lever_j = radii[i], radii[j]
        vt = np.einsum("ij,ij->i", vij, t) - (radii[i] * omegas[i] + radii[j] * omegas[j])
    else:
        raise ValueError(f"unknown rolling convention {law.rolling!r} (expected 'paper' or 'radius_weighted')")

    fn_elastic = kn * overlap
    fn = fn_elastic - 0.5 * gn * vn
    cap = law.mu * np.maximum(fn if law.cap == "total" else fn_elastic, 0.0)

    s = np.array(tangential_displacement, dtype=float, copy=True)
    if update_history:
        s = s + vt * dt
    damping = -0.5 * gt * vt
    if law.model == "A":
        ft = -kt * s + damping
        sliding = np.abs(ft) > cap
        ft = np.where(sliding, np.copysign(cap, ft), ft)
        s = np.where(sliding, -ft / kt, s)
    elif law.model == "B":
        tstar = cap / kt
        at_limit = np.abs(s) >= tstar
        s = np.where(at_limit, np.copysign(tstar, s), s)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.where(at_limit, 1.0, np.abs(s) / tstar)
        spring = np.where(at_limit, -np.copysign(cap, s), -kt * (1.0 + u - u * u) * s)
        ft = spring + damping
        over = np.abs(ft) > cap
        ft = np.where(over, np.copysign(cap, ft), ft)
        sliding = at_limit | over
    else:
        raise ValueError(f"unknown contact model {law.model!r} (expected 'A' or 'B')")
    return Contacts(i=i, j=j, branch=branch, overlap=overlap, normal_force=fn,
                    tangential_force=ft, tangential_displacement=s, sliding=sliding, lever_i=lever_i, lever_j=lever_j)


def net_force_and_torque(contacts: Contacts, n_particles: int) -> tuple[np.ndarray, np.ndarray]:
    """Eq. (total): F_i = sum_j F_ij, tau_i = sum_j tau_ij, as (N, 2) and (N,) arrays."""
    force = contacts.force
    net = np.zeros((n_particles, 2))
    np.add.at(net, contacts.i, force)
    np.add.at(net, contacts.j, -force)
    torque = np.zeros(n_particles)
    np.add.at(torque, contacts.i, contacts.torque_on_i)
    np.add.at(torque, contacts.j, contacts.torque_on_j)
    return net, torque


def normal_restitution(law: LawParameters, radius_i: float, radius_j: float, impact_speed: float,
                       mass: float = 1.0) -> float:
    """Coefficient of restitution of a head-on collision of two free disks of ``mass``
    under the normal force of Eq. (forces), F_n = sqrt(Delta R_ij) (k_n' Delta +
    gamma_n' dDelta/dt / 2), from the approach speed ``impact_speed`` [length/time] to the
    separation speed when the overlap returns to zero (the force is not clipped at zero,
    as in the plugin and :func:`evaluate_contacts`).

    e depends on gamma_n' and the speed only through gamma_n' v^(1/5) (Kuwabara-Kono
    scaling of a damping proportional to sqrt(Delta)): 1 - e grows as v^(1/5), so a
    collision is more elastic the slower it is."""
    from scipy.integrate import solve_ivp

    if not impact_speed > 0:
        raise ValueError(f"impact_speed must be > 0, not {impact_speed!r}")
    reduced_radius = radius_i * radius_j / (radius_i + radius_j)
    reduced_mass = mass / 2.0

    def motion(_, y):
        overlap, rate = max(y[0], 0.0), y[1]
        root = np.sqrt(overlap * reduced_radius)
        return [rate, -root * (law.kn * overlap + 0.5 * law.gamma_n * rate) / reduced_mass]

    def separated(_, y):
        return y[0]

    separated.terminal, separated.direction = True, -1
    # the elastic collision's duration sets the scale: integrate well past it
    duration = 3.22 * (reduced_mass**2 / (law.kn**2 * reduced_radius * impact_speed)) ** 0.2
    solution = solve_ivp(motion, (0.0, 10.0 * duration), [0.0, impact_speed], events=separated,
                         rtol=1e-11, atol=1e-16 * impact_speed, max_step=duration / 200, first_step=duration * 1e-6)
    if not solution.t_events[0].size:
        raise RuntimeError("normal_restitution: the disks did not separate (overdamped)")
    return float(-solution.y_events[0][0][1] / impact_speed)
