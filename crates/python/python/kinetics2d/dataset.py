"""Verifying recorded datasets at scale: one batch function for Ray Data, Dask and Spark.

``verifier(model, noise)`` returns a function of a batch of rows (a dict of numpy arrays, as
Ray Data's ``map_batches(batch_format="numpy")`` hands it over, or a pandas ``DataFrame``, as
Dask's ``map_partitions`` and Spark's ``applyInPandas`` do) that returns the batch with the
verdict columns of ``model.verify_batch`` added (``valid``, ``decided_by``, ``check``,
``value``, ``limit``, the inferred action, ``residual``). The rows of a track must be
consecutive and sorted by frame *within one batch*: a track split between two batches loses
the transition across the split (its second part starts as a new track, ``decided_by == -1``).

``write_partitioned(table, path)`` writes a table as Parquet partitioned by a hash bucket of
the track id (whole tracks per file, sorted by track then frame), and
``verify_parquet(path, model, noise)`` is the Ray Data pipeline over such a dataset::

    import ray, kinetics2d
    from kinetics2d.dataset import verify_parquet
    car = kinetics2d.SingleTrackKinematics(1.3, 1.5, steer_range=0.6, speed_range=(0, 50), accel_range=(-9, 4))
    ds = verify_parquet("s3://bucket/tracks/", car, noise={"position": 0.1, "heading": 0.05, "speed": 0.5})
    rejected = ds.filter(lambda row: not row["valid"]).to_pandas()

Ray reads each Parquet file into one block (files below Ray's target block size, 128 MiB by
default; ``write_partitioned`` keeps them small with enough buckets) and ``map_batches`` with
``batch_size=None`` hands each block over whole, so no track is split. Count
``decided_by == -1`` rows against the number of tracks to check it on your data.

Dask and Spark need nothing more than the same function::

    import dask.dataframe as dd
    verify = verifier(car, noise)
    out = dd.read_parquet("tracks/").map_partitions(verify).compute()      # a partition: a file

    spark.read.parquet("tracks/").groupBy("track_id").applyInPandas(verify, schema=...)

Models pickle (their parameters travel as JSON), so the function ships to worker processes.
"""

from __future__ import annotations

from typing import Any, Callable, Dict, Mapping, Optional, Union

import numpy as np

#: The columns ``verifier`` reads by default: ``{role: column name}``.
COLUMNS: Dict[str, str] = {
    "track_id": "track_id",
    "frame": "frame",
    "x": "x",
    "y": "y",
    "heading": "heading",
    "speed": "speed",
}

#: Optional roles, read when the batch has a column of that name (after ``columns``).
OPTIONAL = ("vx", "vy", "accel", "yaw_rate", "slip_angle", "omega_front", "omega_rear")

NoiseArg = Union[None, Mapping[str, float], "tuple[float, float, float]"]


def verifier(
    model: Any,
    noise: NoiseArg = None,
    columns: Optional[Mapping[str, str]] = None,
) -> Callable[[Any], Any]:
    """A batch function verifying every row's transition under ``model`` and ``noise``.

    ``columns`` maps roles (``track_id``, ``frame``, ``x``, ``y``, ``heading``, ``speed`` and
    the optional ``vx``, ``vy``, ``accel``, ``yaw_rate``, ``slip_angle``, ``omega_front``,
    ``omega_rear``) to the batch's column names. The function takes a dict of numpy arrays or
    a pandas ``DataFrame`` and returns the same kind, with the verdict columns added.
    """
    names = dict(COLUMNS)
    names.update({role: role for role in OPTIONAL})
    names.update(columns or {})

    def verify(batch: Any) -> Any:
        present = set(batch.columns) if hasattr(batch, "columns") else set(batch)

        def column(role: str, dtype: Any = np.float64) -> Any:
            values = np.asarray(batch[names[role]])
            return values if dtype is None else np.ascontiguousarray(values, dtype=dtype)

        optional = {role: column(role) for role in OPTIONAL if names[role] in present}
        result = model.verify_batch(
            column("track_id", None),
            column("frame", None),
            column("x"),
            column("y"),
            column("heading"),
            column("speed"),
            noise=noise,
            **optional,
        )
        if hasattr(batch, "assign"):
            return batch.assign(**result)
        out = dict(batch)
        out.update(result)
        return out

    return verify


def write_partitioned(
    table: Any,
    path: str,
    track_column: str = "track_id",
    frame_column: str = "frame",
    buckets: int = 64,
) -> None:
    """Writes ``table`` (a pyarrow ``Table`` or a pandas ``DataFrame``) to ``path`` as Parquet
    partitioned by ``bucket = hash(track) % buckets`` (a Hive directory per bucket), each file
    holding whole tracks sorted by track, then frame. Choose ``buckets`` so that a file stays
    well below Ray's block size (128 MiB)."""
    import pyarrow as pa  # type: ignore[import-untyped,unused-ignore]
    import pyarrow.dataset as pds  # type: ignore[import-untyped,unused-ignore]

    if not isinstance(table, pa.Table):
        table = pa.Table.from_pandas(table, preserve_index=False)
    ids = table.column(track_column)
    if pa.types.is_integer(ids.type):
        keys = np.abs(ids.to_numpy().astype(np.int64))
    else:
        # A stable hash of the id's text (Python's hash() differs between processes).
        import zlib

        keys = np.array([zlib.crc32(str(v).encode()) for v in ids.to_pylist()], dtype=np.int64)
    bucket = pa.array((keys % buckets).astype(np.int32))
    table = table.append_column("bucket", bucket)
    table = table.sort_by([("bucket", "ascending"), (track_column, "ascending"), (frame_column, "ascending")])
    pds.write_dataset(
        table,
        path,
        format="parquet",
        partitioning=pds.partitioning(pa.schema([("bucket", pa.int32())]), flavor="hive"),
        existing_data_behavior="overwrite_or_ignore",
        preserve_order=True,
    )


def verify_parquet(
    path: str,
    model: Any,
    noise: NoiseArg = None,
    columns: Optional[Mapping[str, str]] = None,
    **read_args: Any,
) -> Any:
    """The Ray Data pipeline: ``ray.data.read_parquet(path).map_batches(verifier(model, noise),
    batch_size=None, batch_format="numpy")`` over Parquet partitioned by track
    (``write_partitioned``). Returns the (lazy) ``ray.data.Dataset`` of the rows with their
    verdicts; ``ray.init()`` first to use a cluster."""
    import ray  # type: ignore[import-untyped,unused-ignore]

    ds = ray.data.read_parquet(path, **read_args)
    return ds.map_batches(verifier(model, noise, columns), batch_size=None, batch_format="numpy")
