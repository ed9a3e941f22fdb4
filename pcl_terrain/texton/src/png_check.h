#pragma once
// Structural PNG validation before VTK sees the file. Why: VTK 9.1's vtkPNGReader installs no
// libpng error handler on every path, so a corrupt or truncated PNG makes libpng abort() the
// whole process. Checking the chunk CRCs and inflating the image data here turns those files
// into an ImageError that names the file, and the batch carries on.
#include <string>

namespace pcl_terrain::texton::detail {

/// Header facts read while validating.
struct PngInfo {
  int width = 0, height = 0, bit_depth = 0, colour_type = 0;
};

/// Empty string when the PNG at path is structurally sound (signature, IHDR first, every chunk's
/// CRC, IEND present, IDAT stream inflates to the end), else the reason. Fills info on success.
std::string checkPng(const std::string& path, PngInfo& info);

}  // namespace pcl_terrain::texton::detail
