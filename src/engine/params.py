"""Engine parameters: defaults from ``config/engine.yaml``, overrides, validation.

Every constant lives in that file with its units and the reason for its value; this
module only reads, checks and types them.  Bad values raise :class:`ConfigError` naming
the key.  The schedule is physical (rates per unit time, durations in time units), so
that it means the same at any timestep, fixed or adaptive.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from .contact_law import LawParameters
from .state import StabilityChecks

# config/engine.yaml, reached through the package (src/engine/engine.yaml links to it, and
# a built wheel carries a copy), so that a non-editable install finds its defaults
DEFAULTS_FILE = Path(__file__).with_name("engine.yaml")


# engine parameters added after packings and checkpoints existed, with the value that does
# what the engine did before them: at that value they are left out of a run's fingerprint
# (engine.checkpoint), of the settings the workflow records for a packing (rules/common.smk)
# and of the comparison of settings with a packing file's (formats.packing), so that what
# was made before them stands
NEUTRAL_LATER_PARAMETERS = {"spin_drag": True, "final_state": "balanced"}


def without_neutral_later(values: dict[str, Any]) -> dict[str, Any]:
    """``values`` without the later parameters that stand at their neutral value."""
    return {key: value for key, value in values.items()
            if key not in NEUTRAL_LATER_PARAMETERS or NEUTRAL_LATER_PARAMETERS[key] != value}


# engine parameters that bound a run's cost and change no packing that completes under
# them: a condition that sets them tests no choice of the protocol (rules/common.smk).
# They are engine parameters all the same: a change of one reruns the packings it covers
COST_BOUNDS = frozenset({"max_cycles"})


class ConfigError(ValueError):
    """An engine parameter is missing, of the wrong type or out of range."""


@dataclass(frozen=True)
class EngineParameters:
    """All engine parameters (see ``config/engine.yaml`` for units and reasons)."""

    radius_small: float
    radius_large: float
    kn: float
    kt: float
    gamma_n: float
    gamma_t: float
    mu: float
    model: str
    coulomb_cap: str
    rolling: str
    timestep: float
    adaptive_timestep: bool
    max_timestep: float
    timestep_safety: float
    steps_per_collision: float
    max_overlap: float
    check_every: int
    global_damping: float
    spin_drag: bool
    initial_packing_fraction: float
    target_pressure: float
    pressure_tolerance: float
    strain_rate: float
    rate_measure: str
    stage_strain: float
    relaxation: str
    relaxation_time: float
    check_interval: int
    max_relaxation_time: float
    overshoot_time: float
    rest_speed_fraction: float
    relaxed_force_tolerance: float
    final_force_tolerance: float
    max_final_relaxation_time: float
    final_state: str
    final_damping: float
    jamming_pressure: float
    max_cycles: int
    protocol: str
    switch_pressure: float
    structure_packing_fractions: tuple[float, ...]

    def law(self, mu: float | None = None) -> LawParameters:
        """Contact-law constants, optionally with another friction coefficient."""
        return LawParameters(kn=self.kn, kt=self.kt, gamma_n=self.gamma_n, gamma_t=self.gamma_t,
                             mu=self.mu if mu is None else mu, model=self.model, cap=self.coulomb_cap,
                             rolling=self.rolling)

    def checks(self) -> StabilityChecks:
        return StabilityChecks(self.steps_per_collision, self.max_overlap, self.check_every)

    def side_strain_rate(self) -> float:
        """Compression rate as the log strain of a box side per unit time [1/time]."""
        return self.strain_rate if self.rate_measure == "length" else 0.5 * self.strain_rate

    def affine_speed(self) -> float:
        """Approach speed the compression imposes on two touching large disks [length/time]."""
        return self.side_strain_rate() * 2.0 * self.radius_large

    def rest_speed(self) -> float:
        """Grain speed below which a dilute relaxation counts as at rest [length/time]:
        ``rest_speed_fraction`` of the compression's affine speed across a mean diameter."""
        return self.rest_speed_fraction * self.side_strain_rate() * (self.radius_small + self.radius_large)

    def spin_damping(self, damping: float) -> float:
        """Drag coefficient on spins [mass length^2/time] that goes with the drag ``damping``
        [mass/time] on velocities: gamma <R^2>/2 (moment of inertia over mass, the two
        radii weighted alike), so that velocities and spins decay alike."""
        return damping * 0.25 * (self.radius_small**2 + self.radius_large**2)

    def compression_spin_damping(self) -> float:
        """The drag on spins [mass length^2/time] during the compression and its relaxations:
        the one that goes with ``global_damping``, or 0 without ``spin_drag`` (a drag on
        velocities alone).  The final relaxation drags spins regardless."""
        return self.spin_damping(self.global_damping) if self.spin_drag else 0.0

    def as_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


