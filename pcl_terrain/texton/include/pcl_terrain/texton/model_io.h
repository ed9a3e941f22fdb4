#pragma once
/// \file model_io.h
/// \brief A trained texton model (settings, textons, training histograms, labels) as one JSON file.

#include <pcl_terrain/texton/texton_classifier.h>

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace pcl_terrain::texton {

/// \brief Format version written by saveModel; loadModel refuses any other.
constexpr int kModelVersion = 1;

/// \brief A model file that cannot be used; what() names the file and the reason.
class ModelError : public std::runtime_error {
 public:
  /// \brief Error for file path with a reason.
  ModelError(const std::string& path, const std::string& reason) : std::runtime_error(path + ": " + reason) {}
};

/// \brief Writes the trained classifier. JSON because the model is small (k x dims textons,
/// one k-bin histogram per sample) and readable; floats are printed with round-trip precision,
/// so a loaded model classifies exactly as the saved one. \throws ModelError on failure.
/// tool: free-form settings of the program that made the model (input scaling, tiling), stored
/// under "tool" and returned by loadModel so that classification prepares inputs the same way.
void saveModel(const TextonClassifier& classifier, const std::string& path, const nlohmann::json& tool = {});

/// \brief Reads a model written by saveModel.
/// \throws ModelError for a missing, truncated or corrupt file, another format or version, or
/// arrays whose sizes disagree.
TextonClassifier loadModel(const std::string& path, nlohmann::json* tool = nullptr);

}  // namespace pcl_terrain::texton
