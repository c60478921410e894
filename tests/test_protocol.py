"""End-to-end packings from the jamming protocol, on small systems."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from engine.contact_law import find_overlapping_pairs
from engine.packing_io import read_packing
from engine.simulate import make_packing, parameters_from_args
from engine_helpers import contact_force_components

FAST = Path(__file__).with_name("fast_engine.yaml")
N = 64

REQUIRED_VARIABLES = {
    "position": ("particle", "xy"), "radius": ("particle",), "velocity": ("particle", "xy"),
    "angular_velocity": ("particle",), "net_force": ("particle", "xy"), "net_torque": ("particle",),
    "contact_i": ("contact",), "contact_j": ("contact",), "branch": ("contact", "xy"),
    "force": ("contact", "xy"), "overlap": ("contact",), "tangential_displacement": ("contact",),
}
REQUIRED_ATTRIBUTES = [
    "box_length_x", "box_length_y", "mu", "model", "protocol", "seed", "kn", "kt", "gamma_n", "gamma_t",
    "timestep", "target_pressure", "pressure", "packing_fraction", "max_force_residual",
    "max_torque_residual", "lammps_version", "software_version",
]


def packing(tmp_path_factory, name: str, *settings: str, seed: int = 2):
    params = parameters_from_args(FAST, list(settings))
    out = tmp_path_factory.mktemp(name) / "packing.nc"
    make_packing(params, N, seed, out, checkpoint_dir=out.parent / "ckpt", verbose=False)
    assert not (out.parent / "ckpt").exists()  # checkpoint removed once the file is complete
    return params, read_packing(out)


@pytest.fixture(scope="module", params=[("A", "1.0", "standard"), ("B", "1.0", "standard"),
                                        ("A", "0.0", "standard"), ("A", "1.0", "friction_switch")],
                ids=["modelA", "modelB", "frictionless", "switch"])
def made(request, tmp_path_factory):
    model, mu, protocol = request.param
    return packing(tmp_path_factory, f"{model}{mu}{protocol}", f"model={model}", f"mu={mu}", f"protocol={protocol}")


def test_file_has_the_documented_layout(made):
    _, ds = made
    for name, dims in REQUIRED_VARIABLES.items():
        assert ds[name].dims == dims, name
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
    assert list(ds["xy"].values) == ["x", "y"]
    for name in REQUIRED_ATTRIBUTES:
        assert name in ds.attrs, name
    assert ds.sizes["particle"] == N


def test_final_state_is_in_mechanical_equilibrium(made):
    params, ds = made
    assert ds.attrs["max_force_residual"] <= params.final_force_tolerance
    assert ds.attrs["max_torque_residual"] <= params.final_force_tolerance
    assert np.all(ds["velocity"].values == 0) and np.all(ds["angular_velocity"].values == 0)
    mean_force = np.mean(np.linalg.norm(ds["force"].values, axis=1))
    assert np.max(np.linalg.norm(ds["net_force"].values, axis=1)) <= params.final_force_tolerance * mean_force


def test_pressure_is_the_virial_and_at_target(made):
    params, ds = made
    area = ds.attrs["box_length_x"] * ds.attrs["box_length_y"]
    virial = np.sum(ds["force"].values * ds["branch"].values) / (2 * area)
    assert virial == pytest.approx(ds.attrs["pressure"], rel=1e-12)
    assert abs(virial / params.target_pressure - 1) <= params.pressure_tolerance
    phi = np.pi * np.sum(ds["radius"].values ** 2) / area
    assert phi == pytest.approx(ds.attrs["packing_fraction"], rel=1e-12)
    assert 0.7 < phi < 0.9


def test_contacts_are_consistent_with_positions_and_net_forces(made):
    _, ds = made
    box = (ds.attrs["box_length_x"], ds.attrs["box_length_y"])
    pos, radius = ds["position"].values, ds["radius"].values
    assert np.all((pos >= 0) & (pos < np.array(box)))
    i, j = ds["contact_i"].values, ds["contact_j"].values
    assert np.all(i < j)
    pairs = find_overlapping_pairs(pos, radius, box)
    assert np.array_equal(pairs, np.stack([i, j], axis=1))
    d = pos[i] - pos[j]
    d -= np.array(box) * np.round(d / np.array(box))
    assert np.allclose(ds["branch"].values, d, rtol=0, atol=1e-12)
    overlap = radius[i] + radius[j] - np.linalg.norm(d, axis=1)
    assert np.allclose(ds["overlap"].values, overlap, rtol=0, atol=1e-12)
    assert np.all(overlap > 0)
    # the contact list sums to LAMMPS's own net forces (both are residuals ~ 1e-9 of F)
    force = ds["force"].values
    net = np.zeros((N, 2))
    np.add.at(net, i, force)
    np.add.at(net, j, -force)
    scale = np.mean(np.linalg.norm(force, axis=1))
    assert np.max(np.abs(net - ds["net_force"].values)) < 1e-10 * scale


def test_coulomb_limit_holds_on_every_contact(made):
    params, ds = made
    fn, ft = contact_force_components(ds)
    assert np.all(fn > 0)
    mu = ds.attrs["mu"]
    roundoff = 1e-13 * np.linalg.norm(ds["force"].values, axis=1)  # projection of the stored vector
    assert np.all(np.abs(ft) <= mu * fn + roundoff)
    if mu == 0:
        assert np.all(np.abs(ft) <= roundoff) and np.all(ds["tangential_displacement"].values == 0)
    else:
        assert np.any(np.abs(ft) > 1e-3 * fn)  # friction is really there


def test_same_seed_gives_the_same_packing_bitwise(tmp_path_factory, made):
    """Determinism: rerunning a condition with its seed reproduces the packing bit for bit."""
    params, ds = made
    _, again = packing(tmp_path_factory, "again", f"model={ds.attrs['model']}", f"mu={ds.attrs['mu']}",
                       f"protocol={ds.attrs['protocol']}")
    for name in ("position", "force", "tangential_displacement"):
        assert np.array_equal(ds[name].values, again[name].values), name
