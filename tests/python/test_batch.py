"""The Dask example and the Slurm shard arithmetic."""
import json
import os
import shutil
import subprocess
import sys

import pytest

import pcl_terrain
from conftest import SOURCE, run_json, tool, without_times

EXAMPLE = SOURCE / "samples" / "batch" / "dask_classify.py"


def test_shards_cover_every_file_once():
    files = [f"f{i:03d}.pcd" for i in range(23)]
    for n in (1, 2, 3, 7, 23, 30):
        parts = [pcl_terrain.shard(files, f"{k}/{n}") for k in range(n)]
        assert sorted(sum(parts, [])) == files  # the union is everything, each file once
        assert max(map(len, parts)) - min(map(len, parts)) <= 1  # balanced
    for bad in ("3/3", "-1/2", "a/b", "1"):
        try:
            pcl_terrain.shard(files, bad)
        except ValueError as e:
            assert "k/N" in str(e)
        else:
            raise AssertionError(bad)


def test_sbatch_script_feeds_the_array_index_to_shard(tmp_path, samples):
    # The script as Slurm would run it, with the array variables set and the tool on PATH.
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    os.symlink(tool("pcl_terrain_classify"), bin_dir / "pcl_terrain_classify")
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}", SLURM_ARRAY_TASK_COUNT="2")
    lines = []
    for k in ("0", "1"):
        env["SLURM_ARRAY_TASK_ID"] = k
        subprocess.run(["bash", str(SOURCE / "samples" / "batch" / "classify_array.sbatch"), str(samples / "classify"),
                        "--sensor-pitch", "20"], cwd=tmp_path, env=env, check=True)
        lines += (tmp_path / f"results_{k}.jsonl").read_text().splitlines()
    files = sorted(json.loads(line)["file"] for line in lines)
    assert files == sorted(str(p) for p in (samples / "classify").glob("*.pcd"))


@pytest.mark.parametrize("mode", [[], ["--processes", "--chunk", "2"]],
                         ids=["2 threads, default chunks", "2 processes, 2 files a task"])
def test_dask_example_equals_the_tool_on_a_local_cluster(tmp_path, samples, mode):
    data = tmp_path / "scans"
    shutil.copytree(samples / "classify", data)
    (data / "broken.pcd").write_text("not a cloud\n")
    out = tmp_path / "dask.jsonl"
    done = subprocess.run([sys.executable, str(EXAMPLE), "--workers", "2", *mode,
                           "--option", "sensor_pitch=20", str(data), "-o", str(out)], capture_output=True, text=True, check=False)
    assert done.returncode == 1, done.stderr  # the broken file is reported, the rest classified
    got = [json.loads(line) for line in out.read_text().splitlines()]
    expected, code = run_json([tool("pcl_terrain_classify"), "--json", "--sensor-pitch", "20", str(data)])
    assert code == 1
    assert [without_times(r) for r in got] == [without_times(r) for r in expected]
    assert sum(r["status"] == "error" for r in got) == 1


def test_dask_example_refuses_bad_options(tmp_path, samples):
    done = subprocess.run([sys.executable, str(EXAMPLE), "--option", "sensor_pich=20", str(samples / "classify")],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 2 and "sensor_pich" in done.stderr
