"""The structure factor and contact numbers of analysis.structure, against analytic cases
and brute force."""

from __future__ import annotations

import numpy as np
import pytest

from analysis.structure import contact_numbers, shell_structure_factor, square_side


def test_a_square_lattice_has_no_density_fluctuations_below_its_bragg_peak():
    """n x n points on a square lattice of the cell: rho(k) = 0 for every k = 2 pi m / L
    with 0 < |m_x|, |m_y| < n, so S vanishes on the shells below n (to rounding)."""
    side, length = 12, 30.0
    grid = (np.arange(side) + 0.25) * length / side
    x, y = np.meshgrid(grid, grid)
    positions = np.column_stack([x.ravel(), y.ravel()])
    s = shell_structure_factor(positions, length, n_shell=side - 2)
    assert np.max(s) < 1e-20


def test_an_ideal_gas_has_s_one_on_average():
    """E S(k) = 1 at k != 0 for independent uniform points."""
    rng = np.random.default_rng(3)
    length, n = 40.0, 1500
    s = np.mean([shell_structure_factor(rng.uniform(0, length, (n, 2)), length, n_shell=10) for _ in range(30)],
                axis=0)
    # each shell averages >= 4 wavevectors x 30 realisations of an exponential variable
    assert np.mean(s) == pytest.approx(1.0, abs=0.04)
    assert np.all(np.abs(s - 1.0) < 0.35)


def test_structure_factor_matches_the_direct_sum_per_wavevector():
    rng = np.random.default_rng(5)
    length, n = 10.0, 50
    positions = rng.uniform(0, length, (n, 2))
    weights = rng.normal(size=n)
    s = shell_structure_factor(positions, length, n_shell=2, weights=weights)
    # shell round(|n|) = 1: |n| = 1 and sqrt 2; = 2: |n| = 2 and sqrt 5 (sqrt 8 rounds to 3)
    signs = [(1, 1), (1, -1), (-1, 1), (-1, -1)]
    shells = {1: [(1, 0), (-1, 0), (0, 1), (0, -1)] + signs,
              2: [(2, 0), (-2, 0), (0, 2), (0, -2)] + [(2 * a, b) for a, b in signs] + [(a, 2 * b) for a, b in signs]}
    for shell, vectors in shells.items():
        values = []
        for mx, my in vectors:
            k = 2 * np.pi * np.array([mx, my]) / length
            rho = sum(w * np.exp(-1j * k @ r) for w, r in zip(weights, positions, strict=True))
            values.append(abs(rho) ** 2 / n)
        assert s[shell - 1] == pytest.approx(np.mean(values), rel=1e-12)


def test_contact_numbers_match_brute_force_with_minimum_image():
    rng = np.random.default_rng(7)
    length, n = 8.0, 90
    positions = rng.uniform(0, length, (n, 2))
    radii = rng.choice([0.35, 0.49], n)
    expected = np.zeros(n, dtype=int)
    for i in range(n):
        for j in range(n):
            if i != j:
                d = positions[i] - positions[j]
                d -= length * np.rint(d / length)
                expected[i] += np.hypot(*d) < radii[i] + radii[j]
    z = contact_numbers(positions, radii, length)
    assert np.array_equal(z, expected) and z.sum() > 0
    across = np.array([[0.1, 4.0], [7.8, 4.0], [4.0, 4.0]])  # the first two touch through the boundary
    assert list(contact_numbers(across, np.array([0.35, 0.35, 0.35]), length)) == [1, 1, 0]
    near = np.array([[1.0, 1.0], [1.75, 1.0]])  # gap 0.05 = 0.071 (R_i + R_j)
    assert list(contact_numbers(near, np.array([0.35, 0.35]), length, gap=0.05)) == [0, 0]
    assert list(contact_numbers(near, np.array([0.35, 0.35]), length, gap=0.1)) == [1, 1]


def test_a_cell_that_is_not_square_is_refused():
    with pytest.raises(ValueError, match="not square"):
        square_side((10.0, 10.5), "packing.nc")


