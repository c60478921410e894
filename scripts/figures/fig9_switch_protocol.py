"""Fig. 9: the friction-switch protocol: force chains and pressure autocorrelation."""
from pathlib import Path

from analysis.figures import fig9_switch_protocol

fig9_switch_protocol(snakemake.input.packing, snakemake.input.ensemble,  # noqa: F821
                     Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
