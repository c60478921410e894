"""The packing file (writer and readers): one netCDF file per packing (format in ``docs/packing-format.md``).

Conventions of the paper: r_ij = r_i - r_j (minimum image), n_ij = r_ij/|r_ij|,
t_ij = n_ij rotated by +pi/2, F_ij = force exerted by j on i.  Each contact is stored
once, with contact_i < contact_j.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from engine import __version__
from engine.params import EngineParameters, without_neutral_later
from engine.state import UNRECORDED, PackingResult, StageRecord, StructureSnapshot

from .layout import check_layout
from .netcdf import netcdf_global_attributes, read_netcdf

LENGTH, FORCE, TIME = "length", "force", "time"  # the study's units (config/engine.yaml)


def _var(dims, data, units: str, long_name: str) -> xr.Variable:
    return xr.Variable(dims, np.asarray(data), attrs={"units": units, "long_name": long_name})


def packing_dataset(result: PackingResult, params: EngineParameters, seed: int) -> xr.Dataset:
    """The packing as an xarray Dataset with the names of the packing-file format."""
    state, contacts = result.state, result.contacts
    p, c, xy = ("particle",), ("contact",), ("particle", "xy")
    data = {
        "position": _var(xy, state.positions, LENGTH, "particle position, wrapped into the cell"),
        "radius": _var(p, state.radii, LENGTH, "particle radius"),
        "velocity": _var(xy, state.velocities, f"{LENGTH}/{TIME}", "particle velocity"),
        "angular_velocity": _var(p, state.omegas, f"1/{TIME}", "particle angular velocity (z)"),
        "net_force": _var(xy, result.net_force, FORCE, "total contact force on the particle (residual)"),
        "net_torque": _var(p, result.net_torque, f"{FORCE} {LENGTH}", "total contact torque on the particle (residual)"),
        "contact_i": _var(c, contacts.i.astype(np.int64), "1", "0-based index of particle i"),
        "contact_j": _var(c, contacts.j.astype(np.int64), "1", "0-based index of particle j (j > i)"),
        "branch": _var(("contact", "xy"), contacts.branch, LENGTH, "branch vector r_ij = r_i - r_j (minimum image)"),
        "force": _var(("contact", "xy"), contacts.force, FORCE, "contact force F_ij exerted by j on i (normal + tangential)"),
        "overlap": _var(c, contacts.overlap, LENGTH, "normal overlap Delta^(n) = R_i + R_j - |r_ij|"),
        "tangential_displacement": _var(c, contacts.tangential_displacement, LENGTH,
                                        "elastic tangential displacement Delta^(t), Eq. (rotation)"),
    }
    data.update(trace_variables(result.trace))
    data.update(structure_variables(result.structure))
    attrs: dict[str, Any] = {
        **netcdf_global_attributes("Jammed frictional disk packing (Lemaitre et al., PRB 103, 054110)",
                                   f"engine {__version__} (python -m engine.simulate), LAMMPS {result.lammps_version} "
                                   "with the hertz/mindlin/2d plugin",
                                   f"jamming protocol ({params.protocol}, mu = {params.mu:g}, model {params.model}), "
                                   f"seed {seed}"),
        "box_length_x": float(state.box[0]),
        "box_length_y": float(state.box[1]),
        "mu": float(params.mu),
        "model": params.model,
        "protocol": params.protocol,
        "seed": int(seed),
        "kn": float(params.kn),
        "kt": float(params.kt),
        "gamma_n": float(params.gamma_n),
        "gamma_t": float(params.gamma_t),
        "timestep": float(params.timestep),
        "target_pressure": float(params.target_pressure),
        "pressure": float(result.pressure),
        "packing_fraction": float(result.packing_fraction),
        "max_force_residual": float(result.max_force_residual),
        "max_torque_residual": float(result.max_torque_residual),
        "n_particles": int(state.n_particles),
        "n_contacts": int(len(contacts.i)),
        "compression_cycles": int(result.cycles),
        "jamming_packing_fraction": float(result.jamming_packing_fraction),
        "max_relaxed_pressure": float(result.max_relaxed_pressure),
        "switch_packing_fraction": float(result.switch_packing_fraction),
        "md_steps": int(result.steps),
        "wall_seconds": float(result.wall_seconds),
        "lammps_version": result.lammps_version,
        "software_version": __version__,
        # which engine code made it (engine.code_digest), read when the run started; "A+B" if
        # a checkpoint of code A was resumed by code B
        "engine_code_digest": "+".join(result.code_digests) or UNRECORDED,
        "lammps_input": result.input_deck,
        "sign_conventions": "r_ij = r_i - r_j; n_ij = r_ij/|r_ij|; t_ij = n_ij rotated by +pi/2; F_ij: force of j on i",
    }
    attrs.update({f"engine_{k}": _attribute(v) for k, v in params.as_dict().items()})
    xy_coord = ("xy", ["x", "y"], {"long_name": "Cartesian component"})
    return xr.Dataset(data, coords={"xy": xy_coord}, attrs=attrs)


def _attribute(value: Any) -> Any:
    """A netCDF attribute value: booleans as 0/1, lists as float arrays ("none" if empty)."""
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, (list, tuple)):
        return np.asarray(value, dtype=float) if len(value) else "none"
    return value


def engine_settings_differences(attrs: dict, settings: dict) -> list[str]:
    """The engine settings (config/engine.yaml keys) in which a packing file's attributes
    (``engine_<key>``) differ from ``settings``, each as "key: file value != value";
    empty when the file was made with exactly these settings."""
    differences = []
    for key, value in sorted(settings.items()):
        stored, wanted = attrs.get(f"engine_{key}"), _attribute(value)
        if stored is None and key not in without_neutral_later({key: value}):
            continue  # a file from before the parameter existed did what its neutral value does
        if stored is None or not np.array_equal(np.asarray(stored), np.asarray(wanted)):
            differences.append(f"{key}: {'absent' if stored is None else plain(stored)} != {plain(wanted)}")
    return differences


def plain(value: Any) -> Any:
    """An attribute value as Python writes it (numpy scalars and arrays as numbers and lists)."""
    return np.asarray(value).tolist() if isinstance(value, (np.ndarray, np.generic)) else value


# the protocol trace: one row per stage (engine.state.StageRecord), along `stage`
TRACE_UNITS = {
    "cycle": ("1", "compression cycle of the stage"),
    "kind": ("", "compress, relax, final, rollback (state restored to before the stage) or switch (mu restored)"),
    "strain": ("1", "strain of a compression stage, -ln(L_after / L_before) of the cell side"),
    "log_strain": ("1", "-ln(L / L_0) of the cell side after the stage"),
    "packing_fraction": ("1", "packing fraction after the stage"),
    "pressure": (FORCE + "/" + LENGTH, "virial pressure after the stage"),
    "contacts": ("1", "contacts after the stage"),
    "sliding": ("1", "contacts at the Coulomb limit after the stage"),
    "max_speed": (f"{LENGTH}/{TIME}", "max over grains of max(|v_i|, |w_i| R_i) after the stage"),
    "mu": ("1", "friction coefficient during the stage"),
    "md_steps": ("1", "MD steps of the stage"),
    "timestep": (TIME, "MD timestep at the end of the stage"),
    "residual": ("1", "max |F_i| / mean contact force (estimated from the virial) after the stage"),
}


def trace_variables(trace: list[StageRecord]) -> dict[str, xr.Variable]:
    """The protocol trace as variables ``trace_<column>`` along the ``stage`` dimension."""
    out = {}
    for column in StageRecord.columns():
        values = [getattr(row, column) for row in trace]
        units, meaning = TRACE_UNITS[column]
        array = np.asarray(values, dtype=str) if column == "kind" else np.asarray(values)
        attrs = {"long_name": meaning} | ({"units": units} if units else {})
        out[f"trace_{column}"] = xr.Variable(("stage",), array, attrs=attrs)
    return out


# the disk centres along the compression (engine.state.StructureSnapshot), along `structure`
STRUCTURE_UNITS = {
    "target_packing_fraction": ("1", "requested packing fraction (engine.structure_packing_fractions)"),
    "packing_fraction": ("1", "packing fraction of the saved state: the first kept relaxed state at or above the "
                              "requested one"),
    "pressure": (FORCE + "/" + LENGTH, "virial pressure of the saved state"),
    "mu": ("1", "friction coefficient in force when the state was reached"),
    "log_strain": ("1", "-ln(L / L_0) of the cell side at the saved state"),
}


def structure_variables(structure: list[StructureSnapshot]) -> dict[str, xr.Variable]:
    """The saved states along the compression as ``structure_<field>`` variables along the
    ``structure`` dimension; none where no state was saved."""
    if not structure:
        return {}
    out = {f"structure_{name}": _var(("structure",), [getattr(s, name) for s in structure], units, meaning)
           for name, (units, meaning) in STRUCTURE_UNITS.items()}
    out["structure_box_length"] = _var(("structure", "xy"), [s.box for s in structure], LENGTH,
                                       "cell sides (L_x, L_y) of the saved state")
    out["structure_position"] = _var(("structure", "particle", "xy"), [s.positions for s in structure], LENGTH,
                                     "disk centre in the saved state, wrapped into its cell")
    return out


def read_structure(dataset: xr.Dataset) -> list[StructureSnapshot]:
    """The states saved along the compression of a packing file (empty if none)."""
    if "structure_position" not in dataset:
        return []
    columns = {name: dataset[f"structure_{name}"].values for name in STRUCTURE_UNITS}
    boxes, positions = dataset["structure_box_length"].values, dataset["structure_position"].values
    return [StructureSnapshot(**{name: float(values[s]) for name, values in columns.items()},
                              box=(float(boxes[s, 0]), float(boxes[s, 1])), positions=positions[s])
            for s in range(len(boxes))]


def read_trace(dataset: xr.Dataset) -> list[StageRecord]:
    """The protocol trace of a packing file, as records."""
    columns = StageRecord.columns()
    rows = zip(*(dataset[f"trace_{column}"].values for column in columns), strict=True)
    kinds = {"cycle": int, "kind": str, "md_steps": int}
    return [StageRecord(**{c: kinds.get(c, float)(v) for c, v in zip(columns, row, strict=True)}) for row in rows]


REQUIRED = {name: None for name in ("position", "contact_i", "contact_j", "branch", "force")}  # what every reader uses


def read_packing(path: Path) -> xr.Dataset:
    """A packing file (loaded into memory, file closed); refused if it lacks the variables
    of a packing (docs/packing-format.md)."""
    return check_layout("packing", path, read_netcdf(path), REQUIRED)
