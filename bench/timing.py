"""Timing helpers shared by the bench scripts (run from the repository root)."""

from __future__ import annotations

import time


def best(work, repeats: int) -> tuple[float, object]:
    """``(seconds, result)``: the least CPU time (``time.process_time``) of ``repeats``
    calls of ``work()``, and the last call's result."""
    times, result = [], None
    for _ in range(repeats):
        start = time.process_time()
        result = work()
        times.append(time.process_time() - start)
    return min(times), result
