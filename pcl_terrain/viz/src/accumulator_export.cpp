#include <pcl_terrain/viz/accumulator_export.h>

#include <pcl_terrain/viz/image_io.h>

#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkTypeUInt32Array.h>
#include <vtkXMLImageDataWriter.h>

#include <cstdio>

namespace pcl_terrain::viz {

vtkSmartPointer<vtkImageData> accumulatorImage(const PlaneHoughSpace& s) {
  const int nx = s.numRhoX(), ny = s.numRhoY(), nd = s.numDistanceBins();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(nx, ny, nd);
  const double res = rad2deg(s.parameters().angular_resolution);
  img->SetOrigin(rad2deg(s.rhoX(0)), rad2deg(s.rhoY(0)), s.distanceBinCenter(0));
  img->SetSpacing(res, res, s.parameters().d_resolution);
  vtkNew<vtkTypeUInt32Array> counts;
  counts->SetName("count");
  counts->SetNumberOfValues(static_cast<vtkIdType>(s.numBins()));
  // VTK orders points x fastest, then y, then z; counts() is d fastest, so this is a transpose.
  for (int id = 0; id < nd; ++id)
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix)
        counts->SetValue((static_cast<vtkIdType>(id) * ny + iy) * nx + ix, s.count({ix, iy, id}));
  img->GetPointData()->SetScalars(counts);
  vtkNew<vtkStringArray> units;
  units->SetName("axis_units");
  units->InsertNextValue("x: rho_x [deg]");
  units->InsertNextValue("y: rho_y [deg]");
  units->InsertNextValue("z: d [m], bin centres");
  img->GetFieldData()->AddArray(units);
  return img;
}

bool writeAccumulatorVti(const PlaneHoughSpace& s, const std::string& path, std::string* error) {
  vtkSmartPointer<vtkImageData> img = accumulatorImage(s);
  return writeAtomically(
      path,
      [&img](const std::string& temp) {
        vtkNew<vtkXMLImageDataWriter> w;
        w->SetFileName(temp.c_str());
        w->SetInputData(img);
        w->SetDataModeToBinary();
        return w->Write() == 1;
      },
      error);
}

std::string accumulatorCsv(const PlaneHoughSpace& s) {
  std::string out = "rho_x_deg,rho_y_deg,d_m,count\n";
  out.reserve(out.size() + s.numBins() * 24);
  char row[96];
  for (std::size_t i = 0; i < s.numBins(); ++i) {
    const HoughBin b = s.binOf(i);
    // %.10g keeps the exact sample angles (k * resolution) readable and round-trippable enough.
    std::snprintf(row, sizeof row, "%.10g,%.10g,%.10g,%u\n", rad2deg(s.rhoX(b.rho_x_index)),
                  rad2deg(s.rhoY(b.rho_y_index)), s.distanceBinCenter(b.distance_index),
                  s.counts()[i]);
    out += row;
  }
  return out;
}

bool writeAccumulatorCsv(const PlaneHoughSpace& s, const std::string& path, std::string* error) {
  return writeText(accumulatorCsv(s), path, error);
}

}  // namespace pcl_terrain::viz
