// The ground grid's cell classes by name, as the grid CSV and PCD and --help spell them.
#include <pcl_terrain/ground/ground_cell.h>

#include <gtest/gtest.h>

#include <optional>

using pcl_terrain::GroundCellClass;

TEST(GroundCellClass, NamesRoundTrip) {
  for (GroundCellClass c : {GroundCellClass::Unknown, GroundCellClass::Floor, GroundCellClass::Ramp,
                            GroundCellClass::Step, GroundCellClass::Obstacle})
    EXPECT_EQ(pcl_terrain::fromString<GroundCellClass>(toString(c)), c) << toString(c);
  EXPECT_STREQ(toString(GroundCellClass::Step), "step");
  EXPECT_EQ(pcl_terrain::fromString<GroundCellClass>("curb"), std::nullopt);
}
