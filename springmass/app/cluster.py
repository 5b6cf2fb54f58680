"""A study's member batches on an existing Dask cluster (``--scheduler tcp://HOST:8786`` or
``SPRINGMASS_SCHEDULER``).

Only the member batches of sampled studies go to the cluster: they are plain arrays in, plain
arrays out (:func:`.sample.run_batch`), and the results come back to this machine, which
writes every file. ``dask.distributed`` is imported only here, only when a scheduler is
named (``pip install "springmass[dask]"``). A worker that dies mid-batch is Dask's to
handle: the scheduler runs its batches again on another worker, and each result is taken
by batch index, so no row is lost or written twice.
"""

from __future__ import annotations

from ..errors import SchedulerError

#: The environment variable that names a scheduler when ``--scheduler`` is not given.
SCHEDULER_ENV = "SPRINGMASS_SCHEDULER"
#: Seconds to wait for the scheduler to answer before giving up.
CONNECT_TIMEOUT = 5.0


class DaskPool:
    """The pool interface (``submit(fn, *args)`` returning a future) on a Dask client."""

    def __init__(self, address: str, timeout: float = CONNECT_TIMEOUT):
        try:
            from distributed import Client
        except ImportError:
            raise SchedulerError(
                f"--scheduler {address} needs dask.distributed, which is not installed: "
                'pip install "springmass[dask]"'
            ) from None
        self.address = address
        try:
            self.client = Client(address, timeout=timeout, set_as_default=False)
        except (OSError, TimeoutError, ValueError) as exc:
            reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise SchedulerError(
                f"cannot reach the Dask scheduler at {address} within {timeout:g} s "
                f"({reason}); start it, or run without --scheduler (and {SCHEDULER_ENV}) "
                "to use this machine's processes"
            ) from None

    def submit(self, fn, *args):
        # pure=False: every batch is its own task (two equal batches are still two rows)
        return self.client.submit(fn, *args, pure=False)

    def close(self) -> None:
        self.client.close()
