// What each tool loads before it does anything (issue 28): the shared libraries the dynamic loader
// maps at start-up, read with ldd. GDAL (some 110 libraries) is loaded only when a GeoTIFF is
// read or written, pcl_io (VTK, OpenNI, libpcap) never, and VTK only by the picture plugins, when
// a picture is asked for. PCL's algorithm libraries (filters, sample_consensus, search, kdtree,
// octree, segmentation, features, ml: 46,000 relocations that Debian's BIND_NOW resolves before
// main) only by eval, whose RANSAC baseline is PCL's SACSegmentation.
#include "tool_runner.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

using namespace pcl_terrain::test;

namespace {

struct StartupCase {
  std::string tool;
  bool may_load_vtk;             // any libvtk* at all
  bool may_load_vtk_rendering;   // libvtkRendering*, libGL, libX11
  bool may_load_pcl_algorithms;  // libpcl_* but for libpcl_common
};

void PrintTo(const StartupCase& c, std::ostream* os) {
  *os << c.tool;
}

/// \brief The start-up libraries of a tool binary, one soname per entry.
std::vector<std::string> startupLibraries(const std::string& binary) {
  const ToolRun r = runTool("ldd", {binary});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> names;
  for (const std::string& line : r.outLines()) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    names.push_back(line.substr(start, line.find_first_of(" \t", start) - start));
  }
  return names;
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

class ToolStartup : public ::testing::TestWithParam<StartupCase> {};

TEST_P(ToolStartup, LoadsOnlyWhatEveryRunNeeds) {
  const StartupCase& c = GetParam();
  const std::string binary = toolPath(c.tool);
  if (binary.empty()) GTEST_SKIP() << c.tool << " is not built";
  const std::vector<std::string> libraries = startupLibraries(binary);
  ASSERT_GT(libraries.size(), 3u) << "ldd listed nothing for " << binary;
  for (const std::string& lib : libraries) {
    EXPECT_FALSE(startsWith(lib, "libgdal")) << c.tool << " loads " << lib << " at start-up";
    EXPECT_FALSE(startsWith(lib, "libpcl_io")) << c.tool << " loads " << lib;
    EXPECT_FALSE(startsWith(lib, "libOpenNI")) << c.tool << " loads " << lib;
    if (!c.may_load_vtk) {
      EXPECT_FALSE(startsWith(lib, "libvtk")) << c.tool << " loads " << lib;
    }
    if (!c.may_load_pcl_algorithms && startsWith(lib, "libpcl_") &&
        !startsWith(lib, "libpcl_terrain")) {
      EXPECT_TRUE(startsWith(lib, "libpcl_common")) << c.tool << " loads " << lib;
    }
    if (!c.may_load_vtk_rendering) {
      EXPECT_FALSE(startsWith(lib, "libvtkRendering")) << c.tool << " loads " << lib;
      EXPECT_FALSE(startsWith(lib, "libGL")) << c.tool << " loads " << lib;
      EXPECT_FALSE(startsWith(lib, "libX11")) << c.tool << " loads " << lib;
    }
  }
}

// The ground, map and stepfield tools draw their optional pictures through plugins loaded on
// demand; pcl_terrain_render, whose every run draws, loads its plugin for the first input, so its
// --help and --version load no VTK either.
INSTANTIATE_TEST_SUITE_P(EveryTool, ToolStartup,
                         ::testing::Values(StartupCase{"pcl_terrain_classify", false, false, false},
                                           StartupCase{"pcl_terrain_simulate", false, false, false},
                                           StartupCase{"pcl_terrain_eval", false, false, false},
                                           StartupCase{"pcl_terrain_texton", false, false, false},
                                           StartupCase{"pcl_terrain_ground", false, false, false},
                                           StartupCase{"pcl_terrain_map", false, false, false},
                                           StartupCase{"pcl_terrain_stepfield", false, false,
                                                       false},
                                           StartupCase{"pcl_terrain_render", false, false, false}),
                         [](const auto& info) { return info.param.tool.substr(12); });

}  // namespace
