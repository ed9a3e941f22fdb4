// pcl_terrain.load_image and TextonClassifier: the texton ground-material classifier on image
// arrays.
#include "arrays.h"
#include "gil.h"
#include "keywords.h"
#include "paths.h"

#include <pcl_terrain/options/texton_options.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/model_io.h>
#include <pcl_terrain/texton/texton_classifier.h>

#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <optional>

namespace pcl_terrain::python {

namespace {

using texton::ColourImage;

// The schema of pcl_terrain_texton classify --json, whose fields classify() returns.
constexpr const char* kClassifySchema = "texton-classify/1";

// Images larger than this are refused before the copy (the tools' pixel budget for decoded files).
constexpr py::ssize_t kMaxPixels = py::ssize_t{64} << 20;

// Walks the array by its strides (any layout); a gray (H, W) array fills all three planes.
// Division, not a multiplication by 1/255, so that uint8 pixels equal the PNG reader's exactly.
template <typename T>
void fillPlanes(const py::array& a, ColourImage& img, float divisor) {
  const auto* base = static_cast<const char*>(a.data());
  const py::ssize_t row = a.strides(0), col = a.strides(1), chan = a.ndim() == 3 ? a.strides(2) : 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      for (int c = 0; c < 3; ++c)
        img.rgb[c].at(x, y) =
            static_cast<float>(*reinterpret_cast<const T*>(base + y * row + x * col + c * chan)) /
            divisor;
}

// An image array -> the library's planar image. The one copy: NumPy images are interleaved (H, W,
// C), the filters work on planes. uint8 is scaled to [0, 1] as the PNG/JPEG reader does; floats
// are taken as they are (expected in [0, 1]).
ColourImage toImage(const py::array& image, const std::string& what) {
  const py::ssize_t nd = image.ndim();
  if (nd != 2 && nd != 3)
    throw py::value_error(what + ": expected an (H, W), (H, W, 3) or (H, W, 4) array, got " +
                          std::to_string(nd) + " dimensions");
  if (nd == 3 && image.shape(2) != 3 && image.shape(2) != 4)
    throw py::value_error(what + ": expected 3 (RGB) or 4 (RGBA) channels, got " +
                          std::to_string(image.shape(2)));
  const py::ssize_t h = image.shape(0), w = image.shape(1);
  if (h < texton::kMinImageSide || w < texton::kMinImageSide)
    throw py::value_error(what + ": " + std::to_string(w) + "x" + std::to_string(h) +
                          " px is smaller than " + std::to_string(texton::kMinImageSide) +
                          " px a side");
  if (h * w > kMaxPixels)
    throw py::value_error(what + ": " + std::to_string(w) + "x" + std::to_string(h) +
                          " px is over the 64 Mpx budget");
  ColourImage img(static_cast<int>(w), static_cast<int>(h));
  const py::dtype dt = image.dtype();
  if (dt.is(py::dtype::of<std::uint8_t>()))
    fillPlanes<std::uint8_t>(image, img, 255.0f);
  else if (dt.is(py::dtype::of<float>()))
    fillPlanes<float>(image, img, 1.0f);
  else if (dt.is(py::dtype::of<double>()))
    fillPlanes<double>(image, img, 1.0f);
  else
    throw py::value_error(what + ": dtype " + std::string(py::str(image.dtype())) +
                          " is not uint8, float32 or float64");
  for (const auto& plane : img.rgb)
    for (float v : plane.data)
      if (!std::isfinite(v)) throw py::value_error(what + ": holds NaN or infinite values");
  return img;
}

// A sample: one image array, or a list/tuple of arrays (views of the same ground).
std::vector<ColourImage> toViews(const py::handle& sample, const std::string& what,
                                 const options::InputOptions& input) {
  std::vector<ColourImage> views;
  if (py::isinstance<py::list>(sample) || py::isinstance<py::tuple>(sample)) {
    std::size_t i = 0;
    for (const py::handle view : sample) {
      const std::string name = what + " view " + std::to_string(i++);
      const py::array a = py::array::ensure(view);
      if (!a) throw py::value_error(name + ": not an image array");
      views.push_back(toImage(a, name));
    }
    if (views.empty()) throw py::value_error(what + ": a sample needs at least one view");
  } else {
    const py::array a = py::array::ensure(sample);
    if (!a) throw py::value_error(what + ": not an image array or a list of views");
    views.push_back(toImage(a, what));
  }
  for (auto& v : views) options::applyMaxSide(input, v);
  return views;
}

py::array_t<float> imageArray(const ColourImage& img) {
  const int h = img.height(), w = img.width();
  std::vector<float> data(static_cast<std::size_t>(h) * w * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        data[(static_cast<std::size_t>(y) * w + x) * 3 + c] = img.rgb[c].at(x, y);
  return ownedArray(std::move(data), {h, w, 3});
}

// A trained or loaded classifier with the input preparation its model file records.
struct PyTextonClassifier {
  std::optional<texton::TextonClassifier> classifier;
  options::InputOptions input;

  const texton::TextonClassifier& trained() const {
    if (!classifier || !classifier->trained())
      throw py::value_error("TextonClassifier: not trained (call train() or load a model)");
    return *classifier;
  }
};

}  // namespace

void bindTexton(py::module_& m) {
  m.def(
      "load_image",
      [](const PathArg& path_arg) {
        const std::string path = path_arg.string();
        ColourImage img;
        try {
          img = withoutGil([&] { return texton::loadColourImage(path); });
        } catch (const texton::ImageError& e) {
          throw py::value_error(e.what());
        }
        return imageArray(img);
      },
      py::arg("path"),
      "Read a PNG or JPEG as pcl_terrain_texton does: an (H, W, 3) float32 array of R, G, B in "
      "[0, 1] (gray files fill all three, alpha is dropped). Raises ValueError('FILE: reason') "
      "with the tool's message.");

  py::class_<PyTextonClassifier>(
      m, "TextonClassifier",
      "The texton ground-material classifier (seed 002): filter-bank textons, histograms, a "
      "classifier; single and multi-view samples.")
      .def(py::init([](const py::kwargs& kwargs) {
             options::TextonKeywordOptions o;
             try {
               o = options::textonOptionsFromKeywords(keywordPairs(kwargs));
             } catch (const std::invalid_argument& e) {
               throw py::value_error(e.what());
             }
             PyTextonClassifier c;
             c.classifier.emplace(o.params);
             c.input = o.input;
             return c;
           }),
           "Options as pcl_terrain_texton train takes them, '-' as '_': preset='default'|'gray'|"
           "'seed', bank, colour, textons, classifier, svm_c, scales=[1, 2], max_side [px], ...")
      .def_static(
          "load",
          [](const PathArg& path_arg) {
            const std::string path = path_arg.string();
            PyTextonClassifier c;
            nlohmann::json tool;
            try {
              withoutGil([&] { c.classifier.emplace(texton::loadModel(path, &tool)); });
            } catch (const texton::ModelError& e) {
              throw py::value_error(e.what());
            }
            c.input = options::inputFromJson(tool);
            if (c.input.tile > 0 || c.input.views || c.input.pair_tiles)
              throw py::value_error(path +
                                    ": trained with --tile, --views or --pair-tiles; classify its "
                                    "samples with pcl_terrain_texton classify");
            return c;
          },
          py::arg("path"),
          "A model written by pcl_terrain_texton train or save(); classify() then prepares images "
          "as the tool does (its --max-side).")
      .def(
          "train",
          [](PyTextonClassifier& c, const py::sequence& samples,
             const std::vector<std::string>& labels) {
            if (static_cast<std::size_t>(py::len(samples)) != labels.size())
              throw py::value_error("train: " + std::to_string(py::len(samples)) + " samples but " +
                                    std::to_string(labels.size()) + " labels");
            std::vector<texton::TextonSample> set;
            for (std::size_t i = 0; i < labels.size(); ++i)
              set.push_back(
                  {labels[i], toViews(samples[i], "sample " + std::to_string(i), c.input)});
            // A fresh classifier, so that retraining forgets the old model (params copied first:
            // emplace destroys the old object before it constructs the new one).
            const texton::TextonSettings params = c.classifier->settings();
            c.classifier.emplace(params);
            const bool ok = withoutGil([&] { return c.classifier->train(set); });
            if (!ok) throw py::value_error("train: training failed (see the message above)");
          },
          py::arg("samples"), py::arg("labels"),
          "Learn textons and the classifier. samples[i] is an image array ((H, W) gray, (H, W, 3) "
          "RGB, uint8 or float in [0, 1]) or a list of such arrays (views of one patch of "
          "ground); labels[i] its class.")
      .def(
          "classify",
          [](const PyTextonClassifier& c, const py::object& sample) {
            const texton::TextonClassifier& clf = c.trained();
            const std::vector<ColourImage> views = toViews(sample, "image", c.input);
            const texton::TextonResult r = withoutGil([&] { return clf.classify(views); });
            if (r.status != Status::Ok) throw py::value_error("image: could not be classified");
            nlohmann::json j = io::newRecord(kClassifySchema);
            j.update(options::textonResultFields(r, clf.settings()));
            return toPython(j);
          },
          py::arg("image"),
          "Label an image (or a list of views): the fields of pcl_terrain_texton classify --json "
          "(schema, label, best_distance, second_label, second_distance, distance) without file "
          "and ms.")
      .def(
          "texton_map",
          [](const PyTextonClassifier& c, const py::array& image) {
            const texton::TextonClassifier& clf = c.trained();
            ColourImage img = toViews(image, "image", c.input).front();
            int w = 0, h = 0;
            const std::vector<int> map = withoutGil([&] { return clf.textonMap(img, &w, &h); });
            std::vector<std::int32_t> out(map.begin(), map.end());
            return ownedArray(std::move(out), {h, w});
          },
          py::arg("image"),
          "The nearest texton of every pixel (first scale), an (h, w) int32 array at the size "
          "after --downsample.")
      .def(
          "save",
          [](const PyTextonClassifier& c, const PathArg& path_arg) {
            const std::string path = path_arg.string();
            const texton::TextonClassifier& clf = c.trained();
            try {
              texton::saveModel(clf, path, options::toJson(c.input));
            } catch (const texton::ModelError& e) {
              throw py::value_error(e.what());
            }
          },
          py::arg("path"),
          "Write the model as pcl_terrain_texton train does (atomically), readable by the tool.")
      .def_property_readonly(
          "trained", [](const PyTextonClassifier& c) { return c.classifier->trained(); },
          "True once trained or loaded.")
      .def_property_readonly(
          "classes", [](const PyTextonClassifier& c) { return c.trained().classifier().classes(); },
          "The class names, in the model's order.")
      .def_property_readonly(
          "params",
          [](const PyTextonClassifier& c) {
            nlohmann::json j = c.classifier->settings();
            j["max_side"] = c.input.max_side;
            return toPython(j);
          },
          "Every pipeline setting by name (the model file's 'params'), and max_side [px].");
}

}  // namespace pcl_terrain::python
