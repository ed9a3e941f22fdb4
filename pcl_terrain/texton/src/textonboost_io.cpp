#include <pcl_terrain/texton/textonboost_io.h>

#include <pcl_terrain/common/json_number.h>

namespace pcl_terrain::texton {

void saveTextonBoost(const TextonBoostClassifier& c, const std::string& path,
                     const nlohmann::json& tool) {
  if (!c.trained()) throw ModelError(path, "classifier is not trained");
  nlohmann::json j;
  j["format"] = kTextonBoostModelFormat;
  j["version"] = kTextonBoostModelVersion;
  j["params"] = c.settings();
  j["classes"] = c.classes();
  j["mean"] = c.responseMean();
  j["scale"] = c.responseScale();
  j["textons"] = c.dictionary().centres();
  j["features"] = nlohmann::json::array();
  for (const auto& f : c.features()) j["features"].push_back({f.texton, f.x0, f.y0, f.x1, f.y1});
  j["learners"] = nlohmann::json::array();
  for (const auto& l : c.learners())
    j["learners"].push_back({{"feature", l.feature},
                             {"threshold", l.threshold},
                             {"a", l.a},
                             {"b", l.b},
                             {"shared", l.shared},
                             {"k", l.k}});
  if (!tool.is_null()) j["tool"] = tool;
  writeModelJson(path, j);
}

TextonBoostClassifier loadTextonBoost(const std::string& path, nlohmann::json* tool) {
  const nlohmann::json j = readModelJson(path);
  try {
    if (j.value("format", std::string()) != kTextonBoostModelFormat)
      throw ModelError(path, "not a pcl_terrain TextonBoost model");
    const int version = io::jsonNumber<int>(j.at("version"), "version");
    if (version != kTextonBoostModelVersion)
      throw ModelError(path, "TextonBoost model version " + std::to_string(version) +
                                 ", this build reads version " +
                                 std::to_string(kTextonBoostModelVersion));
    TextonBoostSettings p;
    from_json(j.at("params"), p);
    TextonBoostClassifier c(p);
    TextonDictionary d;
    auto centres = j.at("textons").get<std::vector<float>>();
    if (centres.empty() || centres.size() % 17 != 0)
      throw std::invalid_argument("texton array is not k x 17");
    d.setCentres(std::move(centres), 17);
    std::vector<TextureLayoutFeature> features;
    for (const auto& f : j.at("features")) {
      const auto v = f.get<std::vector<int>>();
      if (v.size() != 5) throw std::invalid_argument("a feature needs texton, x0, y0, x1, y1");
      features.push_back({v[0], v[1], v[2], v[3], v[4]});
    }
    std::vector<WeakLearner> learners;
    for (const auto& l : j.at("learners")) {
      WeakLearner h;
      l.at("feature").get_to(h.feature);
      l.at("threshold").get_to(h.threshold);
      l.at("a").get_to(h.a);
      l.at("b").get_to(h.b);
      l.at("shared").get_to(h.shared);
      l.at("k").get_to(h.k);
      learners.push_back(std::move(h));
    }
    c.setModel(j.at("classes").get<std::vector<std::string>>(),
               j.at("mean").get<std::vector<float>>(), j.at("scale").get<std::vector<float>>(),
               std::move(d), std::move(features), std::move(learners));
    if (tool) *tool = j.value("tool", nlohmann::json::object());
    return c;
  } catch (const ModelError&) {
    throw;
  } catch (const std::exception& e) {
    throw ModelError(path, std::string("invalid TextonBoost model contents (") + e.what() + ")");
  }
}

}  // namespace pcl_terrain::texton
