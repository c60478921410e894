"""Width of the intervals on nu and eta against the number of samples, at one N.

From the study's own spectra of one condition (all its seeds at one size): for each
count n, ``subsets`` random subsets of n spectra (without replacement) go through the
ensemble analysis (:func:`analysis.ensemble.ensemble_dataset`, expanded percentile
bootstrap), and the table gives the mean interval width of nu and eta and the spread of
their values over the subsets.  The expanded interval widens few samples as a Student-t
interval would (x 2.7 at n = 3, x 1.2 at 10 against the plain percentile one, for a normal statistic), so widths
fall faster than 1/sqrt(n) at small n; from ~10 samples on, width(n) ~ width(n0)
sqrt(n0 / n) extrapolates to other counts.
Run by rules/benchmarks.smk (``snakemake`` object).
"""


from pathlib import Path

import numpy as np
import xarray as xr

from analysis.ensemble import ensemble_dataset
from analysis.windows import FitWindows
from formats.spectrum import read_spectrum_file
from formats.tables import write_csv

COLUMNS = ["n_particles", "samples", "subsets", "nu_width", "nu_spread", "eta_width", "eta_spread",
           "nu_mean", "eta_mean"]


def widths(spectra: list[xr.Dataset], counts: list[int], subsets: int, resamples: int,
           windows: FitWindows, confidence: float) -> list[dict]:
    rng = np.random.default_rng(1)
    length = float(np.mean([ds.attrs["box_length"] for ds in spectra]))
    r = windows.radii(length)
    nu_window, eta_window = windows.nu_window(length), windows.eta_window(length)
    rows = []
    for count in counts:
        if count > len(spectra):
            continue
        draws = subsets if count < len(spectra) else 1  # all spectra: one subset
        fits = []
        for _ in range(draws):
            pick = rng.choice(len(spectra), size=count, replace=False)
            a = ensemble_dataset([spectra[i] for i in pick], tuple(nu_window), tuple(eta_window), radii=r,
                                 confidence=confidence, resamples=resamples).attrs
            fits.append((a["nu"], a["nu_high"] - a["nu_low"], a["eta"], a["eta_high"] - a["eta_low"]))
        f = np.array(fits)
        rows.append({"n_particles": int(spectra[0].attrs["n_particles"]), "samples": count, "subsets": draws,
                     "nu_width": float(np.nanmean(f[:, 1])), "nu_spread": float(np.nanstd(f[:, 0])),
                     "eta_width": float(np.nanmean(f[:, 3])), "eta_spread": float(np.nanstd(f[:, 2])),
                     "nu_mean": float(np.nanmean(f[:, 0])), "eta_mean": float(np.nanmean(f[:, 2]))})
    return rows


def main(snakemake) -> None:
    spectra = [read_spectrum_file(path) for path in snakemake.input.spectra]
    p = snakemake.params
    rows = widths(spectra, list(p.counts) + [len(spectra)], p.subsets, p.resamples,
                  FitWindows(tuple(p.nu_shells), tuple(p.eta_window_fraction), p.radii), p.confidence)
    unique = {row["samples"]: row for row in rows}  # the full set may repeat a count
    write_csv(list(unique.values()), COLUMNS, Path(snakemake.output[0]))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
