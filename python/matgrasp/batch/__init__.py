"""Batch planning: many objects x parameter settings on a local pool or a Dask cluster.

``plan_many(inputs, out_dir, ...)`` writes ``<object>.<params-hash>.npz`` per object and
setting plus ``manifest.csv`` / ``manifest.json``; reruns skip what is done. Needs the
``batch`` extra for a Dask cluster (dask[distributed]) and the progress bar (tqdm); see
docs/batch.md.
"""

from matgrasp.batch.inputs import ObjectInput, expand_inputs
from matgrasp.batch.parameters import expand_grid, parameters_hash, parse_grid
from matgrasp.batch.runner import BatchInterrupted, BatchResult, make_tasks, plan_many

__all__ = ["plan_many", "BatchResult", "BatchInterrupted", "make_tasks", "expand_inputs", "ObjectInput",
           "parse_grid", "expand_grid", "parameters_hash"]
