// drives_test.cpp: the kinematic drives of core/drives.h (MODEL.md 6): the sine and the
// triangle against their formulas, their knots and cycle bounds, and the natural cubic spline
// of a recorded table (interpolates its samples, C2 at the knots, natural ends, exact on
// straight lines, derivatives consistent with finite differences).
#include "core/drives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace paa {
namespace {

struct Motion {
  double z, zdot, zddot;
};
Motion at(const KinematicMotion& m, double t) {
  Motion r;
  m.evaluate(t, &r.z, &r.zdot, &r.zddot);
  return r;
}

TEST(Drives, SineFollowsItsFormula) {
  DriveSpec spec;
  spec.kind = DriveKind::kSine;
  spec.sine = {0.04, 2.0, 3};
  const KinematicMotion m(spec);
  EXPECT_EQ(m.start_time(), 0.0);
  EXPECT_DOUBLE_EQ(m.end_time(), 1.5);
  const double w = 2.0 * M_PI * 2.0;
  for (double t : {0.0, 0.1, 0.37, 0.9, 1.5}) {
    const Motion s = at(m, t);
    EXPECT_NEAR(s.z, 0.04 * (1.0 - std::cos(w * t)), 1e-15);
    EXPECT_NEAR(s.zdot, 0.04 * w * std::sin(w * t), 1e-14);
    EXPECT_NEAR(s.zddot, 0.04 * w * w * std::cos(w * t), 1e-12);
  }
  // Knots at the reversals k / (2 f), cycles every 1 / f.
  ASSERT_EQ(m.knots().size(), 5u);
  for (size_t k = 0; k < m.knots().size(); ++k) EXPECT_DOUBLE_EQ(m.knots()[k], (k + 1) * 0.25);
  ASSERT_EQ(m.cycle_bounds().size(), 4u);
  EXPECT_DOUBLE_EQ(m.cycle_bounds().back(), 1.5);
}

TEST(Drives, TriangleFollowsItsFormula) {
  DriveSpec spec;
  spec.kind = DriveKind::kTriangle;
  spec.triangle = {0.04, 0.25, 2};
  const KinematicMotion m(spec);
  const double half = 0.08 / 0.25;  // [s] one stroke 0 -> 2a
  EXPECT_DOUBLE_EQ(m.end_time(), 4.0 * half);
  for (double t : {0.01, 0.2, 0.31}) {
    const Motion s = at(m, t);
    EXPECT_NEAR(s.z, 0.25 * t, 1e-15);
    EXPECT_EQ(s.zdot, 0.25);
    EXPECT_EQ(s.zddot, 0.0);
  }
  const Motion down = at(m, half + 0.1);
  EXPECT_NEAR(down.z, 0.08 - 0.025, 1e-15);
  EXPECT_EQ(down.zdot, -0.25);
  // A tie at a reversal belongs to the stroke that starts there.
  EXPECT_EQ(at(m, half).zdot, -0.25);
  EXPECT_NEAR(at(m, half).z, 0.08, 1e-15);
  EXPECT_EQ(at(m, 2.0 * half).zdot, 0.25);
  ASSERT_EQ(m.knots().size(), 3u);
  EXPECT_DOUBLE_EQ(m.knots()[0], half);
  EXPECT_DOUBLE_EQ(m.knots()[1], 2.0 * half);
  ASSERT_EQ(m.cycle_bounds().size(), 3u);
}

DriveSpec table(std::vector<double> t, std::vector<double> z) {
  DriveSpec spec;
  spec.kind = DriveKind::kTable;
  spec.table.t = std::move(t);
  spec.table.z = std::move(z);
  spec.table.source = "test";
  return spec;
}

TEST(Drives, TableSplineInterpolatesAndIsNatural) {
  std::vector<double> t, z;
  for (int i = 0; i <= 40; ++i) {
    const double ti = 0.01 * i + 0.002 * std::sin(i);  // uneven spacing
    t.push_back(ti);
    z.push_back(0.03 * std::sin(7.0 * ti) + 0.01 * ti);
  }
  const KinematicMotion m(table(t, z));
  EXPECT_EQ(m.start_time(), t.front());
  EXPECT_EQ(m.end_time(), t.back());
  EXPECT_EQ(m.knots().size(), t.size() - 2);
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(at(m, t[i]).z, z[i], 1e-15) << i;
  // Natural ends: zero curvature.
  EXPECT_NEAR(at(m, t.front()).zddot, 0.0, 1e-12);
  EXPECT_NEAR(at(m, t.back()).zddot, 0.0, 1e-10);
  // C2 at interior knots: the two pieces agree in value, slope and curvature. Evaluated
  // 1e-9 s either side, each quantity is carried across the gap by its derivative; what is
  // left is O(gap^2) times the next derivative (<= 1e3 m/s^3 here) plus rounding.
  for (size_t i = 1; i + 1 < t.size(); ++i) {
    const double eps = 1e-9;
    const Motion l = at(m, t[i] - eps), r = at(m, t[i] + eps);
    EXPECT_NEAR(l.z + 2 * eps * l.zdot, r.z, 1e-15) << i;
    EXPECT_NEAR(l.zdot + 2 * eps * l.zddot, r.zdot, 1e-12) << i;
    EXPECT_NEAR(l.zddot, r.zddot, 1e-5) << i;
  }
  // zdot and zddot are the derivatives of z (central differences inside a piece).
  const double h = 1e-6;
  for (double tm : {0.055, 0.123, 0.301}) {
    const Motion c = at(m, tm), p = at(m, tm + h), q = at(m, tm - h);
    EXPECT_NEAR(c.zdot, (p.z - q.z) / (2 * h), 1e-6);
    EXPECT_NEAR(c.zddot, (p.zdot - q.zdot) / (2 * h), 1e-4);
  }
  // Close to the function it samples (spacing 0.01 s, |z''''| ~ 7^4 0.03 = 72 m/s^4: the
  // spline's error is ~ 5/384 h^4 z'''' ~ 1e-8 m in the interior).
  EXPECT_NEAR(at(m, 0.2).z, 0.03 * std::sin(1.4) + 0.002, 1e-6);
}

TEST(Drives, TableSplineIsExactOnAStraightLine) {
  const KinematicMotion m(table({0.0, 0.1, 0.25, 0.3, 0.5}, {0.01, 0.02, 0.035, 0.04, 0.06}));
  for (double t : {0.0, 0.05, 0.2, 0.27, 0.44, 0.5}) {
    const Motion s = at(m, t);
    EXPECT_NEAR(s.z, 0.01 + 0.1 * t, 1e-15) << t;
    EXPECT_NEAR(s.zdot, 0.1, 1e-13) << t;
    EXPECT_NEAR(s.zddot, 0.0, 1e-11) << t;
  }
  // The lookup hint gives the same answers as a fresh search.
  size_t hint = 0;
  for (double t : {0.05, 0.2, 0.44, 0.1, 0.3}) {
    double z, zd, zdd;
    m.evaluate(t, &z, &zd, &zdd, &hint);
    EXPECT_NEAR(z, 0.01 + 0.1 * t, 1e-15) << t;
  }
}

TEST(Drives, BadTablesAndImpactAreRejected) {
  EXPECT_THROW(KinematicMotion(table({0.0}, {0.0})), std::invalid_argument);
  EXPECT_THROW(KinematicMotion(table({0.0, 1.0}, {0.0})), std::invalid_argument);
  DriveSpec impact;
  impact.kind = DriveKind::kImpact;
  EXPECT_THROW(KinematicMotion{impact}, std::invalid_argument);
  EXPECT_STREQ(drive_name(DriveKind::kTable), "kinematic");
}

}  // namespace
}  // namespace paa
