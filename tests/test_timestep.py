"""The adaptive timestep (src/engine/timestep.py) against the plugin and against Hertz
impacts integrated by LAMMPS, and a packing run that the plugin checks at every step."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from engine.lammps_system import read_monitor, refresh
from engine.plugin_abi import COLLISION_TIME_VARIABLE
from engine.simulate import make_packing, parameters_from_args
from engine.state import DiskState
from engine.timestep import adaptive_timestep, contact_frequency_squared, impact_collision_time, impact_overlap
from engine_helpers import lammps_with, law
from formats.packing import read_packing, read_trace

FAST = Path(__file__).with_name("fast_engine.yaml")
RADII = (0.35, 0.49)


def two_disks(overlap: float, speed: float = 0.0) -> DiskState:
    distance = sum(RADII) - overlap
    return DiskState(positions=np.array([[2.0, 3.0], [2.0 + distance, 3.0]]), radii=np.array(RADII),
                     box=(8.0, 6.0), velocities=np.array([[speed / 2, 0.0], [-speed / 2, 0.0]]))


@pytest.mark.parametrize("model,mu,rolling", [("A", 1.0, "paper"), ("B", 1.0, "paper"), ("A", 0.0, "paper"),
                                              ("A", 1.0, "radius_weighted"), ("B", 1.0, "radius_weighted")])
def test_contact_frequency_is_the_plugins(model, mu, rolling):
    """The Python frequency of the stiffest mode gives the plugin's collision time."""
    overlap = 2e-3
    lmp = lammps_with(two_disks(overlap), law(model, mu=mu, rolling=rolling))
    lmp.command("thermo_style custom step c_contacts[1] vol")  # read_monitor needs only these columns here
    lmp.command(f"variable {COLLISION_TIME_VARIABLE} internal 0.0")
    refresh(lmp)
    plugin = float(lmp.extract_variable("hm2d_collision_time"))
    lmp.close()
    ours = math.pi / math.sqrt(contact_frequency_squared(overlap, *RADII, law(model, mu=mu, rolling=rolling)))
    assert ours == pytest.approx(plugin, rel=1e-12)


@pytest.mark.parametrize("speed", [1e-3, 1e-1])
def test_impact_overlap_is_the_deepest_overlap_of_a_hertz_collision(speed):
    """Undamped head-on impact integrated by LAMMPS at 400 steps per collision."""
    law_ = law("A", mu=0.0, gamma_n=0.0, gamma_t=0.0)
    predicted = impact_overlap(speed, *RADII, law_.kn)
    duration = 2.94 * predicted / speed  # Hertz: t_c = 2.94 Delta_max / v
    lmp = lammps_with(two_disks(-1e-9, speed), law_, timestep=duration / 400)
    lmp.command("variable distance equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)")
    lmp.command("variable overlap equal 0.84-v_distance")
    lmp.command("fix record all vector 1 v_overlap")
    lmp.command("run 600")
    overlaps = np.array([lmp.extract_fix("record", 0, 1, k) for k in range(600)])
    lmp.close()
    assert overlaps.max() == pytest.approx(predicted, rel=2e-3)


def test_adaptive_timestep_respects_every_bound():
    contact_law = law("A", mu=1.0)
    collision = math.pi / math.sqrt(contact_frequency_squared(1e-3, *RADII, contact_law))
    dt = adaptive_timestep(collision, 0.0, 0.0, RADII, contact_law, 20.0, 0.5, 1.0)
    assert dt == pytest.approx(0.5 * collision / 20.0)
    # at rest and without contacts: the cap
    assert adaptive_timestep(0.0, 0.0, 0.0, RADII, contact_law, 20.0, 0.5, 2e-3) == 2e-3
    # a fast grain: bounded by the impact it can make, which shortens with speed
    slow = adaptive_timestep(0.0, 1e-4, 0.0, RADII, contact_law, 20.0, 0.5, 1.0)
    fast = adaptive_timestep(0.0, 1e-1, 0.0, RADII, contact_law, 20.0, 0.5, 1.0)
    assert fast < slow
    assert fast == pytest.approx(0.5 * impact_collision_time(2e-1, RADII, contact_law) / 20.0)
    # never above what the current overlaps allow, whatever the speed
    assert adaptive_timestep(collision, 1e-6, 0.0, RADII, contact_law, 20.0, 0.5, 1.0) <= 0.5 * collision / 20


def test_a_packing_with_the_adaptive_timestep_passes_the_plugins_check_at_every_step(tmp_path):
    """check_every = 1: the plugin checks dt against the Hertz collision time at every step
    and would stop the run; the timestep varies along the protocol and stays in bounds."""
    params = parameters_from_args(FAST, ["check_every=1"])
    out = tmp_path / "packing.nc"
    make_packing(params, 32, 3, out, verbose=False)
    steps = [row.timestep for row in read_trace(read_packing(out)) if row.md_steps > 0]
    assert max(steps) <= params.max_timestep
    assert max(steps) > 2 * min(steps)  # it did adapt


def test_read_monitor_reads_the_collision_time():
    lmp = lammps_with(two_disks(2e-3), law("A", mu=1.0))
    lmp.command("compute hm_max all reduce max vx vy vz vx vy")
    lmp.command("thermo_style custom step c_virial_pressure c_contacts[1] c_contacts[2] c_hm_max[1] "
                "c_hm_max[2] c_hm_max[3] c_hm_max[4] c_hm_max[5] vol")
    lmp.command("thermo_modify norm no")
    lmp.command("run 1")
    monitor = read_monitor(lmp)
    lmp.close()
    assert monitor.contacts == 1 and monitor.collision_time > 0
