#pragma once
// Inputs the tool tests share.
#include <string>

namespace pcl_terrain::test {

/// Writes a binary PCD of an SR-3000 frame (sensor frame, 0.75 m up, 40 deg down) of a stepfield
/// 0.3 m ahead, fixed seeds: a cloud on which every cloud tool has work to do.
void writeStepfieldFrame(const std::string& path);

/// Two classes of two 64 x 64 noise photos (dir/a/0.png, dir/a/1.png, dir/b/...; class a darker,
/// fixed seed) and a texton model trained on them into \a model: enough for texton classify to
/// classify with. Returns the trainer's exit code; texton's tests only (PCL_TERRAIN_TEXTON_TOOL).
int writeTinyTextonModel(const std::string& dir, const std::string& model, unsigned seed);

}  // namespace pcl_terrain::test
