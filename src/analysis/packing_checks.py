"""Is a packing file a valid packing of the paper's protocol?  The checks every packing of
a result must pass (every committed packing does), from the file alone:

* mechanical equilibrium: the largest force and torque residuals (max |F_i| and
  max 2|tau_i|/d over the mean contact force) within the engine's
  ``final_force_tolerance`` (the packing's ``engine_final_force_tolerance``);
* the Coulomb bound of Eq. (Coulomb) on every contact, |F_t| <= mu F_n (to round-off),
  with F_n > 0 (every listed contact pushes);
* compression only: along the stages of the protocol trace that were kept (a rollback
  undoes its compression and relaxation), the log strain never decreases, and every
  compression stage strains by > 0;
* the run ended with its final relaxation (the trace's last row is ``final``);
* the pressure lies in the target window, target_pressure (1 +- pressure_tolerance).

A packing taken as relaxed (``engine_final_state = "as_relaxed"``: the first relaxed
state in the target window, moving, with no final relaxation) is held to what such a
state is: its residuals are reported (:func:`balance_report`) and must be finite, not
within the tolerance; its trace ends with that relaxation; its contacts obey the Coulomb
bound on the force the contact law caps, mu times the elastic normal force
k_n' sqrt(Delta R_ij) Delta under ``coulomb_cap: elastic`` (a separating contact's damping
may outweigh its spring, so F_n > 0 is not required of it).

And one check of the engine that wrote the file (``stale_rollback_rows``): each rollback
row of the trace records the restored state, i.e. the state its undone stage started
from.  Earlier engines read their monitors from a stale thermo output after a rollback,
recorded the overshoot state there and took the first adaptive timestep after it from
that state; the committed N = 1024 reference set was made so (docs/reference-study.md).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from engine.params import NEUTRAL_LATER_PARAMETERS
from formats.packing import read_trace

ROUNDOFF = 1e-13  # relative: the projection of a stored force vector on n and t


def contact_components(branch: np.ndarray, force: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Normal and tangential components (F_n, F_t) of each contact force, along n_ij =
    r_ij / |r_ij| and t_ij = n_ij rotated by +pi/2 (paper, Sec. II)."""
    normal = branch / np.linalg.norm(branch, axis=1)[:, None]
    f_n = np.sum(force * normal, axis=1)
    f_t = force[:, 1] * normal[:, 0] - force[:, 0] * normal[:, 1]
    return f_n, f_t


def accepted_stages(ds: xr.Dataset) -> list:
    """The protocol trace (formats.packing.read_trace) without the stages a rollback undid
    (its compression and the relaxation after it)."""
    kept: list = []
    for row in read_trace(ds):
        if row.kind == "rollback":
            while kept and kept[-1].kind in ("relax", "compress"):
                if kept.pop().kind == "compress":
                    break
            continue
        kept.append(row)
    return kept


def final_state(attrs: dict) -> str:
    """The packing's ``final_state`` ("balanced" or "as_relaxed") from its attributes; a
    file from before the key existed was made balanced (engine.params.NEUTRAL_LATER_PARAMETERS)."""
    return str(attrs.get("engine_final_state", NEUTRAL_LATER_PARAMETERS["final_state"]))


def taken_as_relaxed(ds: xr.Dataset) -> bool:
    """Whether the packing is a relaxed state taken as it is (``final_state: as_relaxed``)."""
    return final_state(ds.attrs) == "as_relaxed"


def balance_report(ds: xr.Dataset) -> str:
    """The packing's residuals against the engine's tolerance, in one line."""
    return (f"max_force_residual = {float(ds.attrs['max_force_residual']):.3g}, max_torque_residual = "
            f"{float(ds.attrs['max_torque_residual']):.3g} (final_force_tolerance = "
            f"{float(ds.attrs['engine_final_force_tolerance']):.3g}; final_state = "
            f"{final_state(ds.attrs)})")


