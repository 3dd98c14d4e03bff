// valve_flow.h: isentropic orifice flow, MODEL.md section 3 (paper eqs 19, 20).
//
// Contract: orifice_flow() returns the mass flow [kg/s] from side 1 to side 2 (negative when
// the gas flows from 2 to 1) through an effective area C_d A [m^2]. Upstream is the side of
// higher pressure. One pow and one sqrt per call; no allocation; pure function.
//
// Regularisation (MODEL.md 3 allows it, stated here and in the README): for r = p_d/p_u above
// `linear_ratio` (default 0.999) the sqrt(1 - r) law is replaced by the straight line through
// mdot = 0 that meets the isentropic law at r = linear_ratio. The flow stays continuous and
// Lipschitz, and its sign follows p_1 - p_2 continuously through r = 1.
#pragma once

#include <cmath>

namespace paa {

struct FlowConstants {
  double kappa = 1.4;
  double R = 296.8;
  double critical_ratio = 0.0;   // r_cr = (2/(kappa+1))^(kappa/(kappa-1))
  double inv_kappa = 0.0;        // 1/kappa
  double choked_factor = 0.0;    // sqrt(kappa/R) (2/(kappa+1))^((kappa+1)/(2(kappa-1)))
  double subsonic_factor = 0.0;  // 2 kappa / ((kappa-1) R), under the square root
  double linear_ratio = 0.999;   // r above which the flow is linear in (1 - r)
  double linear_slope = 0.0;     // psi(linear_ratio)/(1 - linear_ratio), psi: flow function

  FlowConstants() = default;
  FlowConstants(double kappa_in, double R_in, double linear_ratio_in) {
    kappa = kappa_in;
    R = R_in;
    linear_ratio = linear_ratio_in;
    critical_ratio = std::pow(2.0 / (kappa + 1.0), kappa / (kappa - 1.0));
    inv_kappa = 1.0 / kappa;
    choked_factor =
        std::sqrt(kappa / R) * std::pow(2.0 / (kappa + 1.0), (kappa + 1.0) / (2.0 * (kappa - 1.0)));
    subsonic_factor = 2.0 * kappa / ((kappa - 1.0) * R);
    linear_slope = linear_ratio < 1.0 ? subsonic_psi(linear_ratio) / (1.0 - linear_ratio) : 0.0;
  }

  // Subsonic flow function psi(r) = sqrt(2 kappa/((kappa-1) R) (r^(2/kappa) -
  // r^((kappa+1)/kappa))), the closed form of eq 20's Ma (1 + (kappa-1)/2
  // Ma^2)^(-(kappa+1)/(2(kappa-1))) sqrt(kappa/R): with q = r^(1/kappa), (1 + (kappa-1)/2 Ma^2) =
  // q/r, and the product reduces to q (q - r).
  double subsonic_psi(double r) const {
    const double q = std::pow(r, inv_kappa);
    return std::sqrt(subsonic_factor * q * (q - r));
  }

  // Mass-flow density |mdot| / (C_d A p_u / sqrt(T_u)) at pressure ratio r in [0, 1].
  double psi(double r) const {
    if (r <= critical_ratio) return choked_factor;  // eq 20: Ma = 1, choked
    if (r < linear_ratio) return subsonic_psi(r);   // eq 20: subsonic
    return linear_slope * (1.0 - r);                // regularised near r = 1
  }
};

// eq (19): mdot = C_d A p_u sqrt(kappa/(R T_u)) Ma (1 + (kappa-1)/2 Ma^2)^(...), signed 1 -> 2.
// `T_inlet_1` / `T_inlet_2` are the temperatures used when side 1 / side 2 is upstream.
inline double orifice_flow(const FlowConstants& c, double effective_area, double p1,
                           double T_inlet_1, double p2, double T_inlet_2) {
  if (effective_area <= 0.0) return 0.0;
  if (p1 >= p2) {
    if (p1 <= 0.0) return 0.0;
    return effective_area * p1 * c.psi(p2 / p1) / std::sqrt(T_inlet_1);
  }
  if (p2 <= 0.0) return 0.0;
  return -effective_area * p2 * c.psi(p1 / p2) / std::sqrt(T_inlet_2);
}

// The textbook form of eqs 19-20 (Mach number first), without regularisation: the independent
// reference the tests compare orifice_flow() with.
inline double orifice_flow_reference(double kappa, double R, double cda, double p_u, double T_u,
                                     double p_d) {
  const double r = p_d / p_u;
  const double r_cr = std::pow(2.0 / (kappa + 1.0), kappa / (kappa - 1.0));
  const double mach =
      r <= r_cr ? 1.0
                : std::sqrt(2.0 / (kappa - 1.0) * (std::pow(r, -(kappa - 1.0) / kappa) - 1.0));
  return cda * p_u * std::sqrt(kappa / (R * T_u)) * mach *
         std::pow(1.0 + 0.5 * (kappa - 1.0) * mach * mach, -(kappa + 1.0) / (2.0 * (kappa - 1.0)));
}

}  // namespace paa
