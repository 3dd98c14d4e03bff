// valve_flow_test.cpp: the orifice law of MODEL.md section 3 (paper eqs 19, 20) as
// core/valve_flow.h implements it: against the textbook (Mach-number-first) form, continuity at
// the critical ratio, zero at r = 1, the sign convention, the linear regularisation above
// r = 0.999 and the choked flow's independence of the downstream pressure.
#include "core/valve_flow.h"

#include <gtest/gtest.h>

#include <cmath>

namespace paa {
namespace {

constexpr double kKappa = 1.4;         // [-] Table 1
constexpr double kR = 296.8;           // [J/(kg K)] Table 1
constexpr double kLinear = 0.999;      // [-] the regularisation threshold (ModelOptions default)
constexpr double kCdA = 0.6 * 3.0e-6;  // [m^2] C_d A_v of the default device
constexpr double kPu = 0.5e6;          // [Pa] upstream pressure
constexpr double kTu = 292.0;          // [K] upstream temperature

// The closed form psi = sqrt(2k/((k-1)R) q (q - r)), q = r^(1/k), and the textbook product
// Ma (1 + (k-1)/2 Ma^2)^(...) are algebraically equal; they differ by rounding only. Both
// cancel near r = 1 (q - r ~ (1 - r)/k and r^(-(k-1)/k) - 1 ~ (1 - r)(k-1)/k), which costs
// about log10(1/(1 - r)) ~ 3 digits at r = 0.999: 1e-12 relative leaves a margin of ~10x.
constexpr double kFormTol = 1e-12;  // relative
// Continuity across r_cr and r = 0.999: values 1e-13 either side in r. The law's logarithmic
// slope |d ln mdot / dr| is O(1) at r_cr and 500 (sqrt law) / 1000 (line) at r = 0.999, so a
// continuous law changes by <= 1.5e-10 relative over that gap; a jump would show above 1e-9.
constexpr double kContinuityTol = 1e-9;  // relative

FlowConstants constants() { return FlowConstants(kKappa, kR, kLinear); }

TEST(ValveFlow, MatchesTextbookFormBelowRegularisation) {
  const FlowConstants c = constants();
  int checked = 0;
  for (int i = 1; i < 999; ++i) {
    const double r = i / 1000.0;  // r in (0, 0.999)
    const double p_d = r * kPu;
    const double got = orifice_flow(c, kCdA, kPu, kTu, p_d, kTu);
    const double want = orifice_flow_reference(kKappa, kR, kCdA, kPu, kTu, p_d);
    ASSERT_GT(want, 0.0) << "r = " << r;
    EXPECT_NEAR(got / want, 1.0, kFormTol) << "r = " << r;
    ++checked;
  }
  EXPECT_EQ(checked, 998);
}

TEST(ValveFlow, CriticalRatioValue) {
  const FlowConstants c = constants();
  // r_cr = (2/(k+1))^(k/(k-1)) = 0.528282 for k = 1.4 (MODEL.md 3: "about 0.5283").
  EXPECT_NEAR(c.critical_ratio, 0.528282, 1e-6);
}

TEST(ValveFlow, ContinuousAtCriticalRatio) {
  const FlowConstants c = constants();
  const double below = orifice_flow(c, kCdA, kPu, kTu, c.critical_ratio * (1.0 - 1e-13) * kPu, kTu);
  const double at = orifice_flow(c, kCdA, kPu, kTu, c.critical_ratio * kPu, kTu);
  const double above = orifice_flow(c, kCdA, kPu, kTu, c.critical_ratio * (1.0 + 1e-13) * kPu, kTu);
  EXPECT_NEAR(above / below, 1.0, kContinuityTol);
  EXPECT_NEAR(at / below, 1.0, kContinuityTol);
  // The subsonic branch's own value at r_cr equals the choked value (Ma = 1 there).
  EXPECT_NEAR(c.subsonic_psi(c.critical_ratio) / c.choked_factor, 1.0, kContinuityTol);
}

TEST(ValveFlow, ZeroAtEqualPressures) {
  const FlowConstants c = constants();
  for (double p : {1e5, 3e5, 5e5, 2e6}) {
    EXPECT_EQ(orifice_flow(c, kCdA, p, kTu, p, kTu), 0.0) << "p = " << p;
    EXPECT_EQ(orifice_flow(c, kCdA, p, 250.0, p, 350.0), 0.0) << "p = " << p;
  }
}

TEST(ValveFlow, DirectionAndAntisymmetry) {
  const FlowConstants c = constants();
  for (double r : {0.1, 0.6, 0.9, 0.9995}) {
    const double forward = orifice_flow(c, kCdA, kPu, kTu, r * kPu, kTu);
    const double backward = orifice_flow(c, kCdA, r * kPu, kTu, kPu, kTu);
    EXPECT_GT(forward, 0.0) << "p_C > p_D must give flow C -> D, r = " << r;
    EXPECT_LT(backward, 0.0) << "p_C < p_D must give flow D -> C, r = " << r;
    EXPECT_EQ(forward, -backward) << "r = " << r;
  }
  // The upstream temperature is the one used: side 2 upstream reads T_inlet_2 only.
  const double cold = orifice_flow(c, kCdA, 0.3e6, 999.0, kPu, 250.0);
  const double hot = orifice_flow(c, kCdA, 0.3e6, 1.0, kPu, 4.0 * 250.0);
  EXPECT_NEAR(cold / hot, 2.0, 1e-14);                             // |mdot| ~ 1/sqrt(T_u)
  EXPECT_EQ(orifice_flow(c, 0.0, kPu, kTu, 0.1 * kPu, kTu), 0.0);  // closed valve
}

TEST(ValveFlow, LinearRegularisationAbove0999) {
  const FlowConstants c = constants();
  const double below = orifice_flow(c, kCdA, kPu, kTu, kLinear * (1.0 - 1e-13) * kPu, kTu);
  const double above = orifice_flow(c, kCdA, kPu, kTu, kLinear * (1.0 + 1e-13) * kPu, kTu);
  EXPECT_NEAR(above / below, 1.0, kContinuityTol);
  // At r = 0.999 itself the two branches give the same value (to rounding).
  EXPECT_NEAR(c.linear_slope * (1.0 - kLinear) / c.subsonic_psi(kLinear), 1.0, 1e-14);
  // Linear in (1 - r) through zero: mdot(r) / (1 - r) is one constant above 0.999.
  const double slope0 = below / (1.0 - kLinear);
  for (double r : {0.9991, 0.9993, 0.9995, 0.9999, 0.999999}) {
    const double m = orifice_flow(c, kCdA, kPu, kTu, r * kPu, kTu);
    // (1 - r) itself is rounded to ~1e-16 / (1 - r) relative: <= 1e-10 at r = 0.999999.
    EXPECT_NEAR(m / (1.0 - r) / slope0, 1.0, 1e-9) << "r = " << r;
  }
  // It replaces the law there: the isentropic flow decays like sqrt(1 - r), the line like
  // (1 - r), so 10x closer to r = 1 the isentropic value is sqrt(10) times the line's. The
  // expansion's next term is O(1 - r) = O(1e-3) relative: tolerance 5e-3.
  const double lin = orifice_flow(c, kCdA, kPu, kTu, 0.9999 * kPu, kTu);
  const double iso = orifice_flow_reference(kKappa, kR, kCdA, kPu, kTu, 0.9999 * kPu);
  EXPECT_NEAR(iso / lin / std::sqrt(10.0), 1.0, 5e-3);
}

TEST(ValveFlow, ChokedFlowIndependentOfDownstreamPressure) {
  const FlowConstants c = constants();
  const double choked = orifice_flow(c, kCdA, kPu, kTu, 1.0, kTu);  // r = 2e-6
  for (double r : {0.01, 0.1, 0.3, 0.5, 0.528}) {
    EXPECT_EQ(orifice_flow(c, kCdA, kPu, kTu, r * kPu, kTu), choked) << "r = " << r;
  }
  // Choked flow scales with p_u / sqrt(T_u): doubling p_u doubles it.
  const double doubled = orifice_flow(c, kCdA, 2.0 * kPu, kTu, 0.1 * kPu, kTu);
  EXPECT_NEAR(doubled / choked, 2.0, 1e-14);
  // Its value: C_d A p_u sqrt(k/(R T)) (2/(k+1))^((k+1)/(2(k-1))), eq 20 with Ma = 1.
  const double want = kCdA * kPu * std::sqrt(kKappa / (kR * kTu)) *
                      std::pow(2.0 / (kKappa + 1.0), (kKappa + 1.0) / (2.0 * (kKappa - 1.0)));
  EXPECT_NEAR(choked / want, 1.0, 1e-14);
}

}  // namespace
}  // namespace paa
