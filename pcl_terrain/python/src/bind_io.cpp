// pcl_terrain.load / load_labels / expand_inputs / shard: the tools' readers as array loaders.
#include "arrays.h"
#include "gil.h"
#include "paths.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/common/json_lines.h>

#include <pybind11/stl.h>

namespace pcl_terrain::python {

void bindIo(py::module_& m) {
  m.def(
      "load",
      [](const PathArg& path_arg) {
        const std::string path = path_arg.string();
        pcl::PointCloud<pcl::PointXYZ> cloud;
        std::string error;
        const bool ok = withoutGil([&] { return io::loadCloud(path, cloud, error); });
        if (!ok) throw py::value_error(path + ": " + error);
        return fromCloud(cloud);
      },
      py::arg("path"),
      "Read a cloud as the tools do (PCD ascii/binary/compressed, PLY, KITTI .bin, nuScenes "
      ".pcd.bin, .npy): an "
      "(N, 3) float32 array [m], or (H, W, 3) for an organised cloud (NaN where there is no "
      "return). Raises "
      "ValueError('FILE: reason') with the tools' message for a missing, truncated or corrupt "
      "file.");
  m.def(
      "load_labels",
      [](const PathArg& path_arg) {
        const std::string path = path_arg.string();
        std::vector<std::int32_t> values;
        std::string error;
        if (!io::loadNpyInt32(path, values, error)) throw py::value_error(path + ": " + error);
        const auto n = static_cast<py::ssize_t>(values.size());
        return ownedArray(std::move(values), {n});
      },
      py::arg("path"), "A NumPy int32 label file (e.g. SemanticKITTI's) as an int32 array.");
  m.def(
      "expand_inputs",
      [](const std::vector<PathArg>& inputs, const std::vector<std::string>& extensions) {
        const io::InputList list = io::expandInputs(pathTexts(inputs), extensions);
        return py::make_tuple(list.files, list.errors);
      },
      py::arg("inputs"), py::arg("extensions") = io::cloudExtensions(),
      "The tools' input expansion: (files, [(argument, reason), ...]); directories recursively, in "
      "name order.");
  m.def(
      "failure_line",
      [](const std::string& file, const std::string& error, const std::string& schema) {
        return io::toJsonLine(io::failureRecord(schema, file, error));
      },
      py::arg("file"), py::arg("error"), py::arg("schema") = "classify/1",
      "The one failure record every tool prints, as the JSON line the tools print.");
  m.def(
      "shard",
      [](const std::vector<PathArg>& files, const std::string& spec) {
        try {
          const io::ShardSpec s = io::parseShard(spec);
          return io::shard(pathTexts(files), s.index, s.count);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
      },
      py::arg("files"), py::arg("spec"),
      "The files of shard 'k/N' (files k, k+N, ...), as --shard k/N.");
}

}  // namespace pcl_terrain::python
