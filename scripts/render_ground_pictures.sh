#!/usr/bin/env bash
# Renders docs/GROUND.md's pictures of real scans into OUT_DIR (default /tmp/ground_pictures),
# from ../shared/data. The scans are third-party data under their own licences (some
# non-commercial), so neither they nor pictures made from them are kept in this repository.
# Usage: scripts/render_ground_pictures.sh [OUT_DIR]   (after building build/)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-/tmp/ground_pictures}"
data="../shared/data/pointclouds"
tool="build/apps/pcl_terrain_ground/pcl_terrain_ground"
[ -x "$tool" ] || { echo "render_ground_pictures: $tool is missing: build first" >&2; exit 1; }
[ -d "$data" ] || { echo "render_ground_pictures: $data is missing" >&2; exit 1; }
mkdir -p "$out"

"$tool" --quiet --preset indoor --grid "$out" \
  "$data/pcl_indoor_scans/room_scan1.pcd" "$data/pcl_indoor_scans/room_scan2.pcd"
"$tool" --quiet --preset indoor --camera-frame --grid "$out" \
  "$data/pcl_indoor_scans/table_scene_mug_stereo_textured.pcd"
"$tool" --quiet --grid "$out" "$data/ouster128_patchwork/000002.pcd"
"$tool" --quiet --preset survey --grid "$out" "$data/isprs_filtertest_pcd/samp11-utm.pcd"
ls "$out"/*.grid.png
