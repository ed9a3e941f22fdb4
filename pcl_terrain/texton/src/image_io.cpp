#include <pcl_terrain/texton/image_io.h>

#include <pcl_terrain/texton/colour_space.h>

#include "image_check.h"
#include "image_decode.h"

#include <pcl_terrain/common/text_file.h>

#include <vtkCallbackCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <algorithm>
#include <cctype>
#include <new>

namespace pcl_terrain::texton {
namespace {

// VTK reports bad files through its error events, not return codes; the observer turns them
// into a flag so that we can throw one error naming the file instead of printing VTK's text.
void onVtkError(vtkObject*, unsigned long, void* client_data, void*) {
  *static_cast<bool*>(client_data) = true;
}

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

bool hasImageExtension(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == "png" || ext == "jpg" || ext == "jpeg";
}

ColourImage decodeColourImage(const std::string& bytes, const std::string& name, int max_side) {
  // The format is chosen from the magic bytes, not the name: a renamed file still reads, and a
  // non-image with an image name is refused before any decoder sees it. The checks and the
  // decoder look at the same bytes: nothing is read from the disk again.
  if (bytes.empty()) throw ImageError(name, "empty file (0 bytes)");
  const auto* magic = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t got = bytes.size();
  detail::ImageInfo info;
  detail::DecodedImage decoded;
  std::string problem;
  try {
    if (got >= 8 && magic[0] == 0x89 && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G') {
      problem = detail::checkPng(bytes, info);
      if (problem.empty()) detail::decodePng(bytes, decoded, problem);
    } else if (got >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) {
      problem = detail::checkJpeg(bytes, info);
      if (problem.empty())
        detail::decodeJpeg(bytes, max_side, kMaxJpegPixels, kMaxJpegDecoderBytes, kMaxJpegScans,
                           decoded, problem);
    } else {
      problem = "not a PNG or JPEG file (unknown magic bytes)";
    }
  } catch (const std::bad_alloc&) {
    problem = "out of memory while decoding";
  }
  if (!problem.empty()) throw ImageError(name, problem);

  const int w = decoded.width, h = decoded.height;
  if (w < kMinImageSide || h < kMinImageSide)
    throw ImageError(name, "image too small (" + std::to_string(w) + "x" + std::to_string(h) +
                               " px, need at least " + std::to_string(kMinImageSide) +
                               " px per side)");
  // Gray+alpha and RGBA: the alpha channel is not intensity and is ignored; gray fills all three
  // planes.
  const bool colour = decoded.channels >= 3;
  ColourImage out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) out.rgb[c].at(x, y) = decoded.at(x, y, colour ? c : 0);
  return out;
}

ColourImage loadColourImage(const std::string& path, int max_side) {
  // One read of the whole file (regular files only: a FIFO would block), bounded before anything
  // is decoded; a file swapped or rewritten afterwards cannot change what is decoded.
  std::string bytes, error;
  if (!io::readTextFile(path, bytes, error, kMaxImageFileBytes)) throw ImageError(path, error);
  return decodeColourImage(bytes, path, max_side);
}

GrayImage loadGrayImage(const std::string& path, int max_side) {
  return toGray(loadColourImage(path, max_side));
}

void writeRgbPng(const std::string& path, int width, int height,
                 const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw ImageError(path, "invalid image buffer for PNG writing");
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < height; ++y)
    std::copy_n(rgb.data() + static_cast<std::size_t>(y) * width * 3, width * 3,
                dst + static_cast<std::size_t>(height - 1 - y) * width * 3);
  bool failed = false;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(onVtkError);
  observer->SetClientData(&failed);
  vtkNew<vtkPNGWriter> writer;
  writer->AddObserver(vtkCommand::ErrorEvent, observer);
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (failed || writer->GetErrorCode() != 0) throw ImageError(path, "cannot write PNG");
}

}  // namespace pcl_terrain::texton
