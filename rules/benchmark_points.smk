# The benchmark target's settings and sweep points (config/benchmarks.yaml), for
# rules/benchmarks.smk; read only when a benchmark target is asked for.

import yaml

with open(os.path.join(workflow.basedir, config["benchmarks_config"])) as handle:
    BENCH = yaml.safe_load(handle)
BENCH_DIR = f"{RESULTS}/benchmarks"  # beside the study's own rule timings (benchmarks/rules/)


# the study's engine settings for the benchmark condition (engine.yaml fills the rest)
BENCH_BASE_ENGINE = workflow_engine(config["engine"] | BENCH["condition"])


def paper_engine(overrides):
    """config/engine.yaml (the paper's protocol) for the benchmark condition, with ``overrides``;
    nothing of the study's engine section."""
    return workflow_engine(BENCH["condition"] | overrides)


def timestep_point(dt, checked=True):
    """A fixed timestep dt; the schedule is physical (per unit time), so nothing else changes."""
    point = {"timestep": dt, "adaptive_timestep": False, "max_timestep": max(dt, BENCH_BASE_ENGINE["max_timestep"])}
    if not checked:
        point["steps_per_collision"] = 1e-6
    return point


def sweep_points():
    """{sweep: {point: (engine overrides, seeds, N)}}; the first point of a sweep is its reference."""
    seeds, t, size = BENCH["seeds"], BENCH["timestep"], BENCH["size"]
    sweeps = {
        "timestep": {f"dt{dt:.1e}": (timestep_point(dt), seeds, size) for dt in sorted(t["values"])},
        "timestep_unchecked": {f"dt{dt:.1e}": (timestep_point(dt, checked=False), t["unchecked_seeds"], size)
                               for dt in sorted(t["unchecked_values"])},
        "schedule": {name: (p.get("engine", {}), p.get("seeds", seeds), size) for name, p in BENCH["schedule"].items()},
        "tolerance": {f"tol{tol:.0e}": ({"final_force_tolerance": tol}, seeds, size)
                      for tol in sorted(BENCH["tolerance"]["values"])},
        "extreme": {name: (engine, BENCH["extreme"]["seeds"], size)
                    for name, engine in BENCH["extreme"]["points"].items()},
    }
    rate = BENCH["rate"]
    sweeps["rate"] = {name: (paper_engine(point), rate["seeds"], rate["size"]) for name, point in rate["points"].items()}
    if "larger" in rate:  # some points again at a larger N, against the same rate there
        larger = rate["larger"]
        sweeps[f"rate_N{larger['size']}"] = {name: (paper_engine(rate["points"][name]), rate["seeds"], larger["size"])
                                             for name in larger["points"]}
    control = BENCH["timestep_control"]
    for n in control["sizes"]:
        fixed = {"adaptive_timestep": False, "timestep": control["fixed_timestep"]}
        count = control["seeds"][n] if isinstance(control["seeds"], dict) else control["seeds"]  # per size, or one for all
        sweeps[f"timestep_control_N{n}"] = {
            "fixed": (control["engine"] | fixed, count, n),
            "adaptive": (control["engine"] | {"adaptive_timestep": True}, count, n),
            # other fixed timesteps against the reference (e.g. the adaptive one's near jamming)
            **{f"fixed_dt{dt:g}": (control["engine"] | fixed | {"timestep": dt}, min(count, control.get(
                "also_fixed_seeds", count)), n) for dt in control.get("also_fixed", {}).get(n, [])},
        }
    return sweeps


SWEEPS = sweep_points()
EQUIVALENCE = BENCH["timestep_control"].get("equivalence") or {}  # margins and alpha (bench_equivalence)


def equivalence_sweeps():
    """The sweeps whose points are tested for equivalence against declared margins (rule
    bench_equivalence); the margins are checked here, before any packing runs."""
    if not EQUIVALENCE:
        return []
    sys.path.insert(0, os.path.join(workflow.basedir, "benchmarks"))
    from equivalence_table import MIN_SEEDS, margin_problems

    problems = margin_problems(EQUIVALENCE.get("margins", {}))
    if problems:
        raise ValueError(f"{config['benchmarks_config']}: " + "; ".join(problems))
    # a size with too few seeds for a verdict (N = 2048: the cost side by side) has no table
    return [sweep for sweep in SWEEPS if sweep.startswith("timestep_control")
            and min(seeds for _, seeds, _ in SWEEPS[sweep].values()) >= MIN_SEEDS]


EQUIVALENCE_SWEEPS = equivalence_sweeps()
SWEEP_X = {  # what each sweep's points stand for on a plot
    **{sweep: list(range(len(SWEEPS[sweep]))) for sweep in SWEEPS if sweep.startswith("timestep_control")},
    **{sweep: list(range(len(SWEEPS[sweep]))) for sweep in SWEEPS if sweep.startswith("rate_N")},
    "timestep": sorted(BENCH["timestep"]["values"]),
    "timestep_unchecked": sorted(BENCH["timestep"]["unchecked_values"]),
    "schedule": list(range(len(BENCH["schedule"]))),
    "rate": list(range(len(BENCH["rate"]["points"]))),
    "tolerance": sorted(BENCH["tolerance"]["values"]),
    "extreme": list(range(len(BENCH["extreme"]["points"]))),
}
NO_REFERENCE = ("extreme",)  # sweeps whose points are other physics, not approximations


def reusable_packings():
    """{"sweep/point/seedK": packing}: the rate points that name a study's condition (config
    rate.reuse) whose packing of that N and seed exists under rate.study_packings; their
    records are made from those files (rule bench_reuse; run_point.py checks that the
    engine settings are the point's), the rest are run."""
    rate = BENCH["rate"]
    found = {}
    for sweep in (s for s in SWEEPS if s == "rate" or s.startswith("rate_N")):
        for point, (_, seeds, n) in SWEEPS[sweep].items():
            if point not in rate.get("reuse", {}):
                continue
            for seed in range(1, seeds + 1):
                path = f"{rate['study_packings']}/{rate['reuse'][point]}/N{n}/seed{seed}.nc"
                if os.path.exists(path):
                    found[f"{sweep}/{point}/seed{seed}"] = path
    return found


REUSABLE = reusable_packings()


def sweep_engine(sweep, point):
    return engine_json(BENCH_BASE_ENGINE | SWEEPS[sweep][point][0])


def point_engine(wildcards):
    return sweep_engine(wildcards.sweep, wildcards.point)


def record_key(key):
    """(sweep, point, seed) of a record's key "sweep/point/seedK"."""
    sweep, point, seed = key.split("/")
    return sweep, point, int(seed.removeprefix("seed"))


def sweep_records(sweep):
    return [f"{BENCH_DIR}/runs/{sweep}/{point}/seed{seed}.json"
            for point, (_, seeds, _) in SWEEPS[sweep].items() for seed in range(1, seeds + 1)]