def synthetic_packing(seed: int, saved: list[tuple[float, float]], n: int = 40, side: float = 9.0):
    """A packing dataset with the layout analysis.structure reads: random centres for the
    final state and for each saved (target, pressure) state."""
    import xarray as xr

    from engine.state import StructureSnapshot
    from formats.packing import structure_variables

    rng = np.random.default_rng(seed)
    radii = rng.choice([0.35, 0.49], n)
    area = np.pi * np.sum(radii**2)
    states = []
    for target, pressure in saved:
        length = np.sqrt(area / target)
        states.append(StructureSnapshot(target, target, pressure, 0.0, 0.1, (length, length),
                                        rng.uniform(0, length, (n, 2))))
    data = {"position": (("particle", "xy"), rng.uniform(0, side, (n, 2))), "radius": (("particle",), radii)}
    data |= structure_variables(states)
    attrs = {"box_length_x": side, "box_length_y": side, "packing_fraction": area / side**2, "pressure": 10.0,
             "seed": seed, "mu": 1.0, "model": "A", "protocol": "standard", "n_particles": n,
             "engine_jamming_pressure": 1e-3}
    return xr.Dataset(data, attrs=attrs)


def test_a_state_some_packings_never_reached_is_nan_and_not_called_dilute():
    """Seed 2 jammed before 0.76 (no row): its entries are NaN, and the last state every
    packing reached unjammed is 0.70; a state reached jammed (P > jamming_pressure) by
    one packing is not dilute either."""
    from analysis.structure import JAMMED, last_dilute_state, structure_dataset

    first = synthetic_packing(1, [(0.60, 0.0), (0.70, 0.0), (0.76, 0.0)])
    second = synthetic_packing(2, [(0.60, 0.0), (0.70, 0.0)])
    ds = structure_dataset([("a.nc", first), ("b.nc", second)], n_shell=3, gap=0.1)
    assert list(ds["state"].values) == ["phi>=0.6", "phi>=0.7", "phi>=0.76", JAMMED]
    assert np.all(np.isnan(ds["S_density"].values[1, 2])) and np.all(np.isfinite(ds["S_density"].values[0, 2]))
    assert last_dilute_state(ds) == 1
    jammed_early = synthetic_packing(3, [(0.60, 0.0), (0.70, 0.5)])
    ds = structure_dataset([("a.nc", first), ("c.nc", jammed_early)], n_shell=3, gap=0.1)
    assert last_dilute_state(ds) == 0


def test_the_structure_row_pairs_seeds_at_the_same_packing_fraction(tmp_path):
    from analysis.structure import structure_dataset
    from analysis.summary import structure_verdict

    saved = [(0.60, 0.0), (0.70, 0.0)]
    a = structure_dataset([(f"a{s}", synthetic_packing(s, saved)) for s in range(1, 8)], n_shell=3, gap=0.1)
    b = structure_dataset([(f"b{s}", synthetic_packing(s + 100, saved)) for s in range(1, 8)], n_shell=3, gap=0.1)
    b = b.assign_coords(seed=a["seed"].values)  # the same seeds, other configurations
    a.to_netcdf(tmp_path / "a.nc")
    b.to_netcdf(tmp_path / "b.nc")
    verdict = structure_verdict(tmp_path / "a.nc", tmp_path / "b.nc", (1, 3), 0.95, 200)
    assert "7 seed pairs" in verdict.statistic and "φ = 0.700" in verdict.claim
    b["packing_fraction"][0, 1] = 0.71  # one pair compressed differently: left out
    b.to_netcdf(tmp_path / "b2.nc")
    assert "6 seed pairs" in structure_verdict(tmp_path / "a.nc", tmp_path / "b2.nc", (1, 3), 0.95, 200).statistic


def test_the_structure_cli_refuses_bad_arguments_naming_them(tmp_path, capsys):
    from analysis.structure import main

    with pytest.raises(SystemExit) as stop:
        main([str(tmp_path / "a.nc"), "--out", str(tmp_path / "s.nc"), "--n-shell", "0", "--gap", "-0.1"])
    err = capsys.readouterr().err
    assert stop.value.code == 2 and "--n-shell 0: must be at least 1" in err and "--gap -0.1: must be >= 0" in err
    assert f"packing {tmp_path / 'a.nc'}: no such file" in err and not list(tmp_path.iterdir())
