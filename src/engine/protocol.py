"""The jamming protocol of the paper (Sec. II and Sec. IV.C), driven through LAMMPS.

Starting from a dilute random state, the square cell is compressed isotropically in
cycles (a compression stage at a fixed rate per MD step, then a relaxation stage) until
the relaxed packing is jammed at the target pressure; the final state is relaxed to
mechanical equilibrium and its velocities set to zero.  The added damping is a viscous
drag on velocities and spins (``global_damping``).

* Relaxation ``fixed`` runs the paper's schedule; ``adaptive`` ends a relaxation stage
  as soon as its purpose is met: grains at rest (dilute gas) or force residual under
  tolerance (jammed).
* Near the target, compression stages shrink to the strain that a secant on P^(2/3)
  (Hertz: P ~ (phi - phi_J)^(3/2)) predicts, and expand the cell if P overshoots.
* ``friction_switch``: mu = 0 until the first jammed relaxed state, then mu restored.

After every cycle a checkpoint (LAMMPS restart file + JSON of the protocol state) is
written; a run started again with the same parameters resumes from it.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from .contact_law import Contacts, evaluate_contacts, find_overlapping_pairs
from .initial_state import random_start, validate_start
from .lammps_system import DiskState, create_system, pair_style_command, read_forces, read_state, restore_system
from .params import EngineParameters


class ProtocolError(RuntimeError):
    """The protocol could not reach a valid packing; the message says why."""


@dataclass
class Monitor:
    """What a relaxation checks, read from LAMMPS's last thermo output."""

    step: int
    pressure: float  # virial pressure [force/length]
    contacts: float
    sliding: float
    max_force: float  # max_i |F_i|
    max_torque: float  # max_i |tau_i|
    max_speed: float  # max_i max(|v_i|, |w_i| R_i)
    packing_fraction: float
    residual: float = 0.0  # max |F_i| / estimated mean contact force (0 without contacts)


@dataclass
class ProtocolState:
    """Protocol progress, checkpointed after each cycle."""

    cycle: int = 0
    steps: int = 0
    mu_now: float = 0.0
    branch_points: list = field(default_factory=list)  # [log strain, P] of jammed relaxed states since the last unjamming
    step: float = 0.0  # current compression strain of a stage (0: not set yet)
    last_strain: float = 0.0  # strain of the last stage
    log_strain: float = 0.0  # -ln(L / L_0) of the cell side
    switched_at_cycle: int = -1
    last_pressure: float = 0.0
    last_jammed: bool = False
    wall_seconds: float = 0.0


@dataclass
class PackingResult:
    """A final packing in mechanical equilibrium and everything the packing file stores."""

    state: DiskState
    contacts: Contacts
    net_force: np.ndarray
    net_torque: np.ndarray
    pressure: float
    packing_fraction: float
    max_force_residual: float
    max_torque_residual: float
    cycles: int
    steps: int
    wall_seconds: float
    lammps_version: str


def log(message: str, rank: int) -> None:
    if rank == 0:
        print(message, flush=True)


