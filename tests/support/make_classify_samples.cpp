// Writes the bundled samples/classify/*.pcd: one SR-3000-like frame (176x144, sensor frame, 0.5 m
// up, pitched 20 deg down, 1 cm noise at 1 m) per terrain class. Deterministic: re-running it
// reproduces the committed files. Usage: make_classify_samples OUT_DIR
#include "support/synthetic_clouds.h"

#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <string>

using namespace pcl_terrain::synthetic;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  SensorSpec sensor;
  sensor.noise_sigma = 0.01;
  const struct {
    const char* name;
    HeightField scene;
  } samples[] = {
      {"floor", floorScene(0.5f)},
      {"ramp", rampScene(0.5f, 0.3f, 18.f)},
      {"plateau", stepScene(0.5f, 0.7f, 0.1f)},
      {"canyon", stepScene(0.5f, 0.7f, -0.3f)},
      {"obstacle", wallScene(0.5f, 0.8f)},
  };
  for (const auto& s : samples) {
    const auto cloud = renderHeightField(s.scene, sensor, 7, /*sensor_frame=*/true);
    const std::string path = dir + "/" + s.name + ".pcd";
    if (pcl::io::savePCDFileBinaryCompressed(path, cloud) != 0) {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
      return 1;
    }
  }
  return 0;
}
