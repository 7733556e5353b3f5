#include <gtest/gtest.h>

#include "mvskel/core/random.hpp"

namespace mvskel::core {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, StreamsDifferAndAreOrderIndependent) {
  Rng s1 = Rng::stream(7, 1, 2), s2 = Rng::stream(7, 1, 3);
  EXPECT_NE(s1.next_u64(), s2.next_u64());
  Rng again = Rng::stream(7, 1, 2);
  Rng first = Rng::stream(7, 1, 2);
  EXPECT_EQ(again.next_u64(), first.next_u64());
}

TEST(Rng, NormalHasUnitMomentsAndUniformIsInRange) {
  Rng rng(3);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(Rng, PoissonMean) {
  Rng rng(5);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) sum += rng.poisson(2.5);
  EXPECT_NEAR(sum / 100000, 2.5, 0.03);
}

}  // namespace mvskel::core
