"""The adaptive timestep: the largest timestep that resolves every Hertz collision the
next stretch of a run can see, with a margin and a cap.

A contact of overlap Delta between disks i and j oscillates at most at the angular
frequency of the stiffer of its two modes (as the plugin's check computes it):

    normal:      w^2 = (3/2) k_n' sqrt(Delta R_ij) (1/m_i + 1/m_j)
    tangential:  w^2 = c k_t' sqrt(Delta R_ij) (1/m_i + 1/m_j + r_ij^2/4 (1/I_i + 1/I_j))
                 (R_i^2/I_i + R_j^2/I_j in place of the last term with radius-weighted rolling),
                 c = 1 (model A) or 4/3 (model B, Eq. Ft), only with friction,

and lasts t_c = pi / w.  Two sources of overlap bound the next stretch: the overlaps
present now (the plugin's collision time at its last check) and the deepest overlap an
impact can reach, Delta_max = (5 m* v^2 / (4 k_n' sqrt(R_ij)))^(2/5) (Hertz energy
(2/5) k_n' sqrt(R_ij) Delta^(5/2) = m* v^2 / 2), at the largest approach speed
v = 2 max_i |v_i| + the compression's affine approach speed.  The timestep is
``safety`` times the shorter collision time over ``steps_per_collision``, and at most
``max_timestep``: so the plugin's own check (which refuses dt > t_c / steps_per_collision
at the current overlaps) is met with room to spare.
"""

from __future__ import annotations

import itertools
import math

from .contact_law import LawParameters


def contact_frequency_squared(overlap: float, radius_i: float, radius_j: float, law: LawParameters,
                              mass: float = 1.0) -> float:
    """w^2 of the stiffest mode of a contact at ``overlap`` [1/time^2] (module docstring)."""
    reduced_radius = radius_i * radius_j / (radius_i + radius_j)
    root = math.sqrt(max(overlap, 0.0) * reduced_radius)
    inverse_mass = 2.0 / mass
    omega2 = 1.5 * law.kn * root * inverse_mass
    if law.mu > 0.0:
        branch = radius_i + radius_j - overlap
        inverse_inertia = 2.0 / (mass * radius_i**2) + 2.0 / (mass * radius_j**2)
        # lever^2 / I summed over the two grains: |r_ij|/2 (paper) or R_i, R_j (radius weighted)
        rotation = 4.0 / mass if law.rolling == "radius_weighted" else 0.25 * branch**2 * inverse_inertia
        factor = 4.0 / 3.0 if law.model == "B" else 1.0
        omega2 = max(omega2, factor * law.kt * root * (inverse_mass + rotation))
    return omega2


def impact_overlap(speed: float, radius_i: float, radius_j: float, kn: float, mass: float = 1.0) -> float:
    """Deepest overlap of an undamped Hertz impact at approach ``speed`` [length]."""
    reduced_mass = mass / 2.0
    reduced_radius = radius_i * radius_j / (radius_i + radius_j)
    return (5.0 * reduced_mass * speed**2 / (4.0 * kn * math.sqrt(reduced_radius))) ** 0.4


def approach_speed(max_speed: float, affine_speed: float) -> float:
    """The largest speed at which two grains can approach [length/time]: both at the
    largest grain speed, head on, plus the cell's affine squeeze."""
    return 2.0 * max_speed + affine_speed


def impact_collision_time(speed: float, radii: tuple[float, ...], law: LawParameters) -> float:
    """Shortest collision time of an impact at ``speed`` between any two of the radii
    [time] (inf at rest)."""
    if speed <= 0.0:
        return math.inf
    shortest = math.inf
    for radius_i, radius_j in itertools.combinations_with_replacement(sorted(set(radii)), 2):
        overlap = impact_overlap(speed, radius_i, radius_j, law.kn)
        shortest = min(shortest, math.pi / math.sqrt(contact_frequency_squared(overlap, radius_i, radius_j, law)))
    return shortest


def max_squeeze_time(approach_speed: float, affine_speed: float, radii: tuple[float, ...], kn: float) -> float:
    """Longest stretch of a compression [time] over which the cell's affine squeeze
    deepens an overlap by at most 4 impact overlaps at ``approach_speed`` (4x the
    overlap shortens the collision time by 4^(1/4) = 1.4, inside the margin); inf at
    rest."""
    if affine_speed <= 0.0:
        return math.inf
    smallest = min(radii)
    return 4.0 * impact_overlap(max(approach_speed, affine_speed), smallest, smallest, kn) / affine_speed


def adaptive_timestep(collision_time_now: float, max_speed: float, affine_speed: float,
                      radii: tuple[float, ...], law: LawParameters, steps_per_collision: float,
                      safety: float, max_timestep: float) -> float:
    """The timestep [time] for the next stretch of a run.

    ``collision_time_now``: the plugin's Hertz collision time at its last check (0 or
    less: no contact then); ``max_speed``: max_i max(|v_i|, |w_i| R_i) [length/time];
    ``affine_speed``: approach speed the cell's deformation imposes on neighbours."""
    impact = impact_collision_time(approach_speed(max_speed, affine_speed), radii, law)
    shortest = min(collision_time_now if collision_time_now > 0.0 else math.inf, impact)
    return min(max_timestep, safety * shortest / steps_per_collision)
