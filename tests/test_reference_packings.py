"""Every packing committed under results/reference/ is a valid packing of the paper's
protocol: force and torque balance within the engine's final tolerance
(1e-8), the Coulomb bound on every contact, compression only, a final relaxation
(analysis.packing_checks).  One test per committed file; none while none is committed.
And the packings of the largest N (the claims' ensembles) come from one engine, the
current one: their rollback rows record the restored state (the N = 1024 set was made
by an engine that did not; docs/reference-study.md)."""

from __future__ import annotations

from pathlib import Path

import pytest

from analysis.packing_checks import packing_problems, stale_rollback_rows
from formats.packing import read_packing

ROOT = Path(__file__).resolve().parents[1]
CURRENT_ENGINE_SIZES = ("N2048",)  # sizes made entirely after the monitor fix
COMMITTED = sorted((ROOT / "results" / "reference" / "packings").glob("*/N*/seed*.nc"))


@pytest.mark.parametrize("path", COMMITTED, ids=[str(p.relative_to(ROOT / "results" / "reference")) for p in COMMITTED])
def test_a_committed_reference_packing_is_valid(path):
    ds = read_packing(path)
    assert packing_problems(ds) == []
    assert float(ds.attrs["engine_final_force_tolerance"]) <= 1e-8
    if path.parent.name in CURRENT_ENGINE_SIZES:
        assert stale_rollback_rows(ds) == [], "made before the monitor fix: remake it"
