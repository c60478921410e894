"""The jamming protocol of the paper (Sec. II and Sec. IV.D), driven through LAMMPS.

Starting from a dilute random state, the square cell is compressed isotropically in
cycles (a compression stage at the strain rate, then a relaxation stage with the
paper's "added damping", a viscous drag) until the relaxed packing is jammed at the
target pressure; the final state is relaxed to mechanical equilibrium and its
velocities set to zero (or, with ``final_state: as_relaxed``, the first relaxed state in
the target window is taken as it is).

Compression only.  The cell is never expanded: the paper's packings are reached by
compression from below, and frictional packings remember their history.  A stage
whose relaxed state lies above the target window (jammed there, or still creeping there
after ``overshoot_time``) is undone (the state before
it is restored bit for bit) and retried with a smaller strain cap: where P^(2/3),
linear in strain above jamming for Hertz contacts (P ~ (phi - phi_J)^(3/2)), puts the
target between the two states, at most half the strain tried.  Below the target a
stage strains by the cap (``stage_strain`` until an overshoot), or less where the last
two jammed states predict the target.

``friction_switch`` (Sec. IV.D): mu = 0 until the first jammed relaxed state *below*
the target window (bracketed the same way), then mu restored and compression
continued with friction to the target.

Relaxations follow the paper's fixed duration or end once their purpose is met
(``relaxation: adaptive``): grains at rest (dilute) or force residual under tolerance
(jammed).  With ``adaptive_timestep`` each stretch of ``check_interval`` steps runs at
the largest safe timestep (``engine.timestep``); rates stay per unit time.

The disk centres are saved at the first kept state at or above each of
``structure_packing_fractions`` (the dilute phase, for its structure factor).

Every stage is a row of the protocol trace written to the packing file.  After every
accepted cycle, and after every round of a final relaxation that did not settle, a
checkpoint is written; a run started again with the same parameters resumes from it (in
the final relaxation, with its next round).
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import asdict, dataclass

import numpy as np

from . import lammps_system as system
from .checkpoint import Checkpoint, run_fingerprint
from .code_digest import engine_code_digest
from .final_state import measure_packing_as_relaxed, measure_static_packing
from .initial_state import random_start, validate_start
from .params import EngineParameters
from .progress import Progress, packing_result, time_guide
from .state import UNRECORDED, DiskState, PackingResult, Snapshot, StageRecord
from .timestep import adaptive_timestep, approach_speed, max_squeeze_time


class ProtocolError(RuntimeError):
    """The protocol could not reach a valid packing; the message says why."""


@dataclass
class Reading:
    """A monitor reading with what the protocol derives from it."""

    monitor: system.Monitor
    packing_fraction: float
    residual: float  # max(|F_i|, 2|tau_i|/d) / mean contact force estimated from the virial

    @property
    def pressure(self) -> float:
        return self.monitor.pressure


def log(message: str, rank: int) -> None:
    if rank == 0:
        print(message, flush=True)


# the smallest compression stage worth trying [log strain of a side]: ~1e-7 of the strain
# from jamming to the target window; a cap below it means no stage can land in the window
MIN_STAGE_STRAIN = 1.0e-10

# a final relaxation gives up early when this many successive intervals between its rounds
# each project its residual's decay past GIVE_UP_MARGIN times the time left: one interval
# alone can be a transient, and the margin covers a decay that speeds up (measured at
# N = 16000: from 8.0 % to 9.9 % per round over 10 rounds, where the projection was 9x the
# time left).  Code constants, not engine settings: they change no packing that settles
# within three rounds (every committed reference packing did, in one or two).
DECAY_INTERVALS = 2
GIVE_UP_MARGIN = 3.0


def final_relaxation_is_hopeless(rounds: list[tuple[float, float]], tolerance: float, time_left: float,
                                 intervals: int = DECAY_INTERVALS, margin: float = GIVE_UP_MARGIN) -> bool:
    """Whether a final relaxation cannot reach ``tolerance`` in ``time_left`` [time], as
    each of its last ``intervals`` (>= 1) intervals between rounds projects.

    ``rounds``: (time spent [time], residual of the exact balance check) at the end of
    each round so far.  Over an interval the residual decays at the rate
    lambda = ln(r_0 / r_1) / (t_1 - t_0); reaching the tolerance from the last residual r
    then takes ln(r / tolerance) / lambda (never, if lambda <= 0), and the interval says
    "hopeless" when that exceeds ``margin`` * ``time_left``.  Measured at N = 16000 (the
    paper-scale benchmark): rounds of 50 time units ended at 2.62e-6, 2.41e-6, 2.21e-6, a
    projected ~3200 time units against the 350 left."""
    if intervals < 1:
        raise ValueError(f"intervals must be >= 1, not {intervals}")
    if len(rounds) < intervals + 1:
        return False
    last = rounds[-1][1]
    if not last > tolerance:
        return False
    need = math.log(last / tolerance)
    for (t0, r0), (t1, r1) in zip(rounds[-intervals - 1:-1], rounds[-intervals:], strict=True):
        if not (t1 > t0 and 0.0 < r0 < math.inf and 0.0 < r1 < math.inf):
            return False  # nothing to project from
        rate = math.log(r0 / r1) / (t1 - t0)
        if rate > 0.0 and need / rate <= margin * time_left:
            return False
    return True


def monitor_residual(monitor: system.Monitor, mean_diameter: float, static: bool = False) -> float:
    """max |F_i| / mean contact force, and the same for torques (over mean force x mean
    radius), from the monitor; the mean normal force from the virial, P = (1/2A) sum F.r
    with |r| ~ ``mean_diameter``.  ``static``: the net force and torque with the added drag
    left out.  0 without contacts; inf with contacts but no pressure."""
    if monitor.contacts > 0 and monitor.pressure > 0:
        mean_force = 2.0 * monitor.pressure * monitor.area / (monitor.contacts * mean_diameter)
        force, torque = ((monitor.max_static_force, monitor.max_static_torque) if static
                         else (monitor.max_force, monitor.max_torque))
        return max(force / mean_force, 2.0 * torque / (mean_force * mean_diameter))
    return math.inf if monitor.contacts > 0 else 0.0


class JammingProtocol:
    """Runs the protocol for one packing; ``run()`` returns a :class:`PackingResult`."""

    def __init__(self, params: EngineParameters, n_particles: int, seed: int, lmp,
                 checkpoint_dir=None, verbose: bool = True, start: DiskState | None = None):
        if start is not None:
            validate_start(start)
            n_particles = start.n_particles
        self.start = start
        self.params = params
        self.n_particles = n_particles
        self.seed = seed
        self.lmp = lmp
        self.rank = system.world_rank(lmp)
        self.checkpoint = (Checkpoint(checkpoint_dir, run_fingerprint(params, n_particles, seed, start), self.rank)
                           if checkpoint_dir else None)
        self.verbose = verbose
        self.progress = Progress()
        self.before_stage: tuple[Snapshot, dict] | None = None  # for a rollback
        self._clock = time.perf_counter()
        self._final_failure = ""  # why the last final relaxation gave no packing (for the log)
        self._static_residual = False  # the residual without the added drag (final relaxation)
        # a state restored by a rollback gets a stage before any final relaxation: one in the
        # window is the state whose final relaxation did not settle (_after_unsettled_final)
        self._stage_pending = False
        self._disk_area = 0.0
        self._radii: tuple[float, ...] = (params.radius_small, params.radius_large)
        self._code_digest = engine_code_digest()  # the code this process runs, read at its start

    # ----- set-up -------------------------------------------------------------------
    def _set_damping(self, damping: float, spin_damping: float) -> None:
        """The added damping from now on: ``damping`` [mass/time] on velocities,
        ``spin_damping`` [mass length^2/time] on spins."""
        system.set_damping(self.lmp, damping, spin_damping)

    def _build(self) -> None:
        p = self.params
        state = self.start or random_start(self.n_particles, p.radius_small, p.radius_large,
                                           p.initial_packing_fraction, self.seed)
        self.progress.mu_now = 0.0 if p.protocol == "friction_switch" else p.mu
        self.progress.timestep = p.timestep
        self.progress.strain_cap = p.stage_strain
        self.progress.code_digests = [self._code_digest]
        system.start_input_deck(self.lmp)
        system.create_system(self.lmp, state, p.law(self.progress.mu_now), p.checks(), p.timestep)
        system.define_monitors(self.lmp, p.global_damping, p.compression_spin_damping())
        self._remember_radii(state.radii)

    def _remember_radii(self, radii: np.ndarray) -> None:
        """The disks' total area (for the packing fraction) and the distinct radii (for the timestep)."""
        self._disk_area = float(np.pi * np.sum(radii**2))
        self._radii = tuple(float(r) for r in np.unique(radii))

    def _resume(self, saved: dict) -> None:
        self.progress = Progress(**saved)
        digests = self.progress.code_digests or [UNRECORDED]  # a checkpoint from before the digest
        if digests[-1] != self._code_digest:
            digests.append(self._code_digest)  # resumed by other code: the file will say so
        self.progress.code_digests = digests
        p = self.params
        system.start_input_deck(self.lmp)
        system.restore_system(self.lmp, self.checkpoint.restart_file, p.law(self.progress.mu_now), p.checks(),
                              self.progress.timestep)
        system.define_monitors(self.lmp, p.global_damping, p.compression_spin_damping())
        self._remember_radii(system.read_state(self.lmp).radii)
        if self.verbose:
            within = (f", in its final relaxation after {len(self.progress.final_rounds)} round(s)"
                      if self.progress.final_rounds else "")
            log(f"resumed from checkpoint at cycle {self.progress.cycle} (MD step {self.progress.md_steps}){within}",
                self.rank)

    # ----- readings and running ---------------------------------------------------
    def _read(self) -> Reading:
        monitor = system.read_monitor(self.lmp)
        # the final relaxation seeks static balance: its residual leaves the drag out
        residual = monitor_residual(monitor, self.params.radius_small + self.params.radius_large,
                                    static=self._static_residual)
        return Reading(monitor, self._disk_area / monitor.area, residual)

    def _next_timestep(self, reading: Reading, affine_speed: float) -> float:
        p = self.params
        if not p.adaptive_timestep:
            return p.timestep
        return adaptive_timestep(reading.monitor.collision_time, reading.monitor.max_speed, affine_speed,
                                 self._radii, p.law(self.progress.mu_now), p.steps_per_collision,
                                 p.timestep_safety, p.max_timestep)

    def _max_squeeze_time(self, reading: Reading) -> float:
        if not self.params.adaptive_timestep:
            return math.inf
        affine = self.params.affine_speed()
        return max_squeeze_time(approach_speed(reading.monitor.max_speed, affine), affine, self._radii, self.params.kn)

    def _set_timestep(self, dt: float) -> None:
        if dt != self.progress.timestep:
            system.set_timestep(self.lmp, dt)
            self.progress.timestep = dt

    def _compress(self, strain: float, reading: Reading) -> tuple[Reading, int]:
        """Shrink the cell side by exp(-strain) at the strain rate, in stretches of at
        most check_interval steps, each at its own timestep."""
        p = self.params
        rate = p.side_strain_rate()
        remaining_time = strain / rate
        steps = 0
        while remaining_time > 0:
            dt = self._next_timestep(reading, p.affine_speed())
            self._set_timestep(dt)
            longest = min(remaining_time, self._max_squeeze_time(reading))
            n = max(1, min(p.check_interval, math.ceil(longest / dt - 1e-9)))
            stretch_time = min(n * dt, remaining_time)
            system.deform_and_run(self.lmp, math.exp(-rate * stretch_time), n)
            remaining_time -= stretch_time
            steps += n
            reading = self._read()
        self.progress.log_strain += strain
        self.progress.md_steps += steps
        return reading, steps

    def _at_rest_or_balanced(self, reading: Reading, tolerance: float) -> bool:
        if reading.pressure > self.params.jamming_pressure:
            return reading.residual < tolerance
        return reading.monitor.max_speed < self.params.rest_speed()

    def _relax(self, tolerance: float, max_time: float, fixed: bool,
               overshoot: float = math.inf) -> tuple[Reading, int, float]:
        """Relax at fixed cell for ``relaxation_time`` (fixed) or until at rest or balanced
        (at most ``max_time``); returns the reading, the MD steps and the time relaxed.
        Adaptive relaxations also end once the pressure is still
        above ``overshoot`` after ``overshoot_time`` (the stage overshot: no need to wait
        for a creeping frictional state to settle up there)."""
        p = self.params
        duration = p.relaxation_time if fixed else max_time
        elapsed, steps = 0.0, 0
        reading = self._read()
        while elapsed < duration * (1 - 1e-12):
            dt = self._next_timestep(reading, 0.0)
            self._set_timestep(dt)
            n = max(1, min(p.check_interval, math.ceil((duration - elapsed) / dt - 1e-9)))
            system.run(self.lmp, n)
            elapsed += n * dt
            steps += n
            reading = self._read()
            if fixed:
                continue
            if self._at_rest_or_balanced(reading, tolerance):
                break
            if elapsed >= p.overshoot_time and reading.pressure > overshoot:
                break
        self.progress.md_steps += steps
        return reading, steps, elapsed

    # ----- the trace ----------------------------------------------------------------
    def _record(self, kind: str, reading: Reading, steps: int, strain: float = 0.0) -> None:
        record = StageRecord(cycle=self.progress.cycle, kind=kind, strain=strain,
                             log_strain=self.progress.log_strain, packing_fraction=reading.packing_fraction,
                             pressure=reading.pressure, contacts=reading.monitor.contacts,
                             sliding=reading.monitor.sliding, max_speed=reading.monitor.max_speed,
                             mu=self.progress.mu_now, md_steps=steps, timestep=self.progress.timestep,
                             residual=reading.residual)
        self.progress.trace.append(asdict(record))
        if self.verbose:
            elapsed = self.progress.wall_seconds + time.perf_counter() - self._clock
            log(f"cycle {record.cycle:4d} {kind:8s} strain {strain:9.3g} phi {record.packing_fraction:.5f} "
                f"{time_guide(self.progress.log_strain, record.packing_fraction, elapsed)}"
                f"P {record.pressure:<10.5g} contacts {record.contacts:5.0f} sliding {record.sliding:4.0f} "
                f"residual {record.residual:9.3g} max speed {record.max_speed:9.3g} mu {record.mu:g} "
                f"dt {record.timestep:.3g} steps {steps:8d} total {self.progress.md_steps:10d} "
                f"wall {elapsed:8.1f} s", self.rank)

    # ----- the schedule -------------------------------------------------------------
    def _before_switch(self) -> bool:
        return self.params.protocol == "friction_switch" and not self.progress.switched

    def _upper_pressure(self) -> float:
        """The highest pressure a relaxed state may have and be kept: the top of the target
        window, or ``switch_pressure`` while a friction-switch run is frictionless."""
        p = self.params
        return p.switch_pressure if self._before_switch() else p.target_pressure * (1 + p.pressure_tolerance)

    def _aim_pressure(self) -> float:
        return 0.5 * self.params.switch_pressure if self._before_switch() else self.params.target_pressure

    def _next_strain(self) -> float:
        """Strain of the next compression stage (always > 0): the current cap, or less
        where the last two jammed states predict the aim closer (P^(2/3) linear in strain)."""
        progress, aim = self.progress, self._aim_pressure() ** (2 / 3)
        strain = progress.strain_cap
        if len(progress.jammed_points) >= 2:
            (e1, p1), (e2, p2) = progress.jammed_points[-2:]
            slope = (p2 ** (2 / 3) - p1 ** (2 / 3)) / (e2 - e1) if e2 > e1 else 0.0
            if slope > 0 and aim > p2 ** (2 / 3):
                strain = min(strain, (aim - p2 ** (2 / 3)) / slope)
        return strain

    def _smaller_cap(self, tried: float, overshoot_pressure: float) -> float:
        """The strain cap after a stage of strain ``tried`` overshot to ``overshoot_pressure``
        from the state now restored: regula falsi on P^(2/3) between the two (jamming
        assumed here when this state is unjammed, which undershoots), kept within
        [10 %, 50 %] of ``tried`` so that every overshoot at least halves the cap."""
        progress, aim = self.progress, self._aim_pressure() ** (2 / 3)
        below = progress.last_pressure ** (2 / 3) if progress.last_jammed else 0.0
        over = overshoot_pressure ** (2 / 3)
        fraction = (aim - below) / (over - below) if over > below else 0.5
        return tried * min(max(fraction, 0.1), 0.5)

    def _within_target(self, reading: Reading) -> bool:
        return abs(reading.pressure / self.params.target_pressure - 1.0) <= self.params.pressure_tolerance

    def _jammed(self, reading: Reading) -> bool:
        """A relaxed state with a pressure is jammed: a gas comes to rest at P = 0 (the
        residual only ends a relaxation; a fixed one may end before it is reached)."""
        return reading.pressure > self.params.jamming_pressure

    def _save_before_stage(self) -> None:
        progress = asdict(self.progress)
        progress.pop("trace")
        self.before_stage = (system.take_snapshot(self.lmp), progress)

    def _roll_back(self, reading: Reading, tried: float) -> Reading:
        """Undo the last stage (of strain ``tried``): restore the state before it and
        retry with a smaller strain cap; returns the reading of the restored state."""
        snapshot, saved = self.before_stage
        now = self.progress
        self.progress = Progress(**copy.deepcopy(saved), trace=now.trace)
        # the cost and the attempts stay counted (max_cycles bounds them)
        self.progress.md_steps, self.progress.wall_seconds, self.progress.cycle = now.md_steps, now.wall_seconds, now.cycle
        self.progress.strain_cap = self._smaller_cap(tried, reading.pressure)
        if self.progress.strain_cap < MIN_STAGE_STRAIN:
            raise ProtocolError(
                f"cycle {now.cycle}: every compression stage from P = {saved['last_pressure']:.6g} overshoots the "
                f"target window (the strain cap fell to {self.progress.strain_cap:.3g}). If this state lies in the "
                f"window, its final relaxation failed: the last 'final' line of the log gives the exact residuals "
                f"(a floor above final_force_tolerance needs a larger tolerance; a state that never settles, a "
                f"larger final_damping)")
        system.set_timestep(self.lmp, self.progress.timestep)  # the one that was safe there
        system.set_contact_law(self.lmp, self.params.law(self.progress.mu_now), self.params.checks())
        system.restore_snapshot(self.lmp, snapshot)
        system.refresh(self.lmp)
        restored = self._read()
        self._record("rollback", restored, 0, strain=0.0)
        self._stage_pending = True
        return restored

    def _cycle(self, fixed: bool) -> Reading:
        """One compression stage and its relaxation; kept, or rolled back if it overshoots."""
        p = self.params
        self.progress.cycle += 1
        self._save_before_stage()
        strain = self._next_strain()
        reading, steps = self._compress(strain, self._read())
        self._record("compress", reading, steps, strain)
        reading, steps, _ = self._relax(p.relaxed_force_tolerance, p.max_relaxation_time, fixed,
                                        overshoot=self._upper_pressure())
        self._record("relax", reading, steps)
        jammed = self._jammed(reading)
        if reading.pressure > self._upper_pressure():  # relaxed and jammed there, or creeping there
            return self._roll_back(reading, strain)
        self._accept(reading, jammed)
        return reading

    def _accept(self, reading: Reading, jammed: bool) -> None:
        self._stage_pending = False
        progress = self.progress
        progress.last_jammed, progress.last_pressure = jammed, reading.pressure
        if jammed:
            progress.jammed_points.append([progress.log_strain, reading.pressure])
            progress.max_relaxed_pressure = max(progress.max_relaxed_pressure, reading.pressure)
            if progress.jamming_packing_fraction is None:
                progress.jamming_packing_fraction = reading.packing_fraction
            if self._before_switch():
                self._switch_friction_on(reading)
        else:
            progress.jammed_points = []
        self._save_structure(reading)
        self._write_checkpoint()

    def _save_structure(self, reading: Reading) -> None:
        """Save the disk centres for each requested packing fraction
        (``structure_packing_fractions``) that this kept state is the first to reach."""
        pending = self.params.structure_packing_fractions[len(self.progress.structure):]
        reached = [target for target in pending if reading.packing_fraction >= target]
        if not reached:
            return
        positions, box = system.read_positions(self.lmp)
        for target in reached:
            self.progress.structure.append({
                "target_packing_fraction": target, "packing_fraction": reading.packing_fraction,
                "pressure": reading.pressure, "mu": self.progress.mu_now, "log_strain": self.progress.log_strain,
                "box": list(box), "positions": positions.ravel().tolist()})

    def _switch_friction_on(self, reading: Reading) -> None:
        """Friction restored at the first jammed frictionless state below the target: the
        bracket and the secant points of the frictionless branch no longer apply."""
        progress = self.progress
        progress.mu_now = self.params.mu
        progress.switched = True
        progress.switch_packing_fraction = reading.packing_fraction
        progress.jammed_points = progress.jammed_points[-1:]
        progress.strain_cap = self.params.stage_strain
        system.set_contact_law(self.lmp, self.params.law(progress.mu_now), self.params.checks())
        system.refresh(self.lmp)  # the collision time of the frictional law, for the next timestep
        self._record("switch", self._read(), 0)

    def _count_wall_time(self) -> None:
        """Add the wall time since the last count to the progress (it survives resumes)."""
        now = time.perf_counter()
        self.progress.wall_seconds += now - self._clock
        self._clock = now

    def _write_checkpoint(self) -> None:
        self._count_wall_time()
        if self.checkpoint is not None:
            self.checkpoint.write(self.lmp, asdict(self.progress), self.before_stage)

    def run(self) -> PackingResult:
        saved = self.checkpoint.load() if self.checkpoint is not None else None
        if saved is None:
            self._build()
        else:
            progress, self.before_stage = saved
            self._resume(progress)
        system.refresh(self.lmp)
        reading = self._read()
        self._save_structure(reading)  # fractions at or below the start
        fixed = self.params.relaxation == "fixed"
        # a checkpoint written between the rounds of a final relaxation goes on with it
        in_final = bool(self.progress.final_rounds)
        while True:
            # within the target window the final relaxation decides (a relaxed state there
            # may still creep; it has up to max_final_relaxation_time to settle, less if its
            # residual's decay shows it cannot: final_relaxation_is_hopeless)
            while not in_final and (self._before_switch() or self._stage_pending or not self._within_target(reading)):
                reading = self._next_cycle(reading, fixed)
            in_final = False
            result = self._finish()
            if result is not None:
                return result
            reading = self._after_unsettled_final(fixed)

    def _next_cycle(self, reading: Reading, fixed: bool) -> Reading:
        if self.progress.cycle >= self.params.max_cycles:
            raise ProtocolError(f"no packing at P = {self.params.target_pressure} after {self.progress.cycle} "
                                f"cycles (last P = {reading.pressure:.4g}); raise max_cycles or the strain rate")
        return self._cycle(fixed)

    def _after_unsettled_final(self, fixed: bool) -> Reading:
        """The final relaxation left the target window or did not settle (a creeping
        frictional packing): undo the last stage from above, else compress on from below."""
        reading = self._read()
        if self.verbose:
            log(f"cycle {self.progress.cycle}: the final relaxation {self._final_failure}; back to compression "
                "cycles", self.rank)
        self.progress.last_jammed = False
        if reading.pressure > self._upper_pressure():
            if self.before_stage is None:  # only before any stage was kept: cannot happen above the window
                raise ProtocolError("the final relaxation rose above the target window with no stage to undo")
            reading = self._roll_back(reading, self._last_strain())
        # compress on (with the smaller cap after a rollback): the state now is not
        # offered to the final relaxation again without a stage in between
        return self._next_cycle(reading, fixed)

    def _last_strain(self) -> float:
        return next(row["strain"] for row in reversed(self.progress.trace) if row["kind"] == "compress")

    def _finish(self) -> PackingResult | None:
        """Relax to mechanical equilibrium, zero velocities and spins, and verify the
        exact residuals; relax further (within max_final_relaxation_time) if needed.
        None if the state does not settle within that budget, if its residual decays too
        slowly to settle within it (final_relaxation_is_hopeless), or if it leaves the
        target pressure window.  With ``final_state: as_relaxed`` the relaxed state in the
        window is the packing, as it is."""
        p = self.params
        if p.final_state == "as_relaxed":
            return self._take_as_relaxed()
        # the balance it seeks is resolved to the coordinates' roundoff: centred, they
        # stay below L/2 (lammps_system.center_cell)
        system.center_cell(self.lmp)
        # the final relaxation only seeks the equilibrium next to this state: stronger
        # damping there ends the self-sustained oscillations that global_damping leaves
        # in some frictional states (config/engine.yaml, final_damping)
        self._set_damping(p.final_damping, p.spin_damping(p.final_damping))
        self._static_residual = True
        try:
            result = self._relax_to_equilibrium()
        finally:
            self._static_residual = False
        # back to the compression's damping (not on an error: LAMMPS commands after a
        # failed run could mask the error that explains it)
        self._set_damping(p.global_damping, p.compression_spin_damping())
        return result

    def _take_as_relaxed(self) -> PackingResult:
        """The first relaxed state in the target window, taken as it is (the paper's
        schedule read literally: no final relaxation); the trace ends with its relaxation."""
        self._count_wall_time()
        p = self.params
        state = measure_packing_as_relaxed(self.lmp, p.law(self.progress.mu_now), p.global_damping,
                                           p.compression_spin_damping())
        return packing_result(state, self.progress, system.lammps_version(self.lmp), system.input_deck(self.lmp))

    def _relax_to_equilibrium(self) -> PackingResult | None:
        """Rounds of relaxation, each ended by the exact check, until it passes (the packing)
        or cannot (None, ``_final_failure`` says why); a resumed run goes on from the rounds
        its checkpoint recorded."""
        p = self.params
        tolerance = p.final_force_tolerance
        # the monitor's residual estimates the mean contact force from the virial; aim
        # below the tolerance so that the exact check passes at the first try
        monitor_target = self.progress.final_monitor_target or 0.3 * tolerance
        # (time spent, exact residual) after each unsettled round
        rounds: list[tuple[float, float]] = [(float(t), float(r)) for t, r in self.progress.final_rounds]
        try:
            return self._final_rounds(rounds, monitor_target)
        finally:
            # settled or given up: the next checkpoint is of a compression cycle
            self.progress.final_rounds, self.progress.final_monitor_target = [], 0.0

    def _final_rounds(self, rounds: list[tuple[float, float]], monitor_target: float) -> PackingResult | None:
        p = self.params
        tolerance = p.final_force_tolerance
        spent = rounds[-1][0] if rounds else 0.0  # the time relaxed before the next round
        while True:
            # rounds of at most max_relaxation_time, each ended by the exact check (which
            # also stops every grain): a monitor that cannot reach its target (a residual
            # floor) then costs one round, not the whole budget
            budget = min(p.max_relaxation_time, p.max_final_relaxation_time - spent)
            reading, steps, elapsed = self._relax(monitor_target, budget, fixed=False)
            spent += elapsed
            monitor_settled = self._at_rest_or_balanced(reading, monitor_target)
            self._record("final", reading, steps)
            if not self._within_target(reading):
                self._final_failure = (f"left the target window (P = {reading.pressure:.4g}, window "
                                       f"{p.target_pressure:g} +- {100 * p.pressure_tolerance:g} %)")
                return None
            self._count_wall_time()
            static = measure_static_packing(self.lmp, self.params.law(self.progress.mu_now))
            exact = max(static.max_force_residual, static.max_torque_residual)
            if exact <= tolerance:
                return packing_result(static, self.progress, system.lammps_version(self.lmp),
                                      system.input_deck(self.lmp))
            if spent >= p.max_final_relaxation_time * (1 - 1e-12):
                self._final_failure = (f"did not reach final_force_tolerance = {tolerance:g} within "
                                       f"max_final_relaxation_time = {p.max_final_relaxation_time:g} (exact residuals: "
                                       f"force {static.max_force_residual:.3g}, torque {static.max_torque_residual:.3g}; "
                                       f"P = {reading.pressure:.4g})")
                return None
            # judged on the exact check's residual, the one that decides
            rounds.append((spent, exact))
            if final_relaxation_is_hopeless(rounds, tolerance, p.max_final_relaxation_time - spent):
                self._final_failure = (f"gave up after {spent:.4g} of max_final_relaxation_time = "
                                       f"{p.max_final_relaxation_time:g}: its exact residual ("
                                       + ", ".join(f"{r:.3g}" for _, r in rounds[-DECAY_INTERVALS - 1:])
                                       + f" at the ends of its last rounds; now force {static.max_force_residual:.3g}, "
                                       f"torque {static.max_torque_residual:.3g}) decays too slowly to reach "
                                       f"final_force_tolerance = {tolerance:g} within {GIVE_UP_MARGIN:g} times the time "
                                       f"left (P = {reading.pressure:.4g})")
                return None
            if monitor_settled:  # the monitor met its target but the exact residual did not
                monitor_target *= 0.3
            # the state is at rest (the exact check stopped it): a resume starts the next round here
            self.progress.final_rounds = [list(row) for row in rounds]
            self.progress.final_monitor_target = monitor_target
            self._write_checkpoint()
