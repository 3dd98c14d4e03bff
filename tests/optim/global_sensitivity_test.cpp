// Global sensitivity estimators on functions with known indices.
#include "optim/global_sensitivity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace paa {
namespace {

// Ishigami (a = 7, b = 0.1) on x in [-pi, pi]^3: analytic S1 = 0.3139, S2 = 0.4424, S3 = 0,
// ST1 = 0.5576, ST2 = 0.4424, ST3 = 0.2437.
double ishigami(const std::vector<double>& u) {
  const double pi = std::numbers::pi;
  const double x1 = -pi + 2 * pi * u[0], x2 = -pi + 2 * pi * u[1], x3 = -pi + 2 * pi * u[2];
  return std::sin(x1) + 7 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

TEST(GlobalSensitivity, SobolIshigami) {
  SaltelliOptions o;
  o.base_samples = 1 << 15;  // 163840 runs of a cheap function
  o.bootstrap = 100;
  o.seed = 12345;
  const UnitDesign d = saltelli_design(3, o);
  ASSERT_EQ(d.size(), static_cast<size_t>(o.base_samples) * 5);
  std::vector<double> y;
  for (const auto& x : d) y.push_back(ishigami(x));
  const SobolIndices s = sobol_indices(y, 3, o);
  // Monte Carlo error at N = 32768 is about 0.005-0.01 (the bootstrap intervals below say so);
  // 0.03 is three to six standard errors.
  constexpr double kTol = 0.03;
  const double S1[3] = {0.3139, 0.4424, 0.0}, ST[3] = {0.5576, 0.4424, 0.2437};
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(s.first[j], S1[j], kTol) << j;
    EXPECT_NEAR(s.total[j], ST[j], kTol) << j;
    EXPECT_LE(s.first_low[j], s.first[j]);
    EXPECT_GE(s.first_high[j], s.first[j]);
    EXPECT_LT(s.total_high[j] - s.total_low[j], 0.05) << j;
    // The analytic value lies inside a widened interval.
    EXPECT_GT(ST[j], s.total_low[j] - 0.01);
    EXPECT_LT(ST[j], s.total_high[j] + 0.01);
  }
  // Analytic variance: a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2 = 13.8446.
  EXPECT_NEAR(s.variance, 13.8446, 0.3);
}

TEST(GlobalSensitivity, SobolIsSeeded) {
  SaltelliOptions o;
  o.base_samples = 64;
  o.seed = 7;
  EXPECT_EQ(saltelli_design(3, o), saltelli_design(3, o));
  SaltelliOptions o2 = o;
  o2.seed = 8;
  EXPECT_NE(saltelli_design(3, o), saltelli_design(3, o2));
}

TEST(GlobalSensitivity, MorrisRanking) {
  // f = 10 x1 + 5 x2 + x3 + 0 x4 + 4 x1 x2: mu* ranks x1 > x2 > x3 > x4 = 0; x3, x4 have
  // sigma = 0 (linear, no interaction), x1 and x2 sigma > 0 (their interaction).
  auto f = [](const std::vector<double>& x) {
    return 10 * x[0] + 5 * x[1] + x[2] + 0 * x[3] + 4 * x[0] * x[1];
  };
  MorrisOptions o;
  o.trajectories = 30;
  o.levels = 4;
  o.seed = 3;
  const UnitDesign d = morris_design(4, o);
  ASSERT_EQ(d.size(), 30u * 5u);
  std::vector<double> y;
  for (const auto& x : d) {
    for (double v : x) {
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, 1.0 + 1e-15);
    }
    y.push_back(f(x));
  }
  const MorrisIndices m = morris_indices(d, y, 4);
  EXPECT_GT(m.mu_star[0], m.mu_star[1]);
  EXPECT_GT(m.mu_star[1], m.mu_star[2]);
  EXPECT_GT(m.mu_star[2], m.mu_star[3]);
  EXPECT_NEAR(m.mu_star[2], 1.0, 1e-12);  // exact for a linear term
  EXPECT_NEAR(m.mu_star[3], 0.0, 1e-12);
  EXPECT_NEAR(m.sigma[2], 0.0, 1e-12);
  EXPECT_GT(m.sigma[0], 0.1);
  // EE of x1 = 10 + 4 x2 with x2 on the grid {0, 1/3, 2/3, 1}: mean in [10, 14].
  EXPECT_GE(m.mu[0], 10.0);
  EXPECT_LE(m.mu[0], 14.0);
}

