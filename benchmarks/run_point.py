"""One run of a benchmark sweep: a packing with given engine settings, its cost, and what
the study would report from it.

Makes the packing (in-process, so that the cost measured is the packing's alone), then
its Hardy spectrum, and writes a JSON record:

* ``status``: "ok", or "failed" with ``error`` (the engine's message: a refused timestep,
  a blown-up run, a protocol that did not converge); a failed run is a result, not an error;
* cost: ``wall_seconds``, ``cpu_seconds``, ``peak_rss_mb`` (of this process), ``md_steps``, ``cycles``;
* final state: ``packing_fraction``, ``pressure``, ``coordination`` z = 2 N_c / N,
  ``max_force_residual``, ``max_torque_residual``;
* from the spectrum (kept beside the record as ``spectrum``): the balance residuals of
  Eqs. (div) and (mech) (:mod:`analysis.balance`).

The packing's progress lines go to standard output (the rule's log), and it checkpoints to
``.{record}.checkpoint/`` beside the record: a run stopped in flight resumes there when
the point is run again (``resumed`` in the record; its ``wall_seconds`` and
``cpu_seconds`` then count the last process only, ``packing_wall_seconds`` every process).

With ``--packing``, the packing is not made again but read from a file a study already
made with exactly these engine settings, N and seed (refused, naming the settings that
differ, if it was not): the packings are deterministic, so a second run would only repeat
it.  The record then says where it came from (``reused``); its cost is the packing's own
(``packing_wall_seconds``, the file's count; ``cpu_seconds`` and ``peak_rss_mb`` null), and
``reused_same_engine_code`` whether the file's ``engine_code_digest`` (engine.code_digest)
is this checkout's (null where the file predates the digest): the settings are required to
match, the code is reported, since an edit that changes no physics changes the digest too.
Every record carries the packing's ``engine_code_digest``.

    python benchmarks/run_point.py --engine-json '{...}' --n 128 --seed 1 --n-max 16 \\
        --spectrum results/benchmarks/runs/.../seed1.spectrum.nc --out results/benchmarks/runs/.../seed1.json
"""

from __future__ import annotations

import argparse
import json
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

from analysis.packing_checks import contact_components
from analysis.spectrum_file import make_spectrum_file
from engine.code_digest import engine_code_digest
from engine.simulate import make_packing, parameters_from_args
from formats.packing import engine_settings_differences, plain, read_packing
from formats.tables import write_text


def cpu_seconds() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def sliding_fraction(ds) -> float:
    """Fraction of contacts at the Coulomb limit, |F_t| >= mu F_n (1 - 1e-9)."""
    mu = float(ds.attrs["mu"])
    if mu == 0 or ds.sizes["contact"] == 0:
        return 0.0
    fn, ft = contact_components(ds["branch"].values, ds["force"].values)
    return float(np.mean(np.abs(ft) >= mu * fn * (1 - 1e-9)))


def reusable_packing(path: Path, engine_json: str, n: int, seed: int) -> Path:
    """``path``, after checking that it is a packing of N = ``n``, ``seed`` and exactly the
    engine settings of ``engine_json``; ValueError naming what differs otherwise."""
    attrs = read_packing(path).attrs
    settings = parameters_from_args(None, [], engine_json).as_dict()
    differences = engine_settings_differences(attrs, settings)
    differences += [f"{key}: {plain(attrs.get(key))} != {value}" for key, value in (("n_particles", n), ("seed", seed))
                    if attrs.get(key) != value]
    if differences:
        raise ValueError(f"--packing {path} was not made with this point's settings: " + "; ".join(differences))
    return path


def make_point_packing(engine_json: str, n: int, seed: int, packing: Path, checkpoint: Path, record: dict) -> None:
    """Make the packing into ``packing``, timed into ``record``; a failure is recorded."""
    wall, cpu = time.perf_counter(), cpu_seconds()
    try:
        params = parameters_from_args(None, [], engine_json)
        make_packing(params, n, seed, packing, checkpoint_dir=checkpoint, verbose=True)
    except Exception as error:  # the engine's own message names the cause
        record.update(status="failed", error=str(error).strip().splitlines()[0] if str(error).strip() else
                      type(error).__name__)
    record.update(wall_seconds=time.perf_counter() - wall, cpu_seconds=cpu_seconds() - cpu)


def run(engine_json: str, n: int, seed: int, n_max: int, tolerance: float, spectrum: Path,
        checkpoint: Path, reuse: Path | None = None) -> dict:
    record: dict = {"n_particles": n, "seed": seed, "engine": json.loads(engine_json),
                    "resumed": reuse is None and checkpoint.exists()}
    with tempfile.TemporaryDirectory() as folder:
        if reuse is None:
            packing = Path(folder) / "packing.nc"
            make_point_packing(engine_json, n, seed, packing, checkpoint, record)
        else:
            packing = reusable_packing(reuse, engine_json, n, seed)
            record["reused"] = str(reuse)
        if packing.exists():
            ds = read_packing(packing)
            a = ds.attrs
            record["engine_code_digest"] = a.get("engine_code_digest")  # None: made before the digest existed
            if reuse is not None:
                record.update(wall_seconds=float(a["wall_seconds"]), cpu_seconds=None)
                # the settings are checked (reusable_packing); the code is reported, not required
                record["reused_same_engine_code"] = (None if "engine_code_digest" not in a
                                                     else a["engine_code_digest"] == engine_code_digest())
            record.update(status="ok", md_steps=int(a["md_steps"]), cycles=int(a["compression_cycles"]),
                          packing_wall_seconds=float(a["wall_seconds"]),
                          packing_fraction=float(a["packing_fraction"]), pressure=float(a["pressure"]),
                          coordination=2.0 * ds.sizes["contact"] / n,
                          jamming_packing_fraction=float(a["jamming_packing_fraction"]),
                          sliding_fraction=sliding_fraction(ds),
                          rollbacks=int((ds["trace_kind"].values == "rollback").sum()),
                          max_force_residual=float(a["max_force_residual"]),
                          max_torque_residual=float(a["max_torque_residual"]))
            spec = make_spectrum_file(packing, spectrum, n_max, tolerance)
            record.update(spectrum=spectrum.name, divergence_residual=float(spec.attrs["divergence_residual"]),
                          radial_12_residual=float(spec.attrs["radial_12_residual"]),
                          radial_34_residual=float(spec.attrs["radial_34_residual"]))
    record["peak_rss_mb"] = None if reuse else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    return record


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--engine-json", required=True, help="engine overrides of config/engine.yaml (JSON)")
    parser.add_argument("--n", type=int, required=True)
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--n-max", type=int, default=16)
    parser.add_argument("--tolerance", type=float, default=1e-12, help="spectrum fast-path tolerance")
    parser.add_argument("--spectrum", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--packing", type=Path, default=None,
                        help="a study's packing of exactly these settings, N and seed: read, not made again")
    args = parser.parse_args()
    checkpoint = args.out.parent / f".{args.out.stem}.checkpoint"
    record = run(args.engine_json, args.n, args.seed, args.n_max, args.tolerance, args.spectrum, checkpoint,
                 args.packing)
    write_text([json.dumps(record, indent=1, sort_keys=True)], args.out)
    print(f"{args.out}: {record['status']} {record.get('error', '')} in {record['wall_seconds']:.1f} s")


if __name__ == "__main__":
    main()
