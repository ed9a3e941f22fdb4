"""pcl_terrain.ground gives what pcl_terrain_ground gives, labels in the input's order and shape."""
import numpy as np
import pytest

import pcl_terrain
from conftest import run_json, tool, without_times

HEIGHT = 1.7  # sensor above the ground [m]


def spinning_scan():
    """A 32-beam, 720-column scan (H, W, 3) of level ground z = -HEIGHT with a 3 m wall across x = 12 m
    (|y| < 4 m); truth 1 ground, 0 wall; rays that hit nothing within 60 m are NaN."""
    el = np.deg2rad(-25.0 + 26.0 * np.arange(32) / 31.0)[:, None]
    az = (-np.pi + 2.0 * np.pi * (np.arange(720) + 0.5) / 720.0)[None, :]
    d = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el) + 0 * az], axis=-1)
    t_ground = np.where(d[..., 2] < 0, HEIGHT / -np.minimum(d[..., 2], -1e-9), np.inf)
    t_wall = np.where(d[..., 0] > 0, 12.0 / np.maximum(d[..., 0], 1e-9), np.inf)
    p_wall = t_wall[..., None] * d
    wall_ok = (np.abs(p_wall[..., 1]) < 4.0) & (p_wall[..., 2] > -HEIGHT) & (p_wall[..., 2] < 3.0 - HEIGHT)
    t_wall = np.where(wall_ok, t_wall, np.inf)
    t = np.minimum(t_ground, t_wall)
    truth = (t_ground < t_wall).astype(np.uint8)
    points = (t[..., None] * d).astype(np.float32)
    points[~(t < 60.0)] = np.nan
    truth[~(t < 60.0)] = 0
    return points, truth


def test_ground_equals_the_tool(tmp_path):
    points, _ = spinning_scan()
    path = tmp_path / "scan.npy"
    np.save(path, points.reshape(-1, 3))
    expected, code = run_json([tool("pcl_terrain_ground"), "--json", "--sensor-height", str(HEIGHT), str(path)])
    assert code == 0
    got = pcl_terrain.ground(points.reshape(-1, 3), sensor_height=HEIGHT)
    labels, grid = got.pop("labels"), got.pop("grid")
    got["file"] = str(path)
    assert without_times(got) == without_times(expected[0])
    assert int(labels.sum()) == got["ground_points"]
    assert len(grid["x"]) == got["cells"]
    assert int(grid["passable"].sum()) == got["passable_cells"]
    assert grid["class_names"] == ["unknown", "floor", "ramp", "step", "obstacle"]


def test_labels_follow_the_input_order_and_shape():
    points, truth = spinning_scan()
    got = pcl_terrain.ground(points, sensor_height=HEIGHT)
    assert got["labels"].shape == (32, 720) and got["labels"].dtype == np.uint8
    finite = np.isfinite(points).all(axis=-1)
    agree = (got["labels"] == truth)[finite].mean()
    assert agree > 0.97, agree  # ground and the wall told apart per point
    assert got["labels"][~finite].sum() == 0  # no-returns are never ground
    flat = pcl_terrain.ground(points.reshape(-1, 3), sensor_height=HEIGHT)
    assert np.array_equal(flat["labels"], got["labels"].reshape(-1))


def test_bad_options_and_arrays_raise_the_tools_message():
    points, _ = spinning_scan()
    with pytest.raises(ValueError, match="max"):
        pcl_terrain.ground(points, max_range=-5)
    with pytest.raises(ValueError, match="unknown option 'no_such_option'"):
        pcl_terrain.ground(points, no_such_option=1)
    with pytest.raises(ValueError):
        pcl_terrain.ground(np.zeros((5, 2), dtype=np.float32))


def survey_tile(shift):
    """A 120 x 120 m airborne-like tile (float64 (N, 3)), a point every ~1 m on a tilted plane with
    a 12 x 12 m building 8 m tall, at the 0.001 m of a LAS; shift (e.g. UTM) added in float64."""
    rng = np.random.default_rng(31)
    i, j = np.meshgrid(np.arange(120.0), np.arange(120.0), indexing="ij")
    x = 100.0 + i + rng.uniform(-0.3, 0.3, i.shape)
    y = 200.0 + j + rng.uniform(-0.3, 0.3, j.shape)
    roof = (i >= 30) & (i < 42) & (j >= 30) & (j < 42)
    z = 300.0 + 0.04 * x - 0.02 * y + np.where(roof, 8.0, 0.0)
    points = np.round(np.stack([x, y, z], axis=-1).reshape(-1, 3), 3)
    return points + np.asarray(shift, dtype=np.float64), roof.reshape(-1)


def test_float64_utm_keeps_its_precision():
    """A UTM tile at 5,400,000 m northing: no cast to float32 before the re-centring, so the result
    is the one of the same tile at small coordinates, and the grid comes back in the tile's own
    coordinates (float64) to the millimetre."""
    shift = np.array([512000.0, 5400000.0, 0.0])
    utm, roof = survey_tile(shift)
    got = pcl_terrain.ground(utm, preset="survey")
    offset = np.asarray(got["origin_offset"])
    assert np.abs(offset - shift).max() < 1000.0
    local = pcl_terrain.ground(utm - offset, preset="survey")
    assert np.array_equal(got["labels"], local["labels"])
    assert got["labels"][roof].sum() == 0 and got["ground_points"] > 0.9 * (~roof).sum()
    grid, lgrid = got["grid"], local["grid"]
    assert grid["x"].dtype == np.float64 and lgrid["x"].dtype == np.float32
    # The local grid is in the robot frame (the ground under the sensor at z = 0).
    down = np.array([0.0, 0.0, local["sensor_height_m"]])
    world = np.stack([grid["x"], grid["y"], grid["z"]], axis=-1)
    robot = np.stack([lgrid["x"], lgrid["y"], lgrid["z"]], axis=-1).astype(np.float64)
    assert np.abs(world - (robot - down + offset)).max() < 1e-3
    # And on the tile's ground, in its own coordinates.
    rel = world - shift
    assert np.abs(rel[:, 2] - (300.0 + 0.04 * rel[:, 0] - 0.02 * rel[:, 1])).min() < 0.5
