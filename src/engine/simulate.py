"""Command line: make one jammed packing and write its netCDF file.

    python -m engine.simulate --n-particles 1000 --seed 3 --out packing.nc \\
        [--config study.yaml] [--engine-json '{"mu": 0}'] [--set mu=0 --set model=B ...]
        [--checkpoint-dir DIR] [--write-data packing.data] [--quiet]

Runs on MPI ranks too: ``mpiexec -n 4 python -m engine.simulate ...`` (rank 0 writes).
Engine parameters come from ``config/engine.yaml``, updated by the ``engine:`` section
of ``--config``, then by ``--engine-json``, then by ``--set``.  A killed run started again with the same
arguments resumes from its checkpoint; the checkpoint is removed once the packing file
is complete.  On any error the message names the cause, no packing file is written,
and the exit status is 1.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path
from typing import Any

import yaml

from formats.netcdf import check_output_path

from .params import ConfigError, EngineParameters, engine_parameters


def parse_value(text: str) -> Any:
    return yaml.safe_load(text)


def parameters_from_args(config: Path | None, settings: list[str], engine_json: str | None = None) -> EngineParameters:
    overrides: dict[str, Any] = {}
    if config is not None:
        loaded = yaml.safe_load(Path(config).read_text()) or {}
        overrides.update(loaded.get("engine", {}) or {})
    if engine_json:
        try:
            overrides.update(json.loads(engine_json))
        except json.JSONDecodeError as error:
            raise ConfigError(f"--engine-json is not valid JSON: {error}") from None
    for item in settings:
        if "=" not in item:
            raise ConfigError(f"--set {item!r}: expected KEY=VALUE")
        key, value = item.split("=", 1)
        overrides[key.strip()] = parse_value(value)
    return engine_parameters(overrides)


def make_packing(params: EngineParameters, n_particles: int, seed: int, out: Path,
                 checkpoint_dir: Path | None = None, verbose: bool = True, start=None,
                 data_file: Path | None = None, expect_ranks: int | None = None) -> None:
    """Run the protocol and write the packing file ``out`` (rank 0).

    ``start`` (a :class:`~engine.state.DiskState`) replaces the seeded random
    start; it is validated first.  ``data_file``: also a LAMMPS data file of the final
    packing (for OVITO)."""
    from formats.netcdf import write_atomically
    from formats.packing import packing_dataset

    from .lammps_system import explain_blow_up, is_timestep_failure, world_rank, world_size, write_data
    from .protocol import JammingProtocol
    from .runtime import refuse_if_too_large, start_lammps

    lmp = start_lammps()
    try:
        rank = world_rank(lmp)
        if expect_ranks is not None and world_size(lmp) != expect_ranks:
            raise ConfigError(f"--expect-ranks {expect_ranks}: LAMMPS runs on {world_size(lmp)} MPI rank(s); the "
                              "launcher did not start one MPI world of that size (with srun, check that its "
                              "--mpi plugin (e.g. pmi2) matches the MPICH of the lammps wheel)")
        if world_size(lmp) == 1:  # ranks may span machines, each with its share
            refuse_if_too_large(n_particles)
        protocol = JammingProtocol(params, n_particles, seed, lmp, checkpoint_dir, verbose=verbose, start=start)
        try:
            result = protocol.run()
        except Exception as error:
            failure = explain_blow_up(error, lmp, protocol.progress.timestep or params.timestep,
                                      params.steps_per_collision,
                                      engine_parameters().steps_per_collision)
            if rank == 0 and checkpoint_dir is not None and is_timestep_failure(failure):
                shutil.rmtree(checkpoint_dir, ignore_errors=True)  # a resumed run would fail the same way
            raise failure from None
        if data_file is not None:
            write_data(lmp, data_file)
        if rank == 0:
            write_atomically(packing_dataset(result, params, seed), out)
            if checkpoint_dir is not None:
                shutil.rmtree(checkpoint_dir, ignore_errors=True)
            if verbose:
                print(f"wrote {out}: N = {n_particles}, phi = {result.packing_fraction:.5f}, "
                      f"P = {result.pressure:.5g}, contacts = {len(result.contacts.i)}, force residual "
                      f"{result.max_force_residual:.2g}, torque residual {result.max_torque_residual:.2g}, "
                      f"{result.steps} steps in {result.wall_seconds:.1f} s", flush=True)
    finally:
        lmp.close()


MIN_PARTICLES = 16  # the schema's smallest N: a cell of fewer disks is under ~3 diameters wide


def expected_failure(error: BaseException) -> bool:
    """Errors the engine reports in one line (bad input, refusals, LAMMPS's or the plugin's
    own messages); anything else is a bug and keeps its traceback."""
    from .checkpoint import CheckpointError
    from .lammps_system import BlowUpError
    from .protocol import ProtocolError

    known = (ConfigError, ProtocolError, BlowUpError, CheckpointError, MemoryError, ValueError)
    return isinstance(error, known) or str(error).lstrip().startswith("ERROR")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n-particles", type=int, required=True)
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--config", type=Path, help="YAML file whose 'engine:' section overrides defaults")
    parser.add_argument("--engine-json", help="JSON object of engine overrides (applied after --config)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--checkpoint-dir", type=Path)
    parser.add_argument("--write-data", type=Path, help="also a LAMMPS data file of the packing (OVITO reads it)")
    parser.add_argument("--expect-ranks", type=int, metavar="N",
                        help="refuse to run unless LAMMPS runs on N MPI ranks (the workflow passes its tasks)")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    try:
        if args.n_particles < MIN_PARTICLES:
            raise ConfigError(f"--n-particles {args.n_particles}: need at least {MIN_PARTICLES} disks")
        if args.seed < 0:
            raise ConfigError(f"--seed {args.seed}: must be a non-negative integer")
        if args.expect_ranks is not None and args.expect_ranks < 1:
            raise ConfigError(f"--expect-ranks {args.expect_ranks}: must be a positive integer")
        check_output_path(args.out)  # formats.netcdf: before any simulation
        params = parameters_from_args(args.config, args.set, args.engine_json)
        make_packing(params, args.n_particles, args.seed, args.out, args.checkpoint_dir, verbose=not args.quiet,
                     data_file=args.write_data, expect_ranks=args.expect_ranks)
    except Exception as error:  # expected failures: one clear line, no traceback, no output file
        if not expected_failure(error):
            raise
        message = str(error).strip().splitlines()
        print(f"error: {message[0] if message else type(error).__name__}", file=sys.stderr)
        for line in message[1:]:
            print(f"       {line}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    from .runtime import abort_mpi_world, finalize_mpi

    status = main()
    if status == 0:
        finalize_mpi()  # no rank's exit may now end rank 0 while it writes the packing
    else:
        abort_mpi_world(status)  # the other ranks may be waiting for this one
    sys.exit(status)
