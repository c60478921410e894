$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the stress-correlation study (validated before any job runs).
type: object
additionalProperties: false
properties:
  engine:
    description: overrides of config/engine.yaml (engine parameters; checked again by the engine)
    type: object
    default: {}
  conditions:
    description: >-
      the ensembles to simulate; each is a friction coefficient, a contact model and a protocol,
      optionally a rolling convention (a sensitivity test: the engine section's otherwise), engine
      values of its own (a test of a protocol choice) and fewer sizes or samples than the study's
      (a reduced ensemble)
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [name, mu, model, protocol]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_]+$", description: "wildcard value, used in paths"}
        mu: {type: number, minimum: 0}
        model: {type: string, enum: [A, B]}
        protocol: {type: string, enum: [standard, friction_switch]}
        rolling:
          description: "rolling convention of this condition's contact law (config/engine.yaml: rolling)"
          type: string
          enum: [paper, radius_weighted]
        engine:
          description: "this condition's own engine values, over the study's engine section (any key of
            config/engine.yaml but mu, model, protocol and rolling, which are the condition's own keys)"
          type: object
        sizes:
          description: "this condition's sizes, some of the study's sizes (default: all of them)"
          type: array
          minItems: 1
          uniqueItems: true
          items: {type: integer, minimum: 16, multipleOf: 2}
        about:
          description: "a test of a protocol choice (a condition with engine values of its own): that choice in
            words, a noun phrase; the claims' rows read '<about> (<its engine values>) does not move ν by 0.5 or more'"
          type: string
          minLength: 1
        samples:
          description: "this condition's packings per size, seeds 1..samples (default: the study's samples)"
          type: integer
          minimum: 2
  sizes:
    description: numbers of disks N (even)
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: integer, minimum: 16, multipleOf: 2}
  samples:
    description: "packings per condition and size (seeds 1..samples): one number for every size, or a list
      with one per entry of sizes (fewer at a large N)"
    oneOf:
      - {type: integer, minimum: 2}
      - {type: array, minItems: 1, items: {type: integer, minimum: 2}}
  mpi_ranks:
    description: MPI ranks for one packing (LAMMPS with MPICH's mpiexec)
    type: integer
    minimum: 1
    default: 1
  results:
    description: "folder of every output of the study (packings, spectra, ensembles, tables, figures, logs), relative to the workflow folder: results for a run of one's own, results/reference for the committed reference study"
    type: string
    pattern: "^results(/(?!\\.\\.?(/|$))[A-Za-z0-9_.-]+)*$"   # under results/, no '.' or '..' component
    default: results
  benchmarks_config:
    description: settings of the benchmark target (`benchmarks`), relative to the workflow folder
    type: string
    default: config/benchmarks.yaml
  figures:
    description: which condition plays which role in the paper's figures
    type: object
    additionalProperties: false
    default: {}
    properties:
      frictional: {type: string, default: frictional_A, description: "mu = 1, model A (Figs. 1-4, 6, 8a)"}
      frictional_B: {type: string, default: frictional_B, description: "mu = 1, model B (Fig. 5)"}
      frictionless: {type: string, default: frictionless, description: "mu = 0 (Figs. 5, 7, 8b)"}
      switch: {type: string, default: switch, description: "friction-switch protocol (Fig. 9)"}
  analysis:
    type: object
    additionalProperties: false
    default: {}
    properties:
      n_max:
        description: spectra on k = 2 pi n / L with |n_x|, |n_y| <= n_max
        type: integer
        minimum: 4
        default: 32
      tolerance:
        description: relative error of the NUFFT fast path (benchmarks/spectrum_fast_path.py)
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 1.0e-12
      nu_shells:
        description: "[first, last] shell round(|n|), k = 2 pi n / L, of the fits C_ring_11 ~ k^-nu and C_ring_44 ~ k^alpha (relative to the cell: the same for every N)"
        type: array
        items: {type: integer, minimum: 1}
        minItems: 2
        maxItems: 2
        default: [1, 8]
      nu_k_max:
        description: "[1/length] cap of the nu window: at each N its last shell is the largest n <= nu_shells' last with 2 pi n / L <= nu_k_max, L the cell side estimated for N (the same shells for every condition at one N; k in [2 pi/L, ~1] at every N); null: nu_shells alone, the same shells at every N"
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
      eta_window_fraction:
        description: "[R_lo / L, R_hi / L]: fit window of V_P ~ R^-eta in units of the cell side L"
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
        minItems: 2
        maxItems: 2
        default: [0.03, 0.25]
      radii:
        description: "number of circle radii for V_P, log-spaced from min(1, R_lo) to max(L/4, R_hi)"
        type: integer
        minimum: 4
        default: 16
      field_cutoff:
        description: coarse-graining radius r_c of Fig. 1 [length]
        type: number
        exclusiveMinimum: 0
        default: 2.0
      structure_k_max:
        description: "S(k) along the compression (analysis.structure) on the shells k = 2 pi n / L up to this k [1/length]; 8 passes the first peak at 2 pi / mean diameter = 7.5"
        type: number
        exclusiveMinimum: 0
        default: 8.0
      near_contact_gap:
        description: "near contacts of the structure along the compression: gap |r_ij| - R_i - R_j below this fraction of R_i + R_j (a relaxed dilute state has no overlaps; 0.1: within a tenth of a contact distance)"
        type: number
        minimum: 0
        default: 0.1
      confidence:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.95
      resamples:
        description: bootstrap resamples for the intervals (the expanded interval's tails are small
          for few samples, 0.86 % at 95 % over 10; analysis.ensemble warns when fewer than 10 draws
          lie beyond an end)
        type: integer
        minimum: 10
        default: 2000
required: [conditions, sizes, samples]
