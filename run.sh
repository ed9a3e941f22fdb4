#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds the tools and
# classifies every bundled sample (samples/classify: SR-3000-like frames, sensor 0.5 m up,
# pitched 20 deg down) and runs the bundled stepfield drive (samples/map) through pcl_terrain_map.
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup.sh
targets=(pcl_terrain_classify pcl_terrain_map)
# The Python module too, where pybind11 was found (docs/PYTHON.md).
if cmake --build build --target help | grep -q "_pcl_terrain$"; then targets+=(_pcl_terrain); fi
cmake --build build -j "$(nproc)" --target "${targets[@]}"
echo
echo "== pcl_terrain_classify on samples/classify (sensor 0.5 m up, pitched 20 deg down, 9 deg bins)"
build/apps/pcl_terrain_classify/pcl_terrain_classify --sensor-height 0.5 --sensor-pitch 20 samples/classify
echo
echo "== pcl_terrain_map on samples/map (a drive onto a stepfield: sensor 0.75 m up, pitched 40 deg down)"
build/apps/pcl_terrain_map/pcl_terrain_map --sensor-height 0.75 --sensor-pitch 40 samples/map
if [ -f build/python/pcl_terrain/__init__.py ]; then
  echo
  echo "== the Python module on samples/classify/ramp.pcd (PYTHONPATH=build/python)"
  PYTHONPATH=build/python /usr/bin/python3 -c "import pcl_terrain; r = pcl_terrain.classify(pcl_terrain.load('samples/classify/ramp.pcd'), sensor_pitch=20); print('ramp.pcd:', r['class'], 'passable' if r['passable'] else 'blocked')"
fi
