"""What the analysis command lines share: bad input ends in one line, a bug keeps its traceback."""

from __future__ import annotations

import sys
from collections.abc import Callable


def run_reporting_bad_input(step: Callable[[], None]) -> int:
    """Run ``step``: a ValueError or OSError (bad input, an unwritable output) prints one
    line ``error: ...`` and gives exit status 1; anything else is a bug and propagates
    with its traceback; 0 on success."""
    try:
        step()
    except (ValueError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    return 0
