// Structure-of-arrays bookkeeping: every field resized, appended and permuted together.

#include "shard/particles/particles.hpp"

#include <gtest/gtest.h>

#include <set>

namespace shard {
namespace {

TEST(Particles, EveryFieldHasAUniqueNameAndAUnit) {
  Particles<3> p;
  std::set<std::string_view> names;
  p.for_each_field([&](const FieldInfo& info, auto&) {
    EXPECT_FALSE(info.unit.empty()) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    EXPECT_TRUE(names.insert(info.name).second) << "duplicate field " << info.name;
  });
  EXPECT_GE(names.size(), 15u);
}

TEST(Particles, ResizeAppendAndPermuteMoveEveryField) {
  Particles<2> p;
  p.resize(3);
  for (int i = 0; i < 3; ++i) {
    p.x[i] = Vec<2>(i, -i);
    p.rho[i] = 10.0 + i;
    p.S[i] = Mat<2>::Constant(i);
    p.id[i] = 100 + i;
  }
  Particles<2> q;
  q.resize(2);
  q.rho = {20.0, 21.0};
  q.id = {200, 201};
  p.append(q);
  ASSERT_EQ(p.size(), 5u);
  p.for_each_field(
      [](const FieldInfo& info, auto& array) { EXPECT_EQ(array.size(), 5u) << info.name; });
  EXPECT_EQ(p.rho[4], 21.0);
  EXPECT_EQ(p.id[3], 200);

  const std::vector<std::size_t> order{4, 0, 3, 1, 2};
  p.permute(order);
  EXPECT_EQ(p.id[0], 201);
  EXPECT_EQ(p.rho[1], 10.0);
  EXPECT_EQ(p.S[4](0, 1), 2.0);
  EXPECT_EQ(p.x[3], Vec<2>(1, -1));
}

}  // namespace
}  // namespace shard
