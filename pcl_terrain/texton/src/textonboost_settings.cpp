#include <pcl_terrain/texton/textonboost_settings.h>

#include <pcl_terrain/common/json_number.h>

#include <stdexcept>
#include <string>

namespace pcl_terrain::texton {
namespace {

void atLeast(int v, int lo, const char* name) {
  if (v < lo)
    throw std::invalid_argument(std::string("textonboost ") + name +
                                " must be >= " + std::to_string(lo));
}

}  // namespace

void TextonBoostSettings::validate() const {
  atLeast(max_side, 16, "max_side");
  atLeast(textons, 2, "textons");
  atLeast(samples_per_image, 1, "samples_per_image");
  atLeast(kmeans_iterations, 1, "kmeans_iterations");
  atLeast(rounds, 1, "rounds");
  atLeast(pool, 1, "pool");
  atLeast(candidates, 1, "candidates");
  atLeast(levels, 2, "levels");
  if (levels > 256)
    throw std::invalid_argument("textonboost levels must be <= 256 (one byte per value)");
  atLeast(box, 1, "box");
  atLeast(train_stride, 1, "train_stride");
  atLeast(test_stride, 1, "test_stride");
}

void to_json(nlohmann::json& j, const TextonBoostSettings& p) {
  j = {{"max_side", p.max_side},
       {"textons", p.textons},
       {"samples_per_image", p.samples_per_image},
       {"kmeans_iterations", p.kmeans_iterations},
       {"rounds", p.rounds},
       {"pool", p.pool},
       {"candidates", p.candidates},
       {"levels", p.levels},
       {"box", p.box},
       {"train_stride", p.train_stride},
       {"test_stride", p.test_stride},
       {"seed", p.seed}};
}

void from_json(const nlohmann::json& j, TextonBoostSettings& p) {
  for (auto [name, field] : {std::pair<const char*, int*>{"max_side", &p.max_side},
                             {"textons", &p.textons},
                             {"samples_per_image", &p.samples_per_image},
                             {"kmeans_iterations", &p.kmeans_iterations},
                             {"rounds", &p.rounds},
                             {"pool", &p.pool},
                             {"candidates", &p.candidates},
                             {"levels", &p.levels},
                             {"box", &p.box},
                             {"train_stride", &p.train_stride},
                             {"test_stride", &p.test_stride}})
    io::readField(j, name, *field);
  io::readField(j, "seed", p.seed);
  p.validate();
}

}  // namespace pcl_terrain::texton
