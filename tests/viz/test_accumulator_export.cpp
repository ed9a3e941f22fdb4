#include "viz_test_scenes.h"

#include <pcl_terrain/viz/accumulator_export.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace pcl_terrain;
using namespace pcl_terrain::viz;

TEST(AccumulatorExport, CsvRowsEqualTheAccumulator) {
  const PlaneHoughSpace space = test::sceneSpace("ramp");
  const std::string path = test::outputDir() + "/ramp.csv";
  ASSERT_TRUE(writeAccumulatorCsv(space, path));
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "rho_x_deg,rho_y_deg,d_m,count");
  std::size_t row = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(row, space.numBins());
    double rx, ry, d;
    unsigned long n;
    char c1, c2, c3;
    std::istringstream s(line);
    ASSERT_TRUE(s >> rx >> c1 >> ry >> c2 >> d >> c3 >> n) << line;
    // Look the bin up by its coordinates, not by the row number, so the order is checked too.
    const int ix = space.rhoXIndex(deg2rad(rx)), iy = space.rhoYIndex(deg2rad(ry));
    const int id = space.distanceBin(static_cast<float>(d));
    ASSERT_TRUE(HoughBin({ix, iy, id}).valid()) << line;
    EXPECT_EQ(space.linearIndex({ix, iy, id}), row);
    EXPECT_EQ(n, space.count({ix, iy, id})) << line;
    ++row;
  }
  EXPECT_EQ(row, space.numBins());
}

TEST(AccumulatorExport, VtiHoldsTheCountsOnTheAxes) {
  const PlaneHoughSpace space = test::sceneSpace("floor");
  const std::string path = test::outputDir() + "/floor.vti";
  ASSERT_TRUE(writeAccumulatorVti(space, path));
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  EXPECT_EQ(dims[0], space.numRhoX());
  EXPECT_EQ(dims[1], space.numRhoY());
  EXPECT_EQ(dims[2], space.numDistanceBins());
  double origin[3], spacing[3];
  img->GetOrigin(origin);
  img->GetSpacing(spacing);
  EXPECT_NEAR(origin[0], -45.0, 1e-9);
  EXPECT_NEAR(spacing[2], 0.1, 1e-9);
  vtkDataArray* counts = img->GetPointData()->GetArray("count");
  ASSERT_NE(counts, nullptr);
  const HoughBin m = space.maxBin();
  const vtkIdType id =
      (static_cast<vtkIdType>(m.distance_index) * dims[1] + m.rho_y_index) * dims[0] +
      m.rho_x_index;
  EXPECT_EQ(counts->GetTuple1(id), space.count(m));
  double sum = 0;
  for (vtkIdType i = 0; i < counts->GetNumberOfTuples(); ++i) sum += counts->GetTuple1(i);
  EXPECT_EQ(static_cast<std::uint64_t>(sum), space.totalVotes());
}
