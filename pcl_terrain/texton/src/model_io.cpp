#include <pcl_terrain/texton/model_io.h>

#include <nlohmann/json.hpp>

#include <fstream>

namespace pcl_terrain::texton {
namespace {
constexpr const char* kFormat = "pcl_terrain_texton_model";
}

void saveModel(const TextonClassifier& c, const std::string& path, const nlohmann::json& tool) {
  if (!c.trained()) throw ModelError(path, "classifier is not trained");
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kModelVersion;
  j["params"] = c.params();
  j["dims"] = c.dictionary().dims();
  j["textons"] = c.dictionary().centres();
  j["labels"] = c.trainingLabels();
  j["histograms"] = c.trainingHistograms();
  if (!tool.is_null()) j["tool"] = tool;
  std::ofstream out(path);
  if (!out) throw ModelError(path, "cannot open for writing");
  out << j.dump() << '\n';
  if (!out) throw ModelError(path, "write failed");
}

TextonClassifier loadModel(const std::string& path, nlohmann::json* tool) {
  std::ifstream in(path);
  if (!in) throw ModelError(path, "cannot open model file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw ModelError(path, std::string("truncated or corrupt model file (") + e.what() + ")");
  }
  try {
    if (!j.is_object() || j.value("format", std::string()) != kFormat)
      throw ModelError(path, "not a pcl_terrain texton model");
    const int version = j.at("version").get<int>();
    if (version != kModelVersion)
      throw ModelError(path, "model format version " + std::to_string(version) + ", this build reads version " +
                                 std::to_string(kModelVersion));
    TextonClassifier c(j.at("params").get<TextonParams>());
    c.setModel(j.at("textons").get<std::vector<float>>(), j.at("dims").get<int>(),
               j.at("histograms").get<std::vector<std::vector<float>>>(), j.at("labels").get<std::vector<std::string>>());
    if (tool) *tool = j.value("tool", nlohmann::json::object());
    return c;
  } catch (const ModelError&) {
    throw;
  } catch (const std::exception& e) {
    throw ModelError(path, std::string("invalid model contents (") + e.what() + ")");
  }
}

}  // namespace pcl_terrain::texton
