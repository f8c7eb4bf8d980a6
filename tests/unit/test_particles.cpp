// Particle storage grows by capacity and keeps what it holds.
#include <gtest/gtest.h>

#include "core/particles.hpp"

namespace geosph {
namespace {

TEST(Particles, ReserveGrowsAndKeepsContents) {
  Particles<2> P;
  P.allocate(10, true);
  P.n = 10;
  auto x = Kokkos::create_mirror_view(P.x);
  auto kind = Kokkos::create_mirror_view(P.kind);
  for (int i = 0; i < 10; ++i) {
    x(i, 0) = Real(i);
    x(i, 1) = Real(-i);
    kind(i) = i % 2;
  }
  Kokkos::deep_copy(P.x, x);
  Kokkos::deep_copy(P.kind, kind);
  P.reserve(5);  // no shrinking
  EXPECT_EQ(P.capacity(), 10);
  P.reserve(1000);
  EXPECT_EQ(P.capacity(), 1000);
  int sized = 0;
  P.for_each_field([&](const char*, auto& view, FieldIo) { sized += int(view.extent(0)) == 1000; });
  EXPECT_EQ(sized, 26) << "every field grows (14 + 12 soil fields)";
  auto x2 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
  auto k2 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.kind);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(x2(i, 0), Real(i));
    EXPECT_EQ(x2(i, 1), Real(-i));
    EXPECT_EQ(k2(i), i % 2);
  }
}

}  // namespace
}  // namespace geosph
