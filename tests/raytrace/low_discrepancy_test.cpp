#include "raytrace/low_discrepancy.h"

#include <gtest/gtest.h>

#include <vector>

namespace radlab {
namespace {

// A (0, 2)-sequence: the first 2^m points, under any digital shift, put exactly one point in
// every elementary interval of area 2^-m, for every split of m into 2^a × 2^(m−a) cells. That is
// what lets a pixel's gather directions stratify over however many passes it gets.
TEST(Sobol2d, EveryPowerOfTwoRunIsStratifiedInEveryCellShape) {
  for (std::uint32_t shift : {0u, 0x9e3779b9u, 0xdeadbeefu}) {
    for (int m = 0; m <= 10; ++m) {
      const std::uint32_t n = 1u << m;
      for (int a = 0; a <= m; ++a) {
        const std::uint32_t nx = 1u << a, ny = 1u << (m - a);
        std::vector<int> count(n, 0);
        for (std::uint32_t i = 0; i < n; ++i) {
          const glm::vec2 u = sobol_2d(i, shift, shift * 3u + 1u);
          ASSERT_GE(u.x, 0.0f);
          ASSERT_LT(u.x, 1.0f);
          ASSERT_GE(u.y, 0.0f);
          ASSERT_LT(u.y, 1.0f);
          const auto cx = static_cast<std::uint32_t>(u.x * nx);
          const auto cy = static_cast<std::uint32_t>(u.y * ny);
          ++count[cy * nx + cx];
        }
        for (std::uint32_t c = 0; c < n; ++c)
          ASSERT_EQ(count[c], 1) << "m " << m << ", cells " << nx << " x " << ny << ", shift "
                                 << shift;
      }
    }
  }
}

// The runs that follow are stratified too: points 2^m … 2^(m+1) − 1 are another such net, so
// a pixel's later passes fill the cells its earlier ones left, not the same ones again.
TEST(Sobol2d, EachFollowingRunIsANetOfItsOwn) {
  const std::uint32_t n = 64;
  std::vector<int> count(n, 0);
  for (std::uint32_t i = n; i < 2 * n; ++i) {
    const glm::vec2 u = sobol_2d(i, 12345u, 678u);
    ++count[static_cast<std::uint32_t>(u.y * 8) * 8 + static_cast<std::uint32_t>(u.x * 8)];
  }
  for (int c : count) EXPECT_EQ(c, 1);
}

}  // namespace
}  // namespace radlab
