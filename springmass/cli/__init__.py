"""The ``springmass`` command line: thin commands over :mod:`springmass.app`, one module
per family of commands (:mod:`.analyses`: run, sweep, spectrum; :mod:`.batch`;
:mod:`.compare`; :mod:`.info`: validate, integrators, schema; :mod:`.pictures`: animate,
report), and the one error boundary
(:mod:`.boundary`).

Exit codes: 0 success; 1 a numerical failure (a diverging method, a failing solver) or an
output that cannot be written; 2 bad input (a scenario file, an option), with one line per
problem and no traceback; 130 interrupted (Ctrl-C); 143 terminated (SIGTERM). Heavy
modules are imported inside the commands so that ``springmass --help`` stays fast.
"""

from __future__ import annotations

import sys

from . import analyses, batch, compare, info, pictures  # noqa: F401 - each registers its commands
from .boundary import EXIT_INTERRUPTED, EXIT_TERMINATED, Terminated, stop_requested
from .options import app

__all__ = ["app", "main"]


def main() -> None:
    """Entry point of the ``springmass`` console script.

    The problems springmass solves are small matrices: one BLAS thread is fastest, and
    numpy's and scipy's separate OpenBLAS pools otherwise contend for the cores (measured:
    a 4x4 expm taking 8 ms instead of 10 us). A user's own setting wins.
    """
    import os
    import signal

    from ..output.environment import prepare_matplotlib

    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(variable, "1")
    prepare_matplotlib()  # before matplotlib is imported: Agg, a cache folder, its log
    signal.signal(signal.SIGINT, stop_requested)
    signal.signal(signal.SIGTERM, stop_requested)
    code = 0
    try:
        app()
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BrokenPipeError:  # `springmass integrators | head`
        code = 0
    except KeyboardInterrupt as exc:  # one arriving outside a command's own boundary
        code = EXIT_TERMINATED if isinstance(exc, Terminated) else EXIT_INTERRUPTED
    # Every file is written, flushed and renamed by now: skip the interpreter's teardown of
    # numpy, scipy and matplotlib (~0.1-0.2 s), which has nothing left to save.
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (BrokenPipeError, ValueError):
        pass
    os._exit(code)
