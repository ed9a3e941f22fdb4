"""The module as a Python user meets it: its public names, path arguments, plain lists (issue 26)."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pcl_terrain


def test_dir_and_star_import_show_the_api_alone():
    public = [name for name in dir(pcl_terrain) if not name.startswith("_")]
    for helper in ("Any", "Dict", "Optional", "dataclass", "field"):
        assert helper not in public
    assert sorted(set(pcl_terrain.__all__) - {"__version__"}) == sorted(public)
    namespace = {}
    exec("from pcl_terrain import *", namespace)
    assert {"classify", "ground", "load", "Classification", "TextonClassifier"} <= set(namespace)


def test_paths_may_be_pathlib(samples, tmp_path):
    ramp = samples / "classify" / "ramp.pcd"
    assert isinstance(ramp, Path)
    np.testing.assert_array_equal(pcl_terrain.load(ramp), pcl_terrain.load(str(ramp)))
    assert '"class":"ramp"' in pcl_terrain.classify_file(ramp, sensor_pitch=20).replace(" ", "")
    files, errors = pcl_terrain.expand_inputs([samples / "classify"])
    assert errors == []
    assert files == sorted(files) and any(f.endswith("ramp.pcd") for f in files)
    assert pcl_terrain.shard([Path("a"), Path("b"), Path("c")], "1/2") == ["b"]


def test_expand_inputs_takes_every_format_the_loader_reads(tmp_path):
    for name in ("a.las", "b.pcd", "c.npy", "d.txt"):
        (tmp_path / name).write_bytes(b"x")
    files, _ = pcl_terrain.expand_inputs([tmp_path])
    assert [Path(f).name for f in files] == ["a.las", "b.pcd", "c.npy"]


def test_a_missing_path_names_itself(tmp_path):
    missing = tmp_path / "no_such.pcd"
    with pytest.raises(ValueError, match="no_such.pcd"):
        pcl_terrain.load(missing)


def test_plain_lists_are_arrays():
    floor = [[0.5 + 0.05 * i, -1.0 + 0.05 * j, -0.5] for i in range(40) for j in range(40)]
    from_list = pcl_terrain.classify(floor, sensor_height=0.5)
    from_array = pcl_terrain.classify(np.asarray(floor, dtype=np.float32), sensor_height=0.5)
    assert from_list["class"] == from_array["class"] == "floor"
    assert from_list["points"] == 1600
