"""Is a balanced packing stable under a given added damping?  The packing file's state
(positions, contacts and their tangential histories, at rest) is loaded into LAMMPS with
its own contact law, every grain is kicked (random velocities and spins of size
``--kick`` [length/time]), and the cell is run at fixed size under ``--damping`` [mass/time]
for ``--time`` time units, printing every ``--chunk`` the static residual (net force and
torque with the drag left out, over the mean contact force, as the protocol's monitor),
the largest grain speed, the kinetic energy and the pressure.

A stable equilibrium forgets the kick (the residual and the energy decay); an unstable
one amplifies it into a self-sustained oscillation.  The tangential force of Eq. (forces)
is not the gradient of an energy (k_t grows with the overlap), so a packing balanced at
one damping may be unstable at a smaller one (docs/notes/final-relaxation.md).

    python benchmarks/damping_stability.py packing.nc --damping 1 --kick 1e-6 --time 60 --chunk 5
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from engine import lammps_system as system
from engine.params import engine_parameters
from engine.plugin_abi import MAXCONTACT
from engine.protocol import monitor_residual
from engine.runtime import start_lammps
from engine.state import DiskState
from formats.packing import read_packing


def packing_state(ds) -> DiskState:
    """The packing's disks at rest with the tangential history of every contact, stored on
    both grains alike (as the engine holds it)."""
    n = int(ds.attrs["n_particles"])
    box = (float(ds.attrs["box_length_x"]), float(ds.attrs["box_length_y"]))
    partners, history, fill = np.zeros((n, MAXCONTACT)), np.zeros((n, MAXCONTACT)), np.zeros(n, dtype=int)
    for i, j, t in zip(ds["contact_i"].values, ds["contact_j"].values, ds["tangential_displacement"].values,
                       strict=True):
        for a, b in ((i, j), (j, i)):
            partners[a, fill[a]], history[a, fill[a]] = b + 1, t
            fill[a] += 1
    return DiskState(positions=np.mod(ds["position"].values, box), radii=ds["radius"].values, box=box,
                     partners=partners, tangential_displacement=history)


def packing_parameters(ds):
    """The engine parameters the packing file records (attributes engine_*; one that an
    older file lacks, e.g. final_damping, takes the current default: it does not enter here)."""
    defaults = engine_parameters()
    values = {}
    for name, default in defaults.as_dict().items():
        value = ds.attrs.get(f"engine_{name}", default)
        if isinstance(default, bool):
            value = bool(value)
        elif isinstance(default, tuple):
            value = [] if isinstance(value, str) else [float(v) for v in np.atleast_1d(value)]
        elif isinstance(value, np.generic):
            value = value.item()
        values[name] = value
    return engine_parameters(values)


def kicked_run(packing: Path, damping: float, kick: float, duration: float, chunk: float, seed: int = 1) -> list[dict]:
    ds = read_packing(packing)
    params = packing_parameters(ds)
    timestep = float(ds["trace_timestep"].values[-1])
    law = params.law(float(ds.attrs["mu"]))
    state = packing_state(ds)
    rng = np.random.default_rng(seed)
    state.velocities = rng.normal(0.0, kick, state.velocities.shape)
    state.omegas = rng.normal(0.0, kick, state.omegas.shape) / state.radii
    lmp = start_lammps()
    rows = []
    try:
        system.create_system(lmp, state, law, params.checks(), timestep)
        system.define_monitors(lmp, damping, params.spin_damping(damping))
        for step in range(1, int(round(duration / chunk)) + 1):
            system.run(lmp, max(1, int(round(chunk / timestep))))
            monitor = system.read_monitor(lmp)
            now = system.read_state(lmp)
            # every disk has mass 1 and moment of inertia R^2 / 2 (lammps_system.create_system)
            energy = 0.5 * np.sum(now.velocities**2) + 0.25 * np.sum(now.radii**2 * now.omegas**2)
            rows.append({"time": step * chunk, "pressure": monitor.pressure, "contacts": monitor.contacts,
                         "sliding": monitor.sliding, "max_speed": monitor.max_speed, "kinetic_energy": energy,
                         "static_residual": monitor_residual(monitor, params.radius_small + params.radius_large,
                                                             static=True)})
    finally:
        lmp.close()
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("packing", type=Path)
    parser.add_argument("--damping", type=float, required=True, help="added damping [mass/time]")
    parser.add_argument("--kick", type=float, default=1e-6, help="size of the random velocities [length/time]")
    parser.add_argument("--time", type=float, default=60.0, help="duration [time]")
    parser.add_argument("--chunk", type=float, default=5.0, help="report interval [time]")
    args = parser.parse_args()
    if not args.packing.exists():
        parser.error(f"{args.packing}: no such file")
    if args.damping < 0 or args.kick < 0 or args.time <= 0 or args.chunk <= 0:
        parser.error("--damping and --kick must be >= 0, --time and --chunk > 0")
    print("time  static_residual  max_speed  kinetic_energy  pressure  sliding")
    for row in kicked_run(args.packing, args.damping, args.kick, args.time, args.chunk):
        print(f"{row['time']:6.1f}  {row['static_residual']:9.3g}  {row['max_speed']:9.3g}  "
              f"{row['kinetic_energy']:9.3g}  {row['pressure']:.6f}  {row['sliding']:.0f}", flush=True)


if __name__ == "__main__":
    main()
