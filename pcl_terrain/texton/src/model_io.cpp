#include <pcl_terrain/texton/model_io.h>

#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/common/json_number.h>
#include <pcl_terrain/common/text_file.h>

#include <pcl_terrain/common/cloud_io.h>

#include <algorithm>
#include <fstream>

namespace pcl_terrain::texton {
namespace {

nlohmann::json dictionaryJson(const TextonDictionary& d) {
  return {{"dims", d.dims()}, {"centres", d.centres()}};
}

TextonDictionary dictionaryFromJson(const nlohmann::json& j) {
  TextonDictionary d;
  const int dims = io::jsonNumber<int>(j.at("dims"), "dims");
  auto c = j.at("centres").get<std::vector<float>>();
  if (dims < 1 || c.empty() || c.size() % dims != 0)
    throw std::invalid_argument("texton array size is not k * dims");
  d.setCentres(std::move(c), dims);
  return d;
}

// Version 1 (issue 7): one gray dictionary and the training histograms of a 1-NN classifier.
TextonClassifier fromVersion1(const nlohmann::json& j) {
  TextonSettings p = TextonSettings::grayHistogram();
  from_json(j.at("params"),
            p);  // version-1 fields only: the colour, VLAD and SVM fields keep the gray values
  TextonClassifier c(p);
  nlohmann::json dict{{"dims", j.at("dims")}, {"centres", j.at("textons")}};
  std::vector<TextonDictionary> texture{dictionaryFromJson(dict)};
  auto histograms = j.at("histograms").get<std::vector<std::vector<float>>>();
  auto labels = j.at("labels").get<std::vector<std::string>>();
  std::vector<std::string> classes(labels);
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  const int k = texture[0].size();
  FeatureClassifier fc;
  fc.setModel(classifierSettings(p), k, k, classes, std::move(histograms), std::move(labels), {});
  c.setModel(std::move(texture), TextonDictionary(), std::move(fc));
  return c;
}

}  // namespace

void writeModelJson(const std::string& path, const nlohmann::json& j) {
  std::string error;
  const bool ok = io::writeFileAtomically(
      path,
      [&](const std::string& tmp) {
        std::ofstream out(tmp);
        out << j.dump() << '\n';
        out.close();  // the buffer reaches the disk here: ENOSPC shows now
        return !out.fail();
      },
      error);
  if (!ok) throw ModelError(path, "cannot write model (" + error + ")");
}

nlohmann::json readModelJson(const std::string& path) {
  // The toolkit's one safe JSON input: regular files only (a FIFO blocked forever), a size limit,
  // bounded nesting (a deeply nested file overflowed the stack), no repeated keys.
  std::string text, error;
  if (!io::readTextFile(path, text, error, kMaxModelFileBytes))
    throw ModelError(path, "cannot read model file: " + error);
  nlohmann::json j;
  try {
    j = io::parseJson(text);
  } catch (const io::JsonInputError& e) {
    throw ModelError(path, std::string("truncated or corrupt model file (") + e.what() + ")");
  }
  if (!j.is_object()) throw ModelError(path, "not a pcl_terrain model (no JSON object)");
  return j;
}

std::string modelFormat(const std::string& path) {
  const nlohmann::json j = readModelJson(path);
  return j.contains("format") && j.at("format").is_string() ? j.at("format").get<std::string>()
                                                            : std::string();
}

void saveModel(const TextonClassifier& c, const std::string& path, const nlohmann::json& tool) {
  if (!c.trained()) throw ModelError(path, "classifier is not trained");
  const FeatureClassifier& fc = c.classifier();
  nlohmann::json j;
  j["format"] = kTextonModelFormat;
  j["version"] = kModelVersion;
  j["params"] = c.settings();
  j["textons"] = nlohmann::json::array();
  for (const auto& d : c.features().textureDictionaries())
    j["textons"].push_back(dictionaryJson(d));
  j["colour_textons"] = c.settings().usesColour() ? dictionaryJson(c.features().colourDictionary())
                                                  : nlohmann::json();
  j["classifier"] = {{"feature_dims", fc.featureDims()},
                     {"histogram_dims", fc.histogramDims()},
                     {"classes", fc.classes()},
                     {"references", fc.references()},
                     {"reference_labels", fc.referenceLabels()},
                     {"svm_weights", fc.svm().weights()}};
  if (!tool.is_null()) j["tool"] = tool;
  writeModelJson(path, j);
}

TextonClassifier loadModel(const std::string& path, nlohmann::json* tool) {
  const nlohmann::json j = readModelJson(path);
  try {
    if (j.value("format", std::string()) != kTextonModelFormat)
      throw ModelError(path, "not a pcl_terrain texton model");
    const int version = io::jsonNumber<int>(j.at("version"), "version");
    if (version != kModelVersion && version != 1)
      throw ModelError(path, "model format version " + std::to_string(version) +
                                 ", this build reads versions 1 and " +
                                 std::to_string(kModelVersion));
    if (tool) *tool = j.value("tool", nlohmann::json::object());
    if (version == 1) return fromVersion1(j);
    TextonSettings p;
    from_json(j.at("params"), p);
    TextonClassifier c(p);
    std::vector<TextonDictionary> texture;
    for (const auto& d : j.at("textons")) texture.push_back(dictionaryFromJson(d));
    TextonDictionary colour;
    if (!j.at("colour_textons").is_null()) colour = dictionaryFromJson(j.at("colour_textons"));
    const nlohmann::json& cj = j.at("classifier");
    FeatureClassifier fc;
    fc.setModel(classifierSettings(p), io::jsonNumber<int>(cj.at("feature_dims"), "feature_dims"),
                io::jsonNumber<int>(cj.at("histogram_dims"), "histogram_dims"),
                cj.at("classes").get<std::vector<std::string>>(),
                cj.at("references").get<std::vector<std::vector<float>>>(),
                cj.at("reference_labels").get<std::vector<std::string>>(),
                cj.at("svm_weights").get<std::vector<std::vector<float>>>());
    c.setModel(std::move(texture), std::move(colour), std::move(fc));
    return c;
  } catch (const ModelError&) {
    throw;
  } catch (const std::exception& e) {
    throw ModelError(path, std::string("invalid model contents (") + e.what() + ")");
  }
}

}  // namespace pcl_terrain::texton
