"""pcl_terrain.classify and friends give what pcl_terrain_classify gives, and refuse bad input clearly."""
import re

import numpy as np
import pytest

import pcl_terrain
from conftest import run_json, tool, without_times

OPTIONS = {"sensor_height": 0.5, "sensor_pitch": 20, "angle_resolution": 9}


@pytest.mark.parametrize("name", ["floor", "ramp", "plateau", "canyon", "obstacle"])
def test_classify_equals_the_tool(samples, name):
    path = str(samples / "classify" / f"{name}.pcd")
    expected, code = run_json([tool("pcl_terrain_classify"), "--json", "--sensor-height", "0.5", "--sensor-pitch", "20",
                               "--angle-resolution", "9", path])
    assert code == 0
    got = pcl_terrain.classify(pcl_terrain.load(path), **OPTIONS)
    assert got["file"] == "<array>"
    got["file"] = path
    assert without_times(got) == without_times(expected[0])
    assert got["class"] == name  # the samples are named after their class


def test_classify_file_is_the_tools_line(samples):
    path = str(samples / "classify" / "ramp.pcd")
    expected, _ = run_json([tool("pcl_terrain_classify"), "--json", "--sensor-pitch", "20", "--preset", "extended", path])
    import json
    assert without_times(json.loads(pcl_terrain.classify_file(path, sensor_pitch=20, preset="extended"))) == \
        without_times(expected[0])
    failed = json.loads(pcl_terrain.classify_file(str(samples / "missing.pcd")))
    assert failed["status"] == "error" and failed["schema"] == "classify/1" and "not found" in failed["error"]


def test_layouts_and_dtypes_give_the_same_record(samples):
    organised = pcl_terrain.load(str(samples / "classify" / "plateau.pcd"))
    flat = organised.reshape(-1, 3)
    four = np.concatenate([flat, np.ones((flat.shape[0], 1), np.float32)], axis=1)
    strided = np.asfortranarray(flat.astype(np.float64))
    records = [without_times(pcl_terrain.classify(a, **OPTIONS)) for a in (organised, flat, four, strided)]
    for r in records[1:]:
        r.pop("error", None)
    # The organised frame also passes the valid-pixel test; the classes and planes are the same.
    assert all(r["class"] == "plateau" for r in records)
    assert records[1] == records[2] == records[3]


def test_hough_classifier_exposes_the_accumulator_without_a_copy(samples):
    points = pcl_terrain.load(str(samples / "classify" / "floor.pcd"))
    c = pcl_terrain.HoughClassifier(sensor_pitch=20, angle_resolution=9)
    r = c.classify(points)
    acc = r["accumulator"]
    assert acc.dtype == np.uint32 and acc.shape == (len(r["rho_y_deg_axis"]), len(r["rho_x_deg_axis"]), len(r["d_m_axis"]))
    assert not acc.flags.owndata  # a view of the C++ Hough space
    iy, ix, idd = np.unravel_index(np.argmax(acc), acc.shape)
    assert acc.max() == r["max_hits"]
    assert r["rho_x_deg_axis"][ix] == r["bin"]["rho_x_deg"] and r["d_m_axis"][idd] == pytest.approx(r["bin"]["d_m"])
    inliers = c.plane_inliers(points, 0.05)
    drivable = pcl_terrain.classify(points, sensor_pitch=20, angle_resolution=9, inlier_distance=0.05)["drivable_points"]
    assert inliers.dtype == np.int64 and len(inliers) == drivable > 20000
    wrapped = pcl_terrain.Classification.from_record(r)
    assert wrapped.terrain_class == "floor" and wrapped.passable and wrapped.accumulator is acc


@pytest.mark.parametrize("bad, message", [
    (np.zeros((5,), np.float32), "expected an (N, 3)"),
    (np.zeros((4, 2), np.float32), "expected an (N, 3)"),
    (np.zeros((4, 3), np.int32), "float32 or float64"),
    (np.zeros((0, 3), np.float32), "empty"),
    (np.full((10, 3), np.nan, np.float32), "no finite point"),
])
def test_bad_arrays_raise_clear_errors(bad, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        pcl_terrain.classify(bad)


def test_bad_options_raise_the_tools_message(samples):
    points = pcl_terrain.load(str(samples / "classify" / "floor.pcd"))
    with pytest.raises(ValueError, match="unknown option 'sensor_pich'"):
        pcl_terrain.classify(points, sensor_pich=20)
    with pytest.raises(ValueError, match="pitch"):
        pcl_terrain.classify(points, sensor_pitch=95)
    with pytest.raises(ValueError, match="preset"):
        pcl_terrain.classify(points, preset="nonsense")


def test_load_errors_name_the_file(tmp_path):
    bad = tmp_path / "garbage.pcd"
    bad.write_text("this is not a point cloud\n")
    with pytest.raises(ValueError, match="garbage.pcd: "):
        pcl_terrain.load(str(bad))
    with pytest.raises(ValueError, match="nope.pcd: "):
        pcl_terrain.load(str(tmp_path / "nope.pcd"))
