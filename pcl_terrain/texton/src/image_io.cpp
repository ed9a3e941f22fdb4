#include <pcl_terrain/texton/image_io.h>

#include <pcl_terrain/texton/colour_space.h>

#include "image_check.h"

#include <pcl_terrain/common/text_file.h>

#include <vtkCallbackCommand.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkJPEGReader.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cctype>
#include <fstream>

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

ColourImage loadColourImage(const std::string& path) {
  // The format is chosen from the magic bytes, not the name: a renamed file still reads, and a
  // non-image with an image name is refused before any decoder sees it.
  // One read of the whole file (regular files only: a FIFO would block) feeds the checks; the
  // size limit bounds it before anything is decoded.
  std::string bytes, error;
  if (!io::readTextFile(path, bytes, error, kMaxImageFileBytes)) throw ImageError(path, error);
  if (bytes.empty()) throw ImageError(path, "empty file (0 bytes)");
  const auto* magic = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t got = bytes.size();

  vtkSmartPointer<vtkImageReader2> reader;
  detail::ImageInfo info;
  if (got >= 8 && magic[0] == 0x89 && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G') {
    if (std::string problem = detail::checkPng(bytes, info); !problem.empty())
      throw ImageError(path, problem);
    if (info.bit_depth == 16)
      throw ImageError(path, "only 8-bit images are supported (this one has 16-bit samples)");
    reader = vtkSmartPointer<vtkPNGReader>::New();
  } else if (got >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) {
    if (std::string problem = detail::checkJpeg(bytes, info); !problem.empty())
      throw ImageError(path, problem);
    reader = vtkSmartPointer<vtkJPEGReader>::New();
  } else {
    throw ImageError(path, "not a PNG or JPEG file (unknown magic bytes)");
  }
  bytes.clear();
  bytes.shrink_to_fit();

  bool failed = false;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(onVtkError);
  observer->SetClientData(&failed);
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->AddObserver(vtkCommand::WarningEvent, observer);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->SetFileName(path.c_str());
  if (!reader->CanReadFile(path.c_str()))
    throw ImageError(path, "corrupt or unsupported image header");
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (failed || image == nullptr || image->GetPointData()->GetScalars() == nullptr)
    throw ImageError(path, "corrupt image data (decoder error)");

  int dims[3];
  image->GetDimensions(dims);
  const int w = dims[0], h = dims[1];
  if (w <= 0 || h <= 0) throw ImageError(path, "zero-size image");
  if (w < kMinImageSide || h < kMinImageSide)
    throw ImageError(path, "image too small (" + std::to_string(w) + "x" + std::to_string(h) +
                               " px, need at least " + std::to_string(kMinImageSide) +
                               " px per side)");
  if (image->GetScalarType() != VTK_UNSIGNED_CHAR)
    throw ImageError(path, "only 8-bit images are supported (this one has " +
                               std::string(image->GetScalarTypeAsString()) + " samples)");

  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int comps = scalars->GetNumberOfComponents();
  // Gray+alpha and RGBA: the alpha channel is not intensity and is ignored; gray fills all three
  // planes.
  const int colour = (comps >= 3) ? 3 : 1;
  const auto* px = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  ColourImage out(w, h);
  for (int y = 0; y < h; ++y) {
    // VTK puts row 0 at the bottom; the module's images have row 0 at the top like the file.
    const unsigned char* row = px + static_cast<std::size_t>(h - 1 - y) * w * comps;
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        out.rgb[c].at(x, y) = row[x * comps + (colour == 3 ? c : 0)] / 255.0f;
  }
  return out;
}

GrayImage loadGrayImage(const std::string& path) {
  return toGray(loadColourImage(path));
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
