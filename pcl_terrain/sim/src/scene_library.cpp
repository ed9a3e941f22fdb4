// Registry of scene kinds and parameter parsing; the builders live in scenes_*.cpp.
#include <pcl_terrain/sim/scene_library.h>

#include "scene_builders.h"

#include <pcl_terrain/common/number_text.h>

#include <sstream>
#include <stdexcept>

namespace pcl_terrain::sim {
namespace {

const std::vector<detail::BuilderEntry>& registry() {
  static const std::vector<detail::BuilderEntry> entries = detail::allBuildersList();
  return entries;
}

double parseNumber(const std::string& scene, const std::string& key, const std::string& text) {
  const std::optional<double> v = parseFiniteNumber(text);
  if (!v)
    throw std::invalid_argument("scene '" + scene + "': parameter '" + key +
                                "' is not a number: '" + text + "'");
  return *v;
}

}  // namespace

namespace detail {

std::vector<double> parseList(const std::string& scene, const std::string& key,
                              const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parseNumber(scene, key, item));
  if (out.empty())
    throw std::invalid_argument("scene '" + scene + "': parameter '" + key + "' is an empty list");
  return out;
}

}  // namespace detail

const std::vector<SceneKind>& sceneKinds() {
  static const std::vector<SceneKind> kinds = [] {
    std::vector<SceneKind> k;
    for (const auto& e : registry()) k.push_back(e.kind);
    return k;
  }();
  return kinds;
}

Scene makeScene(const std::string& name, const std::map<std::string, std::string>& params,
                std::uint64_t seed) {
  for (const auto& e : registry()) {
    if (e.kind.name != name) continue;
    detail::Params values;
    for (const auto& p : e.kind.params)
      if (p.default_list.empty())
        values.numbers[p.name] = p.default_value;
      else
        values.lists[p.name] = detail::parseList(name, p.name, p.default_list);
    for (const auto& [key, text] : params) {
      const SceneParam* spec = nullptr;
      for (const auto& p : e.kind.params)
        if (p.name == key) spec = &p;
      if (!spec)
        throw std::invalid_argument("scene '" + name + "': unknown parameter '" + key + "'");
      if (!spec->default_list.empty()) {
        auto list = detail::parseList(name, key, text);
        for (double v : list)
          if (v < spec->min_value || v > spec->max_value)
            throw std::invalid_argument("scene '" + name + "': parameter '" + key + "' value " +
                                        text + " outside [" + std::to_string(spec->min_value) +
                                        ", " + std::to_string(spec->max_value) + "]");
        values.lists[key] = list;
        continue;
      }
      const double v = parseNumber(name, key, text);
      if (v < spec->min_value || v > spec->max_value)
        throw std::invalid_argument("scene '" + name + "': parameter '" + key + "' = " + text +
                                    " outside [" + std::to_string(spec->min_value) + ", " +
                                    std::to_string(spec->max_value) + "]");
      values.numbers[key] = v;
    }
    Scene scene = e.build(values, seed);
    scene.name = name;
    scene.params = values.numbers;
    return scene;
  }
  std::string known;
  for (const auto& e : registry()) known += (known.empty() ? "" : ", ") + e.kind.name;
  throw std::invalid_argument("unknown scene '" + name + "' (known: " + known + ")");
}

}  // namespace pcl_terrain::sim