// The bootstrap interval of mu* (over the trajectories): it brackets mu*, it is reproducible for
// a seed and moves with another, it has zero width for a linear term (every trajectory has the
// same effect), and the 95 % interval of a noisy effect covers its true mean |EE| in most of
// independent repetitions (a percentile bootstrap's coverage, checked loosely: >= 80 of 100).
TEST(GlobalSensitivity, MorrisMuStarIntervalBracketsAndIsReproducible) {
  auto f = [](const std::vector<double>& x) {
    return 10 * x[0] + 5 * x[1] + x[2] + 4 * x[0] * x[1];
  };
  MorrisOptions o;
  o.trajectories = 30;
  o.seed = 3;
  const UnitDesign d = morris_design(3, o);
  std::vector<double> y;
  for (const auto& x : d) y.push_back(f(x));
  const MorrisBootstrap b{500, 0.95, 11};
  const MorrisIndices m = morris_indices(d, y, 3, b);
  ASSERT_EQ(m.mu_star_low.size(), 3u);
  ASSERT_EQ(m.mu_star_high.size(), 3u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LE(m.mu_star_low[j], m.mu_star[j]) << j;
    EXPECT_GE(m.mu_star_high[j], m.mu_star[j]) << j;
  }
  EXPECT_LT(m.mu_star_low[0], m.mu_star_high[0]);  // x1's effect varies with x2: a width
  EXPECT_NEAR(m.mu_star_low[2], 1.0, 1e-12);       // linear: every resample gives 1
  EXPECT_NEAR(m.mu_star_high[2], 1.0, 1e-12);
  const MorrisIndices again = morris_indices(d, y, 3, b);
  EXPECT_EQ(again.mu_star_low, m.mu_star_low);
  EXPECT_EQ(again.mu_star_high, m.mu_star_high);
  const MorrisIndices other = morris_indices(d, y, 3, MorrisBootstrap{500, 0.95, 12});
  EXPECT_NE(other.mu_star_low, m.mu_star_low);
  EXPECT_EQ(other.mu_star, m.mu_star);  // the estimate itself does not depend on the seed
  // No resamples: no interval.
  EXPECT_TRUE(morris_indices(d, y, 3).mu_star_low.empty());

  // Coverage: EE of x1 = 10 + 4 x2 (x2 where the design has it when x1 moves); the true mu*
  // is its mean over the design's distribution, taken from 20000 trajectories (its standard
  // error, ~1.2 / sqrt(20000) < 0.01, is far below the intervals' width, ~0.8 at r = 30).
  MorrisOptions big = o;
  big.trajectories = 20000;
  big.seed = 999;
  const UnitDesign db = morris_design(3, big);
  std::vector<double> yb;
  for (const auto& x : db) yb.push_back(f(x));
  const double truth = morris_indices(db, yb, 3).mu_star[0];
  int covered = 0;
  for (int rep = 0; rep < 100; ++rep) {
    MorrisOptions orep = o;
    orep.seed = 100 + rep;
    const UnitDesign dr = morris_design(3, orep);
    UnitRandom noise(1000 + rep);
    std::vector<double> yr;
    for (const auto& x : dr) yr.push_back(f(x) + 0.1 * (noise.next() - 0.5));
    const MorrisIndices mr = morris_indices(dr, yr, 3, MorrisBootstrap{300, 0.95, 7});
    covered += mr.mu_star_low[0] <= truth && truth <= mr.mu_star_high[0];
  }
  EXPECT_GE(covered, 80);
}

TEST(GlobalSensitivity, LatinHypercubeStratified) {
  const int n = 50, k = 3;
  const UnitDesign d = latin_hypercube(n, k, 99);
  EXPECT_EQ(d, latin_hypercube(n, k, 99));
  EXPECT_NE(d, latin_hypercube(n, k, 100));
  for (int j = 0; j < k; ++j) {
    std::vector<int> count(n, 0);
    for (const auto& x : d) {
      ASSERT_GE(x[j], 0.0);
      ASSERT_LT(x[j], 1.0);
      ++count[static_cast<int>(x[j] * n)];
    }
    for (int c : count) EXPECT_EQ(c, 1);
  }
}

}  // namespace
}  // namespace paa