def elastic_normal_force(ds: xr.Dataset) -> np.ndarray:
    """k_n' sqrt(Delta R_ij) Delta of each contact, Eq. (forces) without its damping term [force]."""
    radius = ds["radius"].values
    r_i, r_j = radius[ds["contact_i"].values], radius[ds["contact_j"].values]
    overlap = ds["overlap"].values
    return float(ds.attrs["kn"]) * np.sqrt(overlap * r_i * r_j / (r_i + r_j)) * overlap


def packing_problems(ds: xr.Dataset) -> list[str]:
    """What makes ``ds`` (a packing file) not a valid packing of the protocol; [] if nothing."""
    problems = []
    as_relaxed = taken_as_relaxed(ds)
    tolerance = float(ds.attrs["engine_final_force_tolerance"])
    for name in ("max_force_residual", "max_torque_residual"):
        value = float(ds.attrs[name])
        if as_relaxed and not np.isfinite(value):
            problems.append(f"{name} = {value:.3g} is not finite")
        elif not as_relaxed and not value <= tolerance:
            problems.append(f"{name} = {value:.3g} > final_force_tolerance = {tolerance:.3g}")
    target, window = float(ds.attrs["engine_target_pressure"]), float(ds.attrs["engine_pressure_tolerance"])
    if not abs(float(ds.attrs["pressure"]) / target - 1.0) <= window:
        problems.append(f"P = {float(ds.attrs['pressure']):.4g} outside the target window {target:g} "
                        f"+- {100 * window:g} %")
    force = ds["force"].values
    if len(force):
        f_n, f_t = contact_components(ds["branch"].values, force)
        roundoff = ROUNDOFF * np.linalg.norm(force, axis=1)
        if as_relaxed:
            capped = (elastic_normal_force(ds) if str(ds.attrs.get("engine_coulomb_cap", "elastic")) == "elastic"
                      else f_n)
        else:
            capped = f_n
            if not np.all(f_n > 0):
                problems.append(f"{int(np.sum(f_n <= 0))} contact(s) with F_n <= 0")
        excess = np.abs(f_t) - float(ds.attrs["mu"]) * np.maximum(capped, 0.0) - roundoff
        if np.any(excess > 0):
            problems.append(f"{int(np.sum(excess > 0))} contact(s) beyond the Coulomb bound |F_t| <= mu F_n")
    rows = read_trace(ds)
    last = "relax" if as_relaxed else "final"
    if not rows or rows[-1].kind != last:
        problems.append("the protocol trace does not end with the relaxed state taken as the packing" if as_relaxed
                        else "the protocol trace does not end with the final relaxation")
    strains = [row.log_strain for row in accepted_stages(ds)]
    if any(b < a for a, b in zip(strains, strains[1:], strict=False)):
        problems.append("the cell was expanded: the log strain decreases along the kept stages")
    if any(row.strain <= 0 for row in rows if row.kind == "compress"):
        problems.append("a compression stage with strain <= 0")
    return problems


def stale_rollback_rows(ds: xr.Dataset) -> list[int]:
    """Trace rows (indices) of kind ``rollback`` whose packing fraction and contacts are not
    those of the state their undone stage started from (the row before that stage's
    compression): the signature of an engine that read its monitors stale after the
    rollback (an engine whose ``read_monitor`` read a stale thermo output); [] for the
    current one."""
    rows = read_trace(ds)
    stale = []
    for i, row in enumerate(rows):
        if row.kind != "rollback":
            continue
        stages = [j for j in range(i) if rows[j].kind == "compress"]
        if not stages or stages[-1] == 0:  # nothing undone, or the start state (no row): not checkable
            continue
        start = rows[stages[-1] - 1]
        # exact: the restored state is the same state, read by the same computes
        if row.packing_fraction != start.packing_fraction or row.contacts != start.contacts:
            stale.append(i)
    return stale
