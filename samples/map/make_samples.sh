#!/usr/bin/env bash
# Regenerates samples/map (deterministic): a robot drives 0.1 m and turns 1 deg per frame towards
# and onto the NIST-style stepfield of seed 3 (90 mm posts), SR-3000 mounted 0.75 m up, pitched
# 40 deg down; frames in the sensor frame, each with its sidecar (true pose under "pose").
# Usage: samples/map/make_samples.sh [path/to/pcl_terrain_simulate]
set -euo pipefail
cd "$(dirname "$0")"
sim="${1:-../../build/apps/pcl_terrain_simulate/pcl_terrain_simulate}"
for i in 0 1 2 3 4 5; do
  "$sim" --scene stepfield --seed 3 --sensor sr3000 --x "0.$i" --yaw "$i" --frame sensor \
         --sensor-height 0.75 --sensor-pitch 40 -o "frame_0$i.pcd" -q
done
