#pragma once
// Inputs the tool tests share.
#include <string>

namespace pcl_terrain::test {

/// Writes a binary PCD of an SR-3000 frame (sensor frame, 0.75 m up, 40 deg down) of a stepfield
/// 0.3 m ahead, fixed seeds: a cloud on which every cloud tool has work to do.
void writeStepfieldFrame(const std::string& path);

}  // namespace pcl_terrain::test
