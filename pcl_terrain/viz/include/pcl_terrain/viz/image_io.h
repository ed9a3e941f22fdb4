#pragma once
/// \file image_io.h
/// \brief Atomic file output (temp file + rename) for PNG images and text, and PNG reading for
/// tests.

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>

namespace pcl_terrain::viz {

/// \brief Calls write(temp_path), then renames temp_path to path so that readers never see a
/// half-written file; on failure removes the temp file. Returns false with a reason in *error.
bool writeAtomically(const std::string& path, const std::function<bool(const std::string&)>& write,
                     std::string* error = nullptr);
/// \brief Writes a 3- or 4-component unsigned-char image as PNG, atomically. Needs no display.
bool writePng(vtkImageData* image, const std::string& path, std::string* error = nullptr);
/// \brief Writes text to path atomically.
bool writeText(const std::string& text, const std::string& path, std::string* error = nullptr);
/// \brief Reads a PNG (nullptr if unreadable); rows stay in VTK's bottom-up order.
vtkSmartPointer<vtkImageData> readPng(const std::string& path);

}  // namespace pcl_terrain::viz