class JammingProtocol:
    """Runs the protocol for one packing; ``run()`` returns a :class:`PackingResult`."""

    def __init__(self, params: EngineParameters, n_particles: int, seed: int, lmp,
                 checkpoint_dir: Path | None = None, verbose: bool = True, start: DiskState | None = None):
        if start is not None:
            validate_start(start)
            n_particles = start.n_particles
        self.start = start
        self.p = params
        self.n = n_particles
        self.seed = seed
        self.lmp = lmp
        self.rank = int(lmp.extract_setting("world_rank"))
        self.checkpoint_dir = Path(checkpoint_dir) if checkpoint_dir else None
        self.verbose = verbose
        self.s = ProtocolState()
        self._t0 = time.perf_counter()

    # ----- set-up -------------------------------------------------------------------
    def fingerprint(self) -> str:
        """Hash of everything that determines the packing: a checkpoint is only resumed
        by the run it was written for."""
        text = json.dumps({"params": self.p.as_dict(), "n": self.n, "seed": self.seed}, sort_keys=True)
        digest = hashlib.sha256(text.encode())
        if self.start is not None:
            digest.update(np.ascontiguousarray(self.start.positions).tobytes())
            digest.update(np.ascontiguousarray(self.start.radii).tobytes())
        return digest.hexdigest()[:16]

    def _mu_initial(self) -> float:
        return 0.0 if self.p.protocol == "friction_switch" else self.p.mu

    def _define_monitors(self) -> None:
        for command in (
            "variable hm_f atom sqrt(fx*fx+fy*fy)",
            "compute hm_spin all property/atom tqz omegaz",
            "variable hm_t atom abs(c_hm_spin[1])",
            "variable hm_vt atom sqrt(vx*vx+vy*vy)",
            "variable hm_vr atom abs(c_hm_spin[2])*radius",
            "variable hm_v atom 0.5*(v_hm_vt+v_hm_vr+abs(v_hm_vt-v_hm_vr))",  # max of the two
            "compute hm_max all reduce max v_hm_f v_hm_t v_hm_v",
            "thermo_style custom step c_virial_pressure c_contacts[1] c_contacts[2] "
            "c_hm_max[1] c_hm_max[2] c_hm_max[3] vol",
            "thermo_modify norm no lost error",
            f"thermo {self.p.check_interval}",
            # the added damping: drag -gamma v on velocities, and -gamma' w on spins with
            # gamma' = gamma <R^2>/2 (moment of inertia over mass), so both decay alike
            f"fix hm_drag all viscous {self.p.global_damping!r}",
            f"fix hm_spin_drag all viscous/sphere {self.p.global_damping * self._mean_r2_over_2()!r}",
        ):
            self.lmp.command(command)

    def _mean_r2_over_2(self) -> float:
        return 0.25 * (self.p.radius_small**2 + self.p.radius_large**2)

    def _build(self) -> None:
        state = self.start or random_start(self.n, self.p.radius_small, self.p.radius_large,
                                           self.p.initial_packing_fraction, self.seed)
        self.s.mu_now = self._mu_initial()
        create_system(self.lmp, state, self.p.law(self.s.mu_now), self.p.checks(), self.p.timestep)
        self._define_monitors()
        self._disk_area = float(np.pi * np.sum(state.radii**2))

    def _restore(self, restart: Path, saved: dict) -> None:
        self.s = ProtocolState(**saved["state"])
        restore_system(self.lmp, restart, self.p.law(self.s.mu_now), self.p.checks(), self.p.timestep)
        self._define_monitors()
        radii = read_state(self.lmp).radii
        self._disk_area = float(np.pi * np.sum(radii**2))
        log(f"resumed from checkpoint at cycle {self.s.cycle} (step {self.s.steps})", self.rank)

    # ----- checkpoints --------------------------------------------------------------
    def _checkpoint_files(self) -> tuple[Path, Path]:
        assert self.checkpoint_dir is not None
        return self.checkpoint_dir / "state.restart", self.checkpoint_dir / "protocol.json"

    def _load_checkpoint(self) -> dict | None:
        if self.checkpoint_dir is None:
            return None
        restart, meta = self._checkpoint_files()
        if not (restart.exists() and meta.exists()):
            return None
        saved = json.loads(meta.read_text())
        if saved.get("fingerprint") != self.fingerprint():
            raise ProtocolError(f"checkpoint in {self.checkpoint_dir} was written for other parameters; "
                                "remove it to start again")
        return saved

    def _write_checkpoint(self) -> None:
        if self.checkpoint_dir is None:
            return
        restart, meta = self._checkpoint_files()
        if self.rank == 0:
            self.checkpoint_dir.mkdir(parents=True, exist_ok=True)
        tmp_restart = restart.with_name(restart.name + ".tmp")
        self.lmp.command(f"write_restart {tmp_restart}")
        if self.rank == 0:
            self.s.wall_seconds += time.perf_counter() - self._t0
            self._t0 = time.perf_counter()
            os.replace(tmp_restart, restart)
            tmp_meta = meta.with_name(meta.name + ".tmp")
            tmp_meta.write_text(json.dumps({"fingerprint": self.fingerprint(), "state": asdict(self.s)}))
            os.replace(tmp_meta, meta)

    # ----- running ------------------------------------------------------------------
    def _monitor(self) -> Monitor:
        thermo = self.lmp.last_thermo()
        area = float(thermo["Volume"])
        m = Monitor(step=int(thermo["Step"]), pressure=float(thermo["c_virial_pressure"]),
                    contacts=float(thermo["c_contacts[1]"]), sliding=float(thermo["c_contacts[2]"]),
                    max_force=float(thermo["c_hm_max[1]"]), max_torque=float(thermo["c_hm_max[2]"]),
                    max_speed=float(thermo["c_hm_max[3]"]), packing_fraction=self._disk_area / area)
        if m.contacts > 0 and m.pressure > 0:
            # mean normal force from the virial, P = (1/2A) sum F.r, with |r| ~ mean diameter
            mean_diameter = self.p.radius_small + self.p.radius_large
            mean_force = 2.0 * m.pressure * area / (m.contacts * mean_diameter)
            m.residual = max(m.max_force / mean_force, 2.0 * m.max_torque / (mean_force * mean_diameter))
        elif m.contacts > 0:
            m.residual = math.inf
        return m

    def _run(self, steps: int, start: int | None = None, stop: int | None = None) -> None:
        bounds = f" start {start} stop {stop}" if start is not None else ""
        self.lmp.command(f"run {steps}{bounds}")
        self.s.steps += steps

    def _compress(self, strain: float) -> Monitor:
        """Change the cell side by the factor exp(-strain) at the compression rate."""
        rate = self.p.length_strain_per_step()
        total = max(self.p.check_interval, int(round(abs(math.expm1(-strain)) / rate)))
        factor = math.exp(-strain)
        self.lmp.command(f"fix hm_deform all deform 1 x scale {factor!r} y scale {factor!r} remap x")
        begin = int(self.lmp.get_thermo("step"))
        done = 0
        while done < total:
            chunk = min(self.p.check_interval, total - done)
            self._run(chunk, begin, begin + total)
            done += chunk
        self.lmp.command("unfix hm_deform")
        self.s.log_strain += strain
        self.s.last_strain = strain
        return self._monitor()

    def _relaxed(self, m: Monitor, tolerance: float) -> bool:
        if m.pressure > self.p.jamming_pressure:
            return m.residual < tolerance
        return m.max_speed < self.p.rest_speed

    def _relax(self, tolerance: float, max_steps: int, fixed: bool) -> tuple[Monitor, int]:
        steps = 0
        m = self._monitor()
        target = self.p.relaxation_steps if fixed else max_steps
        while steps < target:
            chunk = min(self.p.check_interval, target - steps)
            self._run(chunk)
            steps += chunk
            m = self._monitor()
            if not fixed and self._relaxed(m, tolerance):
                break
        return m, steps

    def _next_strain(self) -> float:
        """Strain of the next compression stage (negative: an expansion).

        Below the target a stage compresses by ``step`` (initially the paper's
        compression_steps at the compression rate), or less where the last two jammed
        relaxed states predict the target closer: P^(2/3) is linear in strain above
        jamming for Hertz contacts (P ~ (phi - phi_J)^(3/2)).  Above the target the
        cell expands by the strain the same secant predicts (half the last stage
        without one), and ``step`` is halved, so that the target is bracketed ever
        more tightly from below."""
        target, tol = self.p.target_pressure, self.p.pressure_tolerance
        cycle_strain = self.p.length_strain_per_step() * self.p.compression_steps
        if self.s.step <= 0:
            self.s.step = cycle_strain
        pressure = self.s.last_pressure
        points = self.s.branch_points
        predicted = None
        if len(points) >= 2:
            (e1, p1), (e2, p2) = points[-2], points[-1]
            slope = (p2 ** (2 / 3) - p1 ** (2 / 3)) / (e2 - e1) if e2 != e1 else 0.0
            if slope > 0:
                predicted = (target ** (2 / 3) - p2 ** (2 / 3)) / slope
        if pressure > target * (1 + tol):
            self.s.step *= 0.5
            strain = predicted if predicted is not None and predicted < 0 else -0.5 * abs(self.s.last_strain)
            return max(strain, -cycle_strain)
        if predicted is not None and predicted > 0:
            return min(predicted, self.s.step)
        return self.s.step

    def _progress(self, stage: str, m: Monitor, seconds: float, steps: int) -> None:
        if self.verbose:
            rate = steps / seconds if seconds > 0 else float("nan")
            log(f"cycle {self.s.cycle:4d} {stage:9s} step {self.s.steps:10d} phi {m.packing_fraction:.5f} "
                f"P {m.pressure:.5g} contacts {m.contacts:.0f} residual {m.residual:.3g} "
                f"max speed {m.max_speed:.3g} mu {self.s.mu_now:g} {rate:.0f} steps/s", self.rank)

    def _within_target(self, m: Monitor) -> bool:
        return abs(m.pressure / self.p.target_pressure - 1.0) <= self.p.pressure_tolerance

    def run(self) -> PackingResult:
        saved = self._load_checkpoint()
        if saved is None:
            self._build()
            self.lmp.command("run 0")
            m = self._monitor()
        else:
            restart, _ = self._checkpoint_files()
            self._restore(restart, saved)
            self.lmp.command("run 0")
            m = self._monitor()
        fixed = self.p.relaxation == "fixed"
        while True:
            m = self._cycles(m, fixed)
            result = self._finish()
            if result is not None:
                return result
            # the packing crept or unjammed instead of settling: compress on
            self.s.last_jammed = False
            m = self._monitor()
            log(f"cycle {self.s.cycle}: final relaxation did not settle (P = {m.pressure:.4g}, residual "
                f"{m.residual:.3g}); back to compression cycles", self.rank)

    def _cycles(self, m: Monitor, fixed: bool) -> Monitor:
        """Compression cycles until a relaxed, jammed state lies within the target pressure."""
        while not (self.s.last_jammed and self._within_target(m)):
            if self.s.cycle >= self.p.max_cycles:
                raise ProtocolError(f"no packing at P = {self.p.target_pressure} after {self.s.cycle} cycles "
                                    f"(last P = {m.pressure:.4g}); raise max_cycles or the compression rate")
            self.s.cycle += 1
            t = time.perf_counter()
            steps0 = self.s.steps
            m = self._compress(self._next_strain())
            self._progress("compress", m, time.perf_counter() - t, self.s.steps - steps0)
            t = time.perf_counter()
            m, steps = self._relax(self.p.relaxed_force_tolerance, self.p.max_relaxation_steps, fixed)
            self._progress("relax", m, time.perf_counter() - t, steps)
            jammed = m.pressure > self.p.jamming_pressure and m.residual < self.p.relaxed_force_tolerance
            self.s.last_jammed, self.s.last_pressure = jammed, m.pressure
            if jammed:
                self.s.branch_points.append([self.s.log_strain, m.pressure])
            else:
                self.s.branch_points = []
            if jammed and self.p.protocol == "friction_switch" and self.s.switched_at_cycle < 0:
                self._switch_friction_on()
                # friction changes P(strain): forget the frictionless points but this one
                self.s.branch_points = self.s.branch_points[-1:]
            self._write_checkpoint()
        return m

    def _switch_friction_on(self) -> None:
        self.s.mu_now = self.p.mu
        self.s.switched_at_cycle = self.s.cycle
        self.lmp.command(pair_style_command(self.p.law(self.s.mu_now), self.p.checks()))
        log(f"cycle {self.s.cycle}: jammed without friction; mu switched to {self.p.mu:g}", self.rank)

    def _finish(self) -> PackingResult | None:
        """Relax to mechanical equilibrium, zero velocities and spins, and verify the
        exact residuals; relax further (within max_final_relaxation_steps) if needed.
        None if the state does not settle within that budget or leaves the target
        pressure window (a creeping frictional packing): the caller compresses on."""
        tolerance = self.p.final_force_tolerance
        budget = self.p.max_final_relaxation_steps
        # the monitor's residual estimates the mean contact force from the virial; aim
        # below the tolerance so that the exact check passes at the first try
        monitor_target = 0.3 * tolerance
        spent = 0
        while True:
            t = time.perf_counter()
            m, steps = self._relax(monitor_target, budget - spent, fixed=False)
            spent += steps
            self._progress("final", m, time.perf_counter() - t, steps)
            if not self._within_target(m):
                return None
            result = self._static_result()
            if max(result.max_force_residual, result.max_torque_residual) <= tolerance:
                return result
            if spent >= budget:
                return None
            monitor_target *= 0.3

    def _static_result(self) -> PackingResult:
        # zero the velocities and spins: the state is then static, and its forces are
        # those of mechanical equilibrium (no damping terms)
        self.lmp.command("velocity all set 0.0 0.0 0.0")
        self.lmp.command("set group all omega 0.0 0.0 0.0")
        self.lmp.command("run 0")
        state = read_state(self.lmp)
        net_force, net_torque = read_forces(self.lmp)
        pairs = find_overlapping_pairs(state.positions, state.radii, state.box)
        contacts = evaluate_contacts(pairs, state.positions, state.velocities, state.omegas, state.radii,
                                     state.box, state.pair_shear(pairs), self.p.law(self.s.mu_now))
        area = state.box[0] * state.box[1]
        force = contacts.force
        mean_force = float(np.mean(np.hypot(force[:, 0], force[:, 1])))
        mean_torque = float(np.mean(np.abs(contacts.torque))) if self.s.mu_now > 0 else 0.0
        self.s.wall_seconds += time.perf_counter() - self._t0
        self._t0 = time.perf_counter()
        return PackingResult(
            state=state, contacts=contacts, net_force=net_force, net_torque=net_torque,
            pressure=float(np.sum(force * contacts.branch) / (2.0 * area)),
            packing_fraction=float(np.pi * np.sum(state.radii**2) / area),
            max_force_residual=float(np.max(np.hypot(net_force[:, 0], net_force[:, 1])) / mean_force),
            max_torque_residual=float(np.max(np.abs(net_torque)) / mean_torque) if mean_torque > 0 else 0.0,
            cycles=self.s.cycle, steps=self.s.steps, wall_seconds=self.s.wall_seconds,
            lammps_version=str(self.lmp.version()),
        )
