// The JSON inputs of the tools, selected by FUZZ_TARGET: rule files, detector sets, the map's side
// files, eval manifests and classify records, dataset specs.
#include "fuzz_input.h"

#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/hough/classification_record.h>

#if FUZZ_TARGET_RULES || FUZZ_TARGET_DETECTORS
#include <pcl_terrain/driving/detector_set.h>
#include <pcl_terrain/driving/ripple_down_rules.h>
#endif
#if FUZZ_TARGET_SIDE_FILES
#include "operator_files.h"
#endif
#if FUZZ_TARGET_MANIFEST
#include "manifest.h"
#endif
#if FUZZ_TARGET_DATASET_SPEC
#include "dataset_spec.h"
#endif

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = pcl_terrain::fuzz::inputFile(data, size, ".json");
  try {
#if FUZZ_TARGET_RULES
    pcl_terrain::RippleDownRules::load(path);
#elif FUZZ_TARGET_DETECTORS
    pcl_terrain::DetectorSet::load(path);
#elif FUZZ_TARGET_SIDE_FILES
    pcl_terrain::apps::readAttitudeFile(path);
    pcl_terrain::apps::readOdometryFile(path);
    pcl_terrain::apps::readTrainFile(path);
#elif FUZZ_TARGET_MANIFEST
    std::vector<pcl_terrain::apps::InputError> errors;
    std::vector<pcl_terrain::apps::Record> records = pcl_terrain::apps::readManifest(path, errors);
    pcl_terrain::apps::readClassifierResults(path, records, errors);
#elif FUZZ_TARGET_DATASET_SPEC
    std::uint64_t seed = 0;
    pcl_terrain::apps::parseDatasetSpec(
        pcl_terrain::io::parseJson(std::string(reinterpret_cast<const char*>(data), size)), 0.01,
        seed);
#elif FUZZ_TARGET_CLASSIFY_RECORD
    pcl_terrain::fromClassifyRecord(
        pcl_terrain::io::parseJson(std::string(reinterpret_cast<const char*>(data), size)));
#endif
  } catch (const std::exception&) {
    // Refusing the input with a message is the expected outcome; a crash or a hang is the finding.
  }
  (void)path;
  return 0;
}
