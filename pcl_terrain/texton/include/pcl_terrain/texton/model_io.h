#pragma once
/// \file model_io.h
/// \brief A trained texton model (settings, dictionaries, classifier) as one JSON file, and the
/// file handling shared with the TextonBoost model (textonboost_io.h).

#include <pcl_terrain/texton/texton_classifier.h>

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <cstddef>
#include <string>

namespace pcl_terrain::texton {

/// \brief Format version written by saveModel; loadModel reads this and version 1 (issue 7's
/// gray 1-NN models), and refuses any other.
constexpr int kModelVersion = 2;
/// \brief The "format" field of a texton model file.
constexpr const char* kTextonModelFormat = "pcl_terrain_texton_model";

/// \brief Largest model file read [bytes] (512 MiB: a TextonBoost model of 5000 rounds is tens of
/// MB).
constexpr std::size_t kMaxModelFileBytes = std::size_t{512} << 20;

/// \brief A model file that cannot be used; what() names the file and the reason.
class ModelError : public std::runtime_error {
 public:
  /// \brief Error for file path with a reason.
  ModelError(const std::string& path, const std::string& reason)
      : std::runtime_error(path + ": " + reason) {}
};

/// \brief Writes j to path through a temporary file and a rename
/// (pcl_terrain::io::writeFileAtomically), so that a reader never sees half a model. \throws
/// ModelError naming the file and the reason.
void writeModelJson(const std::string& path, const nlohmann::json& j);
/// \brief Reads a JSON object from path. \throws ModelError for a missing, truncated or corrupt
/// file.
nlohmann::json readModelJson(const std::string& path);
/// \brief The "format" field of a model file ("" when it has none).
/// \throws ModelError as readModelJson.
std::string modelFormat(const std::string& path);

/// \brief Writes the trained classifier. JSON because the model is small (dictionaries of k x
/// dims values, SVM weights or reference features) and readable; floats are printed with
/// round-trip precision, so a loaded model classifies exactly as the saved one.
/// tool: free-form settings of the program that made the model (input scaling, tiling), stored
/// under "tool" and returned by loadModel so that classification prepares inputs the same way.
/// \throws ModelError on failure (the file is then left as it was).
void saveModel(const TextonClassifier& classifier, const std::string& path,
               const nlohmann::json& tool = {});

/// \brief Reads a model written by saveModel (version 2) or by issue 7's tool (version 1).
/// \throws ModelError for a missing, truncated or corrupt file, another format or version, or
/// arrays whose sizes disagree.
TextonClassifier loadModel(const std::string& path, nlohmann::json* tool = nullptr);

}  // namespace pcl_terrain::texton
