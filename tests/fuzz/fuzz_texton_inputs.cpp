// The texton tool's inputs, selected by FUZZ_TARGET: photos (PNG and JPEG through the header checks
// and libpng/libjpeg on the same bytes, then the gray conversion) and model files (texton and
// TextonBoost).
#include "fuzz_input.h"

#if FUZZ_TARGET_IMAGE
#include <pcl_terrain/texton/image_io.h>
#else
#include <pcl_terrain/texton/model_io.h>
#include <pcl_terrain/texton/textonboost_io.h>
#endif

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#if FUZZ_TARGET_IMAGE
  // The decoder is chosen by the magic bytes, so one extension serves PNG and JPEG.
  const std::string path = pcl_terrain::fuzz::inputFile(data, size, ".png");
  try {
    const pcl_terrain::texton::ColourImage image = pcl_terrain::texton::loadColourImage(path);
    volatile float sink = image.rgb[0].data.empty() ? 0.f : image.rgb[0].data.front();
    (void)sink;
  } catch (const std::exception&) {
    // A named refusal is the expected outcome for most inputs; crashes and leaks are the findings.
  }
#else
  const std::string path = pcl_terrain::fuzz::inputFile(data, size, ".json");
  try {
    pcl_terrain::texton::loadModel(path);
  } catch (const std::exception&) {
  }
  try {
    pcl_terrain::texton::loadTextonBoost(path, nullptr);
  } catch (const std::exception&) {
  }
#endif
  return 0;
}