_CHOICES = {
    "model": ("A", "B"),
    "coulomb_cap": ("elastic", "total"),
    "rolling": ("paper", "radius_weighted"),
    "rate_measure": ("length", "area"),
    "relaxation": ("fixed", "adaptive"),
    "protocol": ("standard", "friction_switch"),
    "final_state": ("balanced", "as_relaxed"),
}
_NON_NEGATIVE = {"mu", "gamma_n", "gamma_t", "global_damping", "jamming_pressure"}
_FRACTIONS = {"initial_packing_fraction", "pressure_tolerance", "stage_strain", "timestep_safety"}
# keys of earlier versions, counted in MD steps: what replaced them
RENAMED = {
    "compression_rate": "strain_rate [1/time] (= the old rate per MD step / timestep)",
    "compression_steps": "stage_strain (= the old compression_steps x rate per step)",
    "relaxation_steps": "relaxation_time [time] (= the old steps x timestep)",
    "max_relaxation_steps": "max_relaxation_time [time] (= the old steps x timestep)",
    "max_final_relaxation_steps": "max_final_relaxation_time [time] (= the old steps x timestep)",
    "rest_speed": "rest_speed_fraction (of the compression's affine speed across a mean diameter)",
}


def load_defaults(path: Path = DEFAULTS_FILE) -> dict[str, Any]:
    with open(path) as handle:
        return yaml.safe_load(handle)


def _check_fractions(name: str, value: Any) -> tuple[float, ...]:
    """A list of packing fractions in (0, 1), strictly increasing (may be empty)."""
    if not isinstance(value, (list, tuple)):
        raise ConfigError(f"engine.{name} = {value!r}: expected a list of packing fractions")
    numbers = []
    for item in value:
        if isinstance(item, bool) or not isinstance(item, (int, float)) or not 0 < item < 1:
            raise ConfigError(f"engine.{name} = {value!r}: every entry must be a number in (0, 1)")
        numbers.append(float(item))
    if any(b <= a for a, b in zip(numbers, numbers[1:], strict=False)):
        raise ConfigError(f"engine.{name} = {value!r}: must be strictly increasing")
    return tuple(numbers)


def _check(name: str, value: Any, field: dataclasses.Field) -> Any:
    if name == "structure_packing_fractions":
        return _check_fractions(name, value)
    if name in _CHOICES:
        if value not in _CHOICES[name]:
            raise ConfigError(f"engine.{name} = {value!r}: expected one of {', '.join(_CHOICES[name])}")
        return value
    if field.type in (bool, "bool"):
        if not isinstance(value, bool):
            raise ConfigError(f"engine.{name} = {value!r}: expected true or false")
        return value
    kind = int if field.type in (int, "int") else float
    if isinstance(value, str):  # YAML 1.1 reads 1e-6 (no dot) as a string
        try:
            value = float(value)
        except ValueError:
            pass
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"engine.{name} = {value!r}: expected a number")
    if kind is int and float(value) != int(value):
        raise ConfigError(f"engine.{name} = {value!r}: expected an integer")
    value = kind(value)
    if value != value:  # NaN
        raise ConfigError(f"engine.{name} is NaN")
    if name in _NON_NEGATIVE:
        if value < 0:
            raise ConfigError(f"engine.{name} = {value!r}: must be >= 0")
    elif value <= 0:
        raise ConfigError(f"engine.{name} = {value!r}: must be > 0")
    if name in _FRACTIONS and value >= 1:
        raise ConfigError(f"engine.{name} = {value!r}: must be < 1")
    return value


def check_overrides(overrides: dict[str, Any]) -> None:
    """Refuse unknown or renamed keys, naming them."""
    fields = {f.name for f in dataclasses.fields(EngineParameters)}
    for key in overrides:
        if key in RENAMED:
            raise ConfigError(f"engine.{key} is no longer a parameter: use {RENAMED[key]}")
        if key not in fields:
            raise ConfigError(f"engine.{key}: unknown engine parameter")


def engine_parameters(overrides: dict[str, Any] | None = None, defaults_file: Path = DEFAULTS_FILE) -> EngineParameters:
    """Defaults from ``defaults_file`` updated by ``overrides``, validated."""
    values = load_defaults(defaults_file)
    overrides = overrides or {}
    check_overrides(overrides)
    values.update(overrides)
    fields = {f.name: f for f in dataclasses.fields(EngineParameters)}
    missing = sorted(set(fields) - set(values))
    if missing:
        raise ConfigError(f"engine parameters missing: {', '.join(missing)}")
    unknown = sorted(set(values) - set(fields))
    if unknown:
        raise ConfigError(f"{defaults_file}: unknown engine parameters {', '.join(unknown)}")
    checked = {name: _check(name, values[name], field) for name, field in fields.items()}
    if checked["radius_large"] < checked["radius_small"]:
        raise ConfigError("engine.radius_large must be >= engine.radius_small")
    if checked["adaptive_timestep"] and checked["max_timestep"] < checked["timestep"]:
        raise ConfigError(f"engine.max_timestep = {checked['max_timestep']!r} must be >= engine.timestep = "
                          f"{checked['timestep']!r}")
    lowest = checked["target_pressure"] * (1 - checked["pressure_tolerance"])
    if checked["protocol"] == "friction_switch" and not checked["jamming_pressure"] < checked["switch_pressure"] < lowest:
        raise ConfigError(f"engine.switch_pressure = {checked['switch_pressure']!r} must lie between jamming_pressure "
                          f"({checked['jamming_pressure']!r}) and the bottom of the target window ({lowest!r})")
    return EngineParameters(**checked)
