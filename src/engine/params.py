"""Engine parameters: defaults from ``config/engine.yaml``, overrides, validation.

Every constant lives in that file with its units and the reason for its value; this
module only reads, checks and types them.  Bad values raise :class:`ConfigError` naming
the key.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from .contact_law import LawParameters
from .lammps_system import StabilityChecks

DEFAULTS_FILE = Path(__file__).resolve().parents[2] / "config" / "engine.yaml"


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
    timestep: float
    steps_per_collision: float
    max_overlap: float
    check_every: int
    global_damping: float
    initial_packing_fraction: float
    target_pressure: float
    pressure_tolerance: float
    compression_rate: float
    rate_measure: str
    compression_steps: int
    relaxation_steps: int
    relaxation: str
    check_interval: int
    max_relaxation_steps: int
    rest_speed: float
    relaxed_force_tolerance: float
    final_force_tolerance: float
    max_final_relaxation_steps: int
    jamming_pressure: float
    max_cycles: int
    protocol: str

    def law(self, mu: float | None = None) -> LawParameters:
        """Contact-law constants, optionally with another friction coefficient."""
        return LawParameters(kn=self.kn, kt=self.kt, gamma_n=self.gamma_n, gamma_t=self.gamma_t,
                             mu=self.mu if mu is None else mu, model=self.model, cap=self.coulomb_cap)

    def checks(self) -> StabilityChecks:
        return StabilityChecks(self.steps_per_collision, self.max_overlap, self.check_every)

    def length_strain_per_step(self) -> float:
        """Compression rate as the fractional change of a box side per MD step."""
        if self.rate_measure == "length":
            return self.compression_rate
        return 1.0 - (1.0 - self.compression_rate) ** 0.5  # area shrinks by compression_rate

    def as_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


_CHOICES = {
    "model": ("A", "B"),
    "coulomb_cap": ("elastic", "total"),
    "rate_measure": ("length", "area"),
    "relaxation": ("fixed", "adaptive"),
    "protocol": ("standard", "friction_switch"),
}
_NON_NEGATIVE = {"mu", "gamma_n", "gamma_t", "global_damping", "jamming_pressure"}
_FRACTIONS = {"initial_packing_fraction", "pressure_tolerance", "compression_rate"}


def load_defaults(path: Path = DEFAULTS_FILE) -> dict[str, Any]:
    with open(path) as handle:
        return yaml.safe_load(handle)


def _check(name: str, value: Any, field: dataclasses.Field) -> Any:
    if name in _CHOICES:
        if value not in _CHOICES[name]:
            raise ConfigError(f"engine.{name} = {value!r}: expected one of {', '.join(_CHOICES[name])}")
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


def engine_parameters(overrides: dict[str, Any] | None = None, defaults_file: Path = DEFAULTS_FILE) -> EngineParameters:
    """Defaults from ``defaults_file`` updated by ``overrides``, validated."""
    values = load_defaults(defaults_file)
    fields = {f.name: f for f in dataclasses.fields(EngineParameters)}
    for key, value in (overrides or {}).items():
        if key not in fields:
            raise ConfigError(f"engine.{key}: unknown engine parameter")
        values[key] = value
    missing = sorted(set(fields) - set(values))
    if missing:
        raise ConfigError(f"engine parameters missing: {', '.join(missing)}")
    checked = {name: _check(name, values[name], field) for name, field in fields.items()}
    if checked["radius_large"] < checked["radius_small"]:
        raise ConfigError("engine.radius_large must be >= engine.radius_small")
    return EngineParameters(**checked)
