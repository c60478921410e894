"""What the analysis command lines share: bad input ends in one line, a bug keeps its traceback."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from formats.netcdf import check_output_path


def run_and_report(out: Path, step: Callable[[], str]) -> int:
    """Run ``step``, which writes ``out`` and returns a summary of it, printed as
    ``wrote OUT: SUMMARY``.  A ValueError or OSError (bad input, an unwritable output)
    prints one line ``error: ...`` and gives exit status 1; anything else is a bug and
    propagates with its traceback; 0 on success."""
    try:
        summary = step()
    except (ValueError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    print(f"wrote {out}: {summary}")
    return 0


def refuse(parser: argparse.ArgumentParser, problems: Sequence[str]) -> None:
    """Stop with the usage and every problem (each naming its argument), exit status 2."""
    if problems:
        parser.error("; ".join(problems))


def increasing_range(argument: str, values: Sequence[float] | None, low: float = 0.0,
                     high: float = float("inf"), low_included: bool = False) -> list[str]:
    """``values = (a, b)`` must satisfy low < a < b <= high (low <= a with ``low_included``)."""
    if values is None:
        return []
    a, b = values
    if (a >= low if low_included else a > low) and a < b <= high:
        return []
    bound = f"{low:g} {'<=' if low_included else '<'} first < second" + (f" <= {high:g}" if high < float("inf") else "")
    return [f"{argument} {a:g} {b:g}: need {bound}"]


def writable_output(argument: str, out: Path) -> list[str]:
    """[] if ``out`` can be written (formats.netcdf.check_output_path), else the reason."""
    try:
        check_output_path(out, argument)
    except ValueError as error:
        return [str(error)]
    return []
