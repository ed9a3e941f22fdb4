#include <pcl_terrain/texton/texton_params.h>

#include <stdexcept>

namespace pcl_terrain::texton {

TextonParams TextonParams::seedRecipe() {
  TextonParams p;
  p.bank = BankType::Seed15;
  p.normalise_contrast = false;
  p.weber = false;
  p.downsample = 4.0;
  p.samples_per_image = 1000;
  p.textons = 100;
  p.textons_per_class = 0;
  p.bins = BinMode::Soft;
  p.soft_neighbours = 8;
  p.distance = DistanceType::Intersection;
  p.fusion = Fusion::Average;
  return p;
}

void TextonParams::validate() const {
  if (!(downsample >= 1.0)) throw std::invalid_argument("downsample must be >= 1");
  if (samples_per_image < 1) throw std::invalid_argument("samples_per_image must be >= 1");
  if (textons_per_class < 0) throw std::invalid_argument("textons_per_class must be >= 0");
  if (textons_per_class == 0 && textons < 2) throw std::invalid_argument("textons must be >= 2");
  if (kmeans_iterations < 1) throw std::invalid_argument("kmeans_iterations must be >= 1");
  if (soft_neighbours < 1) throw std::invalid_argument("soft_neighbours must be >= 1");
}

void to_json(nlohmann::json& j, const TextonParams& p) {
  j = {{"bank", toString(p.bank)},
       {"mr8_abs_edge", p.mr8_abs_edge},
       {"normalise_contrast", p.normalise_contrast},
       {"weber", p.weber},
       {"downsample", p.downsample},
       {"samples_per_image", p.samples_per_image},
       {"textons", p.textons},
       {"textons_per_class", p.textons_per_class},
       {"kmeans_iterations", p.kmeans_iterations},
       {"seed", p.seed},
       {"bins", toString(p.bins)},
       {"soft_neighbours", p.soft_neighbours},
       {"distance", toString(p.distance)},
       {"fusion", toString(p.fusion)}};
}

void from_json(const nlohmann::json& j, TextonParams& p) {
  if (j.contains("bank")) p.bank = bankTypeFromString(j.at("bank").get<std::string>());
  if (j.contains("mr8_abs_edge")) j.at("mr8_abs_edge").get_to(p.mr8_abs_edge);
  if (j.contains("normalise_contrast")) j.at("normalise_contrast").get_to(p.normalise_contrast);
  if (j.contains("weber")) j.at("weber").get_to(p.weber);
  if (j.contains("downsample")) j.at("downsample").get_to(p.downsample);
  if (j.contains("samples_per_image")) j.at("samples_per_image").get_to(p.samples_per_image);
  if (j.contains("textons")) j.at("textons").get_to(p.textons);
  if (j.contains("textons_per_class")) j.at("textons_per_class").get_to(p.textons_per_class);
  if (j.contains("kmeans_iterations")) j.at("kmeans_iterations").get_to(p.kmeans_iterations);
  if (j.contains("seed")) j.at("seed").get_to(p.seed);
  if (j.contains("bins")) p.bins = binModeFromString(j.at("bins").get<std::string>());
  if (j.contains("soft_neighbours")) j.at("soft_neighbours").get_to(p.soft_neighbours);
  if (j.contains("distance")) p.distance = distanceTypeFromString(j.at("distance").get<std::string>());
  if (j.contains("fusion")) p.fusion = fusionFromString(j.at("fusion").get<std::string>());
  p.validate();
}

}  // namespace pcl_terrain::texton
