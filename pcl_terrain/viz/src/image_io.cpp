#include <pcl_terrain/viz/image_io.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

#include <pcl_terrain/common/cloud_io.h>

#include <fstream>

namespace pcl_terrain::viz {

bool writeAtomically(const std::string& path, const std::function<bool(const std::string&)>& write,
                     std::string* error) {
  // One implementation of temp + rename for the whole project: common's.
  std::string reason;
  const bool ok = io::writeFileAtomically(path, write, reason);
  if (!ok && error) *error = reason.empty() ? "cannot write " + path : reason;
  return ok;
}

bool writePng(vtkImageData* image, const std::string& path, std::string* error) {
  if (!image) {
    if (error) *error = "no image for " + path;
    return false;
  }
  return writeAtomically(
      path,
      [image](const std::string& temp) {
        vtkNew<vtkPNGWriter> writer;
        writer->SetFileName(temp.c_str());
        writer->SetInputData(image);
        writer->Write();
        return writer->GetErrorCode() == 0;
      },
      error);
}

bool writeText(const std::string& text, const std::string& path, std::string* error) {
  return writeAtomically(
      path,
      [&text](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        out.close();
        return static_cast<bool>(out);
      },
      error);
}

vtkSmartPointer<vtkImageData> readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) return nullptr;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0) return nullptr;
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  return image;
}

}  // namespace pcl_terrain::viz
