#include "radiosity/meshing/vertex_welder.h"

#include <vector>

#include <gtest/gtest.h>

namespace radlab {
namespace {

constexpr float kTolerance = 1e-3f;  // the welder's cells are 4e-3 wide
const glm::vec3 kUp(0.0f, 0.0f, 1.0f);

// Corners within the tolerance are one vertex whichever cells they fall in: on each side of a
// cell's face, across its edges and corners, and far from the origin.
TEST(VertexWelder, WeldsCornersWithinTheToleranceAcrossCellFaces) {
  for (const glm::vec3 origin : {glm::vec3(0.0f), glm::vec3(-7.3f, 2.1f, 0.4f)}) {
    for (const glm::vec3 step :
         {glm::vec3(0.6e-3f, 0, 0), glm::vec3(0, -0.6e-3f, 0), glm::vec3(0, 0, 0.6e-3f),
          glm::vec3(0.4e-3f, 0.4e-3f, 0.4e-3f), glm::vec3(-0.4e-3f, 0.4e-3f, -0.4e-3f)}) {
      std::vector<glm::vec3> positions;
      VertexWelder welder(&positions, kTolerance);
      // A corner just inside a cell's face (cells start at multiples of 4e-3), then one just
      // across it, in the next cell.
      const glm::vec3 a = origin + glm::vec3(4e-3f * 3.0f) - 0.5f * step;
      const std::uint32_t first = welder.add(a, kUp);
      EXPECT_EQ(welder.add(a + step, kUp), first);
      EXPECT_EQ(welder.add(a - step, kUp), first);
      EXPECT_EQ(positions.size(), 1u);
    }
  }
}

TEST(VertexWelder, KeepsCornersFartherThanTheToleranceOrAcrossACreaseApart) {
  std::vector<glm::vec3> positions;
  VertexWelder welder(&positions, kTolerance);
  const glm::vec3 a(0.012f - 0.2e-3f, 0.0f, 0.0f);
  const std::uint32_t first = welder.add(a, kUp);
  EXPECT_NE(welder.add(a + glm::vec3(1.2e-3f, 0, 0), kUp), first);  // past the tolerance
  EXPECT_NE(welder.add(a, glm::vec3(1.0f, 0.0f, 0.0f)), first);     // a 90° crease
  welder.start_surface();
  EXPECT_NE(welder.add(a, kUp), first);  // another surface
  EXPECT_EQ(positions.size(), 4u);
}

// Coordinates so large that a cell is under a float's spacing there: the search still finds
// the corner it made.
TEST(VertexWelder, FindsItsCornerWhereTheCoordinatesDwarfTheTolerance) {
  std::vector<glm::vec3> positions;
  VertexWelder welder(&positions, kTolerance);
  const glm::vec3 far(1e5f, -3e4f, 2e5f);
  const std::uint32_t first = welder.add(far, kUp);
  EXPECT_EQ(welder.add(far, kUp), first);
  EXPECT_EQ(positions.size(), 1u);
}

}  // namespace
}  // namespace radlab
