"""SharkSim's batch run over a ``dask.distributed`` cluster: the same work as ``sharksim-cli
batch`` and ``sharksim.batch``, one task per file (its individuals in that task), the summary
gathered on the client. Works unchanged from a ``LocalCluster`` to a real scheduler:

    from distributed import Client, LocalCluster
    import sharksim.dask

    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        summary = sharksim.dask.batch(["tracks/"], "results/", client=client, dt=60)

    # or, with a scheduler started by hand (docs/batch.md):
    client = Client("tcp://scheduler:8786")

The inputs and ``out`` must be paths every worker sees (a shared file system): the workers read
the tracks and write the per-individual CSVs there; the client writes ``summary.csv``.
"""

import os

from distributed import get_client

from . import _finish_batch, _batch_plan, _sharksim

__all__ = ["batch"]


def _run_file(path, base, out, options):
    """One task: one file's individuals, on the worker's thread; summary.csv's rows as text."""
    os.makedirs(out, exist_ok=True)
    return _sharksim.batch_files([path], [base], options, out, 1)


def batch(files_or_dirs, out, client=None, **options):
    """As ``sharksim.batch``, with each file a task on ``client``'s cluster (default: the
    current client). Returns the summary as a pandas DataFrame, in the inputs' order, equal to
    the command line's summary.csv, which it also writes to ``out``."""
    client = client if client is not None else get_client()
    inputs, bases = _batch_plan(files_or_dirs, out)
    out = os.path.abspath(out)
    # pure=False: a file may change between runs; every call does the work again.
    futures = client.map(_run_file, inputs, bases, out=out, options=dict(options), pure=False)
    return _finish_batch(out, client.gather(futures))
