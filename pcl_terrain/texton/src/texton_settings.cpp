#include <pcl_terrain/texton/texton_settings.h>

#include <pcl_terrain/common/json_number.h>

#include <cmath>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

// The fields that make a pipeline "gray histogram + 1-NN" (the seed's and issue 7's).
void grayNearestNeighbour(TextonSettings& p) {
  p.colour = ColourSpace::Gray;
  p.colour_textons = 0;
  p.vlad = false;
  p.classifier = ClassifierType::NearestNeighbour;
  p.distance = DistanceType::Intersection;
  p.scales = {1.0};
  p.patch = 0;
}

}  // namespace

TextonSettings TextonSettings::seedRecipe() {
  TextonSettings p;
  grayNearestNeighbour(p);
  p.bank = BankType::Seed15;
  p.normalise_contrast = false;
  p.weber = false;
  p.downsample = 4.0;
  p.samples_per_image = 1000;
  p.textons = 100;
  p.textons_per_class = 0;
  p.bins = BinMode::Soft;
  p.soft_neighbours = 8;
  p.fusion = Fusion::Average;
  return p;
}

TextonSettings TextonSettings::preset(TextonPreset preset) {
  switch (preset) {
    case TextonPreset::Gray:
      return grayHistogram();
    case TextonPreset::Seed:
      return seedRecipe();
    case TextonPreset::Default:
      break;
  }
  return TextonSettings();
}

TextonSettings TextonSettings::grayHistogram() {
  TextonSettings p;
  grayNearestNeighbour(p);
  p.textons = 100;
  p.bins = BinMode::Hard;
  return p;
}

void TextonSettings::validate() const {
  if (!(downsample >= 1.0)) throw std::invalid_argument("downsample must be >= 1");
  if (scales.empty()) throw std::invalid_argument("scales must hold at least one factor");
  for (double s : scales)
    if (!(s >= 1.0) || !std::isfinite(s))
      throw std::invalid_argument("scales: every factor must be finite and >= 1");
  if (colour_textons < 0) throw std::invalid_argument("colour_textons must be >= 0");
  if (usesColour() && colour_textons < 2)
    throw std::invalid_argument("colour_textons must be 0 or >= 2");
  if (!(colour_sigma >= 0.0)) throw std::invalid_argument("colour_sigma must be >= 0");
  if (!(colour_intensity_weight >= 0.0))
    throw std::invalid_argument("colour_intensity_weight must be >= 0");
  if (!(colour_weight > 0.0) || !std::isfinite(colour_weight))
    throw std::invalid_argument("colour_weight must be finite and > 0");
  if (samples_per_image < 1) throw std::invalid_argument("samples_per_image must be >= 1");
  if (textons_per_class < 0) throw std::invalid_argument("textons_per_class must be >= 0");
  if (textons_per_class == 0 && textons < 2) throw std::invalid_argument("textons must be >= 2");
  if (kmeans_iterations < 1) throw std::invalid_argument("kmeans_iterations must be >= 1");
  if (soft_neighbours < 1) throw std::invalid_argument("soft_neighbours must be >= 1");
  if (vlad && classifier != ClassifierType::Svm)
    throw std::invalid_argument(
        "vlad needs classifier svm (nn and ncm distances are defined on histograms only)");
  if (!(svm_c > 0.0) || !std::isfinite(svm_c))
    throw std::invalid_argument("svm_c must be finite and > 0");
  if (patch < 0) throw std::invalid_argument("patch must be >= 0");
  if (patch > 0 && patch < 8) throw std::invalid_argument("patch must be 0 or >= 8 px");
  if (patches_per_image < 1) throw std::invalid_argument("patches_per_image must be >= 1");
}

void to_json(nlohmann::json& j, const TextonSettings& p) {
  j = {{"bank", toString(p.bank)},
       {"mr8_abs_edge", p.mr8_abs_edge},
       {"normalise_contrast", p.normalise_contrast},
       {"weber", p.weber},
       {"downsample", p.downsample},
       {"scales", p.scales},
       {"colour", toString(p.colour)},
       {"colour_textons", p.colour_textons},
       {"colour_sigma", p.colour_sigma},
       {"colour_intensity_weight", p.colour_intensity_weight},
       {"colour_weight", p.colour_weight},
       {"samples_per_image", p.samples_per_image},
       {"textons", p.textons},
       {"textons_per_class", p.textons_per_class},
       {"kmeans_iterations", p.kmeans_iterations},
       {"seed", p.seed},
       {"bins", toString(p.bins)},
       {"soft_neighbours", p.soft_neighbours},
       {"vlad", p.vlad},
       {"classifier", toString(p.classifier)},
       {"distance", toString(p.distance)},
       {"svm_kernel", toString(p.svm_kernel)},
       {"svm_c", p.svm_c},
       {"fusion", toString(p.fusion)},
       {"patch", p.patch},
       {"patches_per_image", p.patches_per_image}};
}

void from_json(const nlohmann::json& j, TextonSettings& p) {
  if (j.contains("bank")) p.bank = fromStringOrThrow<BankType>(j.at("bank").get<std::string>());
  io::readField(j, "mr8_abs_edge", p.mr8_abs_edge);
  io::readField(j, "normalise_contrast", p.normalise_contrast);
  io::readField(j, "weber", p.weber);
  io::readField(j, "downsample", p.downsample);
  io::readField(j, "scales", p.scales);
  if (j.contains("colour"))
    p.colour = fromStringOrThrow<ColourSpace>(j.at("colour").get<std::string>());
  io::readField(j, "colour_textons", p.colour_textons);
  io::readField(j, "colour_sigma", p.colour_sigma);
  io::readField(j, "colour_intensity_weight", p.colour_intensity_weight);
  io::readField(j, "colour_weight", p.colour_weight);
  io::readField(j, "samples_per_image", p.samples_per_image);
  io::readField(j, "textons", p.textons);
  io::readField(j, "textons_per_class", p.textons_per_class);
  io::readField(j, "kmeans_iterations", p.kmeans_iterations);
  io::readField(j, "seed", p.seed);
  if (j.contains("bins")) p.bins = fromStringOrThrow<BinMode>(j.at("bins").get<std::string>());
  io::readField(j, "soft_neighbours", p.soft_neighbours);
  io::readField(j, "vlad", p.vlad);
  if (j.contains("classifier"))
    p.classifier = fromStringOrThrow<ClassifierType>(j.at("classifier").get<std::string>());
  if (j.contains("distance"))
    p.distance = fromStringOrThrow<DistanceType>(j.at("distance").get<std::string>());
  if (j.contains("svm_kernel"))
    p.svm_kernel = fromStringOrThrow<KernelType>(j.at("svm_kernel").get<std::string>());
  io::readField(j, "svm_c", p.svm_c);
  if (j.contains("fusion")) p.fusion = fromStringOrThrow<Fusion>(j.at("fusion").get<std::string>());
  io::readField(j, "patch", p.patch);
  io::readField(j, "patches_per_image", p.patches_per_image);
  p.validate();
}

}  // namespace pcl_terrain::texton
