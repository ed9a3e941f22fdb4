#pragma once
/// \file textonboost_io.h
/// \brief A trained TextonBoost classifier as one JSON file (written atomically, as model_io.h
/// does).

#include <pcl_terrain/texton/model_io.h>
#include <pcl_terrain/texton/textonboost.h>

#include <nlohmann/json.hpp>

#include <string>

namespace pcl_terrain::texton {

/// \brief The "format" field of a TextonBoost model file.
constexpr const char* kTextonBoostModelFormat = "pcl_terrain_textonboost_model";
/// \brief Version written by saveTextonBoost; loadTextonBoost refuses any other.
constexpr int kTextonBoostModelVersion = 1;

/// \brief Writes the trained classifier (settings, whitening, textons, used features, learners);
/// floats round-trip exactly. tool: the writing program's settings, returned by loadTextonBoost.
/// \throws ModelError on failure (the file is then left as it was).
void saveTextonBoost(const TextonBoostClassifier& classifier, const std::string& path,
                     const nlohmann::json& tool = {});

/// \brief Reads a model written by saveTextonBoost.
/// \throws ModelError for a missing, truncated or foreign file, another version or inconsistent
/// arrays.
TextonBoostClassifier loadTextonBoost(const std::string& path, nlohmann::json* tool = nullptr);

}  // namespace pcl_terrain::texton
