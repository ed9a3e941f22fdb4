#pragma once
/// \file accumulator_export.h
/// \brief The raw accumulator with its axes as a VTK image (.vti, ParaView) and as CSV. No display.

#include <pcl_terrain/hough/plane_hough_space.h>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pcl_terrain::viz {

/// \brief Image of nx x ny x nd points: x = rho_x [deg], y = rho_y [deg], z = d [m] at bin centres,
/// point array "count" (uint32). Field data "axis_units" records the mixed units.
vtkSmartPointer<vtkImageData> accumulatorImage(const PlaneHoughSpace& space);
/// \brief Writes accumulatorImage() as XML image data (.vti), atomically.
bool writeAccumulatorVti(const PlaneHoughSpace& space, const std::string& path,
                         std::string* error = nullptr);
/// \brief CSV text: header "rho_x_deg,rho_y_deg,d_m,count", one row per bin in counts() order, d at
/// bin centres.
std::string accumulatorCsv(const PlaneHoughSpace& space);
/// \brief Writes accumulatorCsv(), atomically.
bool writeAccumulatorCsv(const PlaneHoughSpace& space, const std::string& path,
                         std::string* error = nullptr);

}  // namespace pcl_terrain::viz
