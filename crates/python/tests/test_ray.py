"""The Ray Data pipeline of ``kinetics2d.dataset`` on the local machine (``ray.init(num_cpus=2)``):
Parquet partitioned by track, ``read_parquet(...).map_batches(...)``, the same verdicts as
``verify_batch`` on the whole table, no track split between blocks, and the same function under
pandas (what Dask's ``map_partitions`` and Spark's ``applyInPandas`` hand over). Skipped where
ray or pyarrow is not installed (the Python CI venv installs both)."""

import numpy as np
import pytest

import kinetics2d as k
from kinetics2d.dataset import verifier, verify_parquet, write_partitioned

ray = pytest.importorskip("ray")
pa = pytest.importorskip("pyarrow")

NOISE = {"position": 0.1, "heading": 0.05, "speed": 0.5}


def dataset(model, tracks, steps, rng):
    """``tracks`` noisy own tracks of ``model`` (100 ms) with a few teleports, as a table."""
    cols = {key: [] for key in ("track_id", "frame", "x", "y", "heading", "speed", "kind")}
    for t in range(tracks):
        s = k.State(0, x=rng.uniform(-500, 500), y=rng.uniform(-500, 500), heading=rng.uniform(0, 6.28), speed=rng.uniform(3, 20))
        for step in range(steps + 1):
            if step:
                s, _, _ = model.step(s, rng.uniform(-2, 1.5), rng.uniform(-0.2, 0.2))
            jump = 4.0 if (t % 17 == 3 and step > steps // 2) else 0.0
            cols["track_id"].append(t)
            cols["frame"].append(s.frame)
            cols["x"].append(s.x + rng.uniform(-0.07, 0.07))
            cols["y"].append(s.y + rng.uniform(-0.07, 0.07) + jump)
            cols["heading"].append(s.heading + rng.uniform(-0.04, 0.04))
            cols["speed"].append(max(0.0, s.speed + rng.uniform(-0.4, 0.4)))
            cols["kind"].append("car")
    return pa.table(cols)


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, ignore_reinit_error=True)
    yield
    ray.shutdown()


def test_ray_data_pipeline_matches_verify_batch(tmp_path, local_ray):
    rng = np.random.default_rng(11)
    car = k.SingleTrackKinematics(1.3, 1.5, steer_range=0.6, speed_range=(0, 50), accel_range=(-9, 4))
    table = dataset(car, tracks=120, steps=30, rng=rng)
    write_partitioned(table, str(tmp_path / "tracks"), buckets=8)
    files = list((tmp_path / "tracks").rglob("*.parquet"))
    assert len(files) == 8
    rows = verify_parquet(str(tmp_path / "tracks"), car, NOISE).to_pandas()
    rows = rows.sort_values(["track_id", "frame"]).reset_index(drop=True)
    assert len(rows) == table.num_rows
    # No track was split between blocks: one first row per track.
    assert (rows["decided_by"] == -1).sum() == 120
    # The same verdicts as verify_batch over the whole table in this process.
    local = table.to_pandas().sort_values(["track_id", "frame"]).reset_index(drop=True)
    direct = verifier(car, NOISE)(local)
    for key in ("valid", "decided_by", "check", "value", "limit", "inferred_accel", "inferred_steer", "residual"):
        np.testing.assert_array_equal(rows[key].to_numpy(), direct[key].to_numpy(), err_msg=key)
    # The teleported tracks (3, 20, 37, ...) and only they are rejected.
    bad = set(rows.loc[~rows["valid"], "track_id"])
    assert bad == {t for t in range(120) if t % 17 == 3}, bad
    assert rows["kind"].eq("car").all()  # other columns pass through


def test_the_batch_function_takes_numpy_dicts_and_pandas():
    car = k.SingleTrackKinematics(1.3, 1.5, steer_range=0.6, speed_range=(0, 50), accel_range=(-9, 4))
    table = dataset(car, tracks=5, steps=10, rng=np.random.default_rng(12))
    renamed = table.rename_columns(["id", "t", "px", "py", "psi", "v", "kind"])
    verify = verifier(car, NOISE, columns={"track_id": "id", "frame": "t", "x": "px", "y": "py", "heading": "psi", "speed": "v"})
    as_dict = verify({name: renamed.column(name).to_numpy(zero_copy_only=False) for name in renamed.column_names})
    as_frame = verify(renamed.to_pandas())
    assert isinstance(as_dict, dict) and "px" in as_dict
    np.testing.assert_array_equal(as_dict["valid"], as_frame["valid"].to_numpy())
    # An empty partition (what Dask's map_partitions calls to infer the output's columns).
    empty = verify(renamed.to_pandas().iloc[:0])
    assert len(empty) == 0 and {"valid", "decided_by", "check", "inferred_accel"} <= set(empty.columns)
