// model.cpp: the one right-hand side (MODEL.md 2-6) and what is derived from a state.
#include "core/model.h"

#include <cmath>

#include "core/check.h"

namespace paa {

namespace {

// The effect terms of the right-hand side (core/effects.h: their hook is kRightHandSide; the
// dead volume is in the geometry, core/device.cpp).
constexpr int kSealLeak = effect_parameter("seal_leakage.leak_area");   // [m^2]
constexpr int kRodLeak = effect_parameter("rod_leakage.leak_area");     // [m^2]
constexpr int kViscous = effect_parameter("viscous_friction.damping");  // [N s/m]
constexpr int kPistonMass = effect_parameter("piston_inertia.mass");    // [kg]
constexpr int kConvective = effect_parameter("convective_heat_transfer.speed_coefficient");
constexpr int kBreakaway = effect_parameter("stribeck_friction.breakaway_force");     // [N] F_s
constexpr int kWallCapacity = effect_parameter("wall_heating.heat_capacity");         // [J/K] C_w
constexpr int kWallConductance = effect_parameter("wall_heating.conductance");        // [W/K] G
constexpr int kStribeckSpeed = effect_parameter("stribeck_friction.stribeck_speed");  // [m/s]
constexpr int kStribeckEffect = find_effect("stribeck_friction");
constexpr int kWallEffect = find_effect("wall_heating");

}  // namespace

const char* model_parameter_key(ModelParameter p) { return kModelParameterKeys.name(p); }

// The gas of both chambers at a state: eqs (8, 9) for the volumes and the ideal gas law,
// p = m R T / V = (R / c_v) U / V (energy model) or the state's own pressures (polytropic).
// Written once for every caller; the right-hand side divides by V (kDivide), the observers
// multiply by the reciprocal they share with the pressure rates: the two differ in the last
// bit, and each caller keeps the rounding its results have always had.
struct Model::Chambers {
  double V_C = 0, V_D = 0;        // [m^3]
  double inv_VC = 0, inv_VD = 0;  // [1/m^3] (observers only)
  double p_C = 0, p_D = 0;        // [Pa]
  double T_C = 0, T_D = 0;        // [K] (kTemperatures only)
};

template <bool kDivide, bool kTemperatures>
Model::Chambers Model::chambers(const double* y, double z) const {
  Chambers c;
  c.V_C = params_[kPVolumeC0] - geom_.A1 * z;
  c.V_D = params_[kPVolumeD0] + geom_.AD * z;
  const Gas& gas = device_.gas;
  if (options_.gas_model == GasModel::kEnergy) {
    if constexpr (kDivide) {
      c.p_C = r_over_cv_ * y[kGasC] / c.V_C;
      c.p_D = r_over_cv_ * y[kGasD] / c.V_D;
    } else {
      c.inv_VC = 1.0 / c.V_C;
      c.inv_VD = 1.0 / c.V_D;
      c.p_C = r_over_cv_ * y[kGasC] * c.inv_VC;
      c.p_D = r_over_cv_ * y[kGasD] * c.inv_VD;
    }
    if constexpr (kTemperatures) {
      c.T_C = y[kGasC] / (y[kMassC] * gas.cv);
      c.T_D = y[kGasD] / (y[kMassD] * gas.cv);
    }
  } else {
    if constexpr (!kDivide) {
      c.inv_VC = 1.0 / c.V_C;
      c.inv_VD = 1.0 / c.V_D;
    }
    c.p_C = y[kGasC];
    c.p_D = y[kGasD];
    if constexpr (kTemperatures) {
      c.T_C = c.p_C * c.V_C / (y[kMassC] * gas.R);
      c.T_D = c.p_D * c.V_D / (y[kMassD] * gas.R);
    }
  }
  return c;
}

Model::Model(const Device& device, const EffectValues& effects, const ModelOptions& options,
             const DriveSpec& drive)
    : device_(device),
      effects_(effects),
      options_(options),
      geom_(chamber_geometry(device, effects)),
      flow_(device.gas.kappa, device.gas.R, options.linear_flow_ratio),
      impact_(drive.kind == DriveKind::kImpact),
      walls_(effects.active(kWallEffect) && options.gas_model == GasModel::kEnergy),
      stribeck_(effects.active(kStribeckEffect)),
      r_over_cv_(device.gas.R / device.gas.cv) {
  params_[kPValveArea] = device.valve_area;
  params_[kPDischarge] = device.discharge_coefficient;
  params_[kPFriction] = device.friction;
  params_[kPHeatTransfer] = device.heat_transfer_coefficient;
  params_[kPVolumeC0] = geom_.VC0;
  params_[kPVolumeD0] = geom_.VD0;
  params_[kPBodyMass] = impact_ ? drive.impact.mass : 0.0;
  impact_speed_ = impact_ ? drive.impact.speed : 0.0;
  if (!impact_) motion_ = std::make_shared<const KinematicMotion>(drive);
}

Model Model::with_parameter(ModelParameter p, double value) const {
  PAA_CHECK(p >= 0 && p < kNumModelParameters, "a model parameter in range");
  Model m = *this;
  m.params_[p] = value;
  return m;
}

double Model::piston_mass() const { return effects_[kPistonMass]; }

void Model::wall_temperatures(const double* y, double* T_wC, double* T_wD) const {
  const double T_a = device_.ambient.temperature;
  *T_wC = walls_ ? y[wall_state()] : T_a;
  *T_wD = walls_ ? y[wall_state() + 1] : T_a;
}

double Model::wall_energy(const double* y) const {
  if (!walls_) return 0.0;
  const double T_a = device_.ambient.temperature;
  return effects_[kWallCapacity] * ((y[wall_state()] - T_a) + (y[wall_state() + 1] - T_a));
}

void Model::kinematics(double t, const double* y, const Mode& mode, double* z, double* zdot,
                       double* zddot) const {
  if (impact_) {
    *z = y[kPosition];
    *zdot = y[kVelocity];
    *zddot = 0.0;  // filled by the force balance where needed
  } else {
    motion_->evaluate(t, z, zdot, zddot, &mode.table_hint, mode.drive_segment);
  }
}

double Model::friction_level(double zdot) const {
  // The stribeck_friction effect (RECORDINGS.md): f_f + (F_s - f_f) exp(-(zdot/v_st)^2).
  // Assumption: F_s or v_st unset (0) means the effect is off (the Coulomb level f_f at every
  // speed); F_s = f_f gives the same law. F_s < f_f is computed as given, a dip below f_f at low
  // speed that is not this effect (the config warns: check_cross_rules, core/parameters.cpp).
  const double f_f = params_[kPFriction];
  if (!stribeck()) return f_f;
  const double r = zdot / effects_[kStribeckSpeed];
  return f_f + (effects_[kBreakaway] - f_f) * std::exp(-r * r);
}

double Model::static_friction() const {
  return stribeck() ? effects_[kBreakaway] : params_[kPFriction];
}

double Model::friction_force(double zdot, const Mode& mode, int direction) const {
  // eq (3): Coulomb seal friction (the impact's direction is a mode, see simulate.h) at the
  // level of the stribeck_friction effect, plus the viscous_friction effect.
  const double f = friction_level(zdot);
  double F_f;
  if (impact_) {
    F_f = f * mode.friction_sign;
  } else if (options_.friction_smoothing_speed > 0.0) {
    F_f = f * std::tanh(zdot / options_.friction_smoothing_speed);
  } else if (direction != 0) {
    F_f = f * direction;  // the one-sided limit at a reversal
  } else {
    F_f = zdot > 0.0 ? f : (zdot < 0.0 ? -f : 0.0);
  }
  return F_f + effects_[kViscous] * zdot;
}

double Model::reaction_force(double F_gas, double F_friction, double zddot) const {
  // The impact's zddot comes from the force balance; the kinematic one from the drive.
  const double m = effects_[kPistonMass];
  if (impact_) zddot = -(F_gas + F_friction) / (params_[kPBodyMass] + m);
  return F_gas + F_friction + m * zddot;
}

int Model::direction_over(double ta, double tb, const Mode& mode) const {
  if (impact_) return mode.friction_sign;
  double z, zdot, zddot;
  motion_->evaluate(0.5 * (ta + tb), &z, &zdot, &zddot, &mode.table_hint, mode.drive_segment);
  return zdot > 0.0 ? 1 : (zdot < 0.0 ? -1 : 0);
}

double Model::gas_force_rate(double t, const double* y, const double* ydot,
                             const Mode& mode) const {
  ForceRates r;
  forces(t, y, ydot, mode, 0, &r);
  return r.dF_gas;
}

double Model::friction_rate(const double* y, const double* ydot, const Mode& mode) const {
  if (!impact_) return 0.0;
  double rate = effects_[kViscous] * ydot[kVelocity];
  if (stribeck()) {
    // d/dt of sign (F_s - f_f) exp(-(v/v_st)^2) = sign (F_s - f_f) e (-2 v / v_st^2) vdot.
    const double v = y[kVelocity], v_st = effects_[kStribeckSpeed];
    const double excess =
        (effects_[kBreakaway] - params_[kPFriction]) * std::exp(-(v / v_st) * (v / v_st));
    rate += mode.friction_sign * excess * (-2.0 * v / (v_st * v_st)) * ydot[kVelocity];
  }
  return rate;
}

bool Model::rhs(double t, const double* y, const Mode& mode, double* ydot) const {
  const Gas& gas = device_.gas;
  const double* p = params_.data();
  double z, zdot, zddot;
  kinematics(t, y, mode, &z, &zdot, &zddot);

  const double V_C = p[kPVolumeC0] - geom_.A1 * z;  // eqs (8, 9), checked before any division
  const double V_D = p[kPVolumeD0] + geom_.AD * z;
  const double dV_C = -geom_.A1 * zdot;
  const double dV_D = geom_.AD * zdot;
  const double m_C = y[kMassC], m_D = y[kMassD];
  if (!(V_C > 0.0 && V_D > 0.0 && m_C > 0.0 && m_D > 0.0 && y[kGasC] > 0.0 && y[kGasD] > 0.0))
    return false;
  const Chambers c = chambers<true, true>(y, z);
  const double p_C = c.p_C, p_D = c.p_D, T_C = c.T_C, T_D = c.T_D;
  const bool energy = options_.gas_model == GasModel::kEnergy;

  // eqs (19, 20): valve and seal leak in parallel (same law, areas add: C_d A_v + A_leak).
  const double valve_area =
      (mode.valve_open ? p[kPDischarge] * (p[kPValveArea] * mode.valve_opening) : 0.0) +
      effects_[kSealLeak];
  double T_in_C = T_C, T_in_D = T_D;
  if (options_.inlet_temperature_max) T_in_C = T_in_D = std::max(T_C, T_D);  // paper eq 19
  const double mdot = orifice_flow(flow_, valve_area, p_C, T_in_C, p_D, T_in_D);
  // rod_leakage: D <-> ambient. Assumed: gas that leaks in is nitrogen at T_a.
  const double T_a = device_.ambient.temperature, p_a = device_.ambient.pressure;
  const double mdot_rod = orifice_flow(flow_, effects_[kRodLeak], p_D, T_D, p_a, T_a);

  ydot[kMassC] = -mdot;
  ydot[kMassD] = mdot - mdot_rod;

  // Heat to the walls, eq (12), with the wetted areas of MODEL.md 2.
  double Q_C = 0.0, Q_D = 0.0;
  if (energy) {
    const double alpha = p[kPHeatTransfer] + effects_[kConvective] * std::abs(zdot);
    const double L_C = V_C / geom_.A1, L_D = V_D / geom_.AD;
    const double A_C = M_PI * geom_.bore * L_C + 2.0 * geom_.A1;
    const double A_D = M_PI * geom_.bore * L_D + 2.0 * geom_.AD + M_PI * geom_.rod_diameter * L_D;
    // wall_heating: the gas exchanges heat with its wall at T_w instead of T_a, and the wall
    // with ambient through G: C_w dT_w/dt = Q - G (T_w - T_a). Without the effect T_w = T_a
    // (the same expression, bit for bit).
    double T_wC = T_a, T_wD = T_a;
    if (walls_) {
      T_wC = y[wall_state()];
      T_wD = y[wall_state() + 1];
    }
    Q_C = alpha * A_C * (T_C - T_wC);
    Q_D = alpha * A_D * (T_D - T_wD);
    if (walls_) {
      const double C_w = effects_[kWallCapacity], G = effects_[kWallConductance];
      ydot[wall_state()] = (Q_C - G * (T_wC - T_a)) / C_w;
      ydot[wall_state() + 1] = (Q_D - G * (T_wD - T_a)) / C_w;
    }
    // Energy balances, eqs (10-18): the enthalpy is the upstream chamber's (eq 17).
    const double h = gas.cp * (mdot >= 0.0 ? T_C : T_D);
    const double h_rod = gas.cp * (mdot_rod >= 0.0 ? T_D : T_a);
    ydot[kGasC] = -p_C * dV_C - Q_C - mdot * h;
    ydot[kGasD] = -p_D * dV_D - Q_D + mdot * h - mdot_rod * h_rod;
  } else {
    // Constant-polytropic comparison model: dp/dt = n p (mdot_k/m_k - Vdot_k/V_k).
    const double n = options_.polytropic_exponent;
    ydot[kGasC] = n * p_C * (ydot[kMassC] / m_C - dV_C / V_C);
    ydot[kGasD] = n * p_D * (ydot[kMassD] / m_D - dV_D / V_D);
  }

  // Forces, eqs (1-5).
  const double F_gas = p_C * geom_.A1 - p_D * geom_.AD - p_a * geom_.A2;
  const double F_f = friction_force(zdot, mode);
  ydot[kWorkGas] = F_gas * zdot;
  ydot[kWorkFriction] = F_f * zdot;
  ydot[kHeat] = Q_C + Q_D;
  if (impact_) {
    ydot[kPosition] = zdot;
    ydot[kVelocity] = -(F_gas + F_f) / (p[kPBodyMass] + effects_[kPistonMass]);  // MODEL.md 6
  }
  return true;
}

Observables Model::observe(double t, const double* y, const Mode& mode) const {
  Observables o;
  kinematics(t, y, mode, &o.z, &o.zdot, &o.zddot);
  const double* p = params_.data();
  // As forces() computes them (the events and the outputs see the same pressures).
  const Chambers c = chambers<false, true>(y, o.z);
  o.V_C = c.V_C;
  o.V_D = c.V_D;
  o.m_C = y[kMassC];
  o.m_D = y[kMassD];
  o.p_C = c.p_C;
  o.p_D = c.p_D;
  o.T_C = c.T_C;
  o.T_D = c.T_D;
  const double p_a = device_.ambient.pressure;
  o.F_gas = o.p_C * geom_.A1 - o.p_D * geom_.AD - p_a * geom_.A2;
  o.F_friction = friction_force(o.zdot, mode);
  if (impact_) o.zddot = -(o.F_gas + o.F_friction) / (p[kPBodyMass] + effects_[kPistonMass]);
  o.F_inertia = effects_[kPistonMass] * o.zddot;
  o.F_e = reaction_force(o.F_gas, o.F_friction, o.zddot);
  double T_in_C = o.T_C, T_in_D = o.T_D;
  if (options_.inlet_temperature_max) T_in_C = T_in_D = std::max(o.T_C, o.T_D);
  const double area =
      (mode.valve_open ? p[kPDischarge] * (p[kPValveArea] * mode.valve_opening) : 0.0) +
      effects_[kSealLeak];
  o.mdot_valve = orifice_flow(flow_, area, o.p_C, T_in_C, o.p_D, T_in_D);
  o.mdot_rod =
      orifice_flow(flow_, effects_[kRodLeak], o.p_D, o.T_D, p_a, device_.ambient.temperature);
  return o;
}

ForceState Model::forces(double t, const double* y, const Mode& mode, int direction) const {
  return forces(t, y, nullptr, mode, direction, nullptr);
}

ForceState Model::forces(double t, const double* y, const double* ydot, const Mode& mode,
                         int direction, ForceRates* rates) const {
  return forces_of<true>(t, y, ydot, mode, direction, rates, nullptr);
}

ForceState Model::forces(double t, const double* y, const double* ydot, const Mode& mode,
                         int direction, ForceRates* rates, TemperatureState* temperatures) const {
  return forces_of<true>(t, y, ydot, mode, direction, rates, temperatures);
}

ForceState Model::gas_forces(double t, const double* y, const double* ydot, const Mode& mode,
                             ForceRates* rates) const {
  return forces_of<false>(t, y, ydot, mode, 0, rates, nullptr);
}

template <bool kFriction>
ForceState Model::forces_of(double t, const double* y, const double* ydot, const Mode& mode,
                            int direction, ForceRates* rates,
                            TemperatureState* temperatures) const {
  ForceState f;
  kinematics(t, y, mode, &f.z, &f.zdot, &f.zddot);
  // The temperatures' variant computes the same pressures (kDivide false) and volumes.
  const Chambers c = temperatures ? chambers<false, true>(y, f.z) : chambers<false, false>(y, f.z);
  f.p_C = c.p_C;
  f.p_D = c.p_D;
  f.F_gas = f.p_C * geom_.A1 - f.p_D * geom_.AD - device_.ambient.pressure * geom_.A2;
  if constexpr (kFriction) f.F_friction = friction_force(f.zdot, mode, direction);
  if (rates) {
    if (options_.gas_model == GasModel::kEnergy) {
      // p = (R/c_v) U / V  =>  dp/dt = (R/c_v) (dU/dt - U dV/dt / V) / V.
      rates->dp_C = r_over_cv_ * (ydot[kGasC] + y[kGasC] * geom_.A1 * f.zdot * c.inv_VC) * c.inv_VC;
      rates->dp_D = r_over_cv_ * (ydot[kGasD] - y[kGasD] * geom_.AD * f.zdot * c.inv_VD) * c.inv_VD;
    } else {
      rates->dp_C = ydot[kGasC];
      rates->dp_D = ydot[kGasD];
    }
    rates->dF_gas = geom_.A1 * rates->dp_C - geom_.AD * rates->dp_D;  // p_a A2 is constant
  }
  if (temperatures) *temperatures = temperatures_of(c, y, ydot, f.zdot);
  return f;
}

void Model::pressure_rates(double t, const double* y, const double* ydot, const Mode& mode,
                           double* dp_C, double* dp_D) const {
  ForceRates r;
  forces(t, y, ydot, mode, 0, &r);
  *dp_C = r.dp_C;
  *dp_D = r.dp_D;
}

TemperatureState Model::temperatures(double t, const double* y, const double* ydot,
                                     const Mode& mode) const {
  double z = 0.0, zdot = 0.0, zddot = 0.0;
  kinematics(t, y, mode, &z, &zdot, &zddot);
  return temperatures_of(chambers<true, true>(y, z), y, ydot, zdot);
}

TemperatureState Model::temperatures_of(const Chambers& c, const double* y, const double* ydot,
                                        double zdot) const {
  TemperatureState s;
  s.T_C = c.T_C;
  s.T_D = c.T_D;
  if (ydot == nullptr) return s;
  const Gas& gas = device_.gas;
  if (options_.gas_model == GasModel::kEnergy) {
    // T = U / (m c_v): dT/dt = (dU/dt - c_v T dm/dt) / (m c_v).
    s.dT_C = (ydot[kGasC] - gas.cv * c.T_C * ydot[kMassC]) / (y[kMassC] * gas.cv);
    s.dT_D = (ydot[kGasD] - gas.cv * c.T_D * ydot[kMassD]) / (y[kMassD] * gas.cv);
  } else {
    // T = p V / (m R): dT/T = dp/p + dV/V - dm/m, with dV_C/dt = -A_1 zdot, dV_D/dt = A_D zdot.
    s.dT_C = c.T_C * (ydot[kGasC] / c.p_C - geom_.A1 * zdot / c.V_C - ydot[kMassC] / y[kMassC]);
    s.dT_D = c.T_D * (ydot[kGasD] / c.p_D + geom_.AD * zdot / c.V_D - ydot[kMassD] / y[kMassD]);
  }
  return s;
}

double Model::internal_energy(double t, const double* y, const Mode& mode) const {
  if (options_.gas_model == GasModel::kEnergy) return y[kGasC] + y[kGasD];
  const Observables o = observe(t, y, mode);
  const double k = device_.gas.cv / device_.gas.R;
  return k * (o.p_C * o.V_C + o.p_D * o.V_D);
}

bool Model::initial_state(const InitialState& initial, double t0, double* y,
                          std::string* why) const {
  Mode mode;
  double z = 0.0, zdot = impact_speed_, zddot = 0.0;
  if (!impact_) motion_->evaluate(t0, &z, &zdot, &zddot, &mode.table_hint);
  const Gas& gas = device_.gas;
  // The inverse of the conversion above: masses and energies from (p, T) at the start.
  const double V_C = params_[kPVolumeC0] - geom_.A1 * z;
  const double V_D = params_[kPVolumeD0] + geom_.AD * z;
  if (!(V_C > 0.0 && V_D > 0.0)) {
    if (why) *why = "initial displacement empties a chamber";
    return false;
  }
  y[kMassC] = initial.pressure_C * V_C / (gas.R * initial.temperature_C);
  y[kMassD] = initial.pressure_D * V_D / (gas.R * initial.temperature_D);
  if (options_.gas_model == GasModel::kEnergy) {
    y[kGasC] = y[kMassC] * gas.cv * initial.temperature_C;
    y[kGasD] = y[kMassD] * gas.cv * initial.temperature_D;
  } else {
    y[kGasC] = initial.pressure_C;
    y[kGasD] = initial.pressure_D;
  }
  y[kWorkGas] = y[kWorkFriction] = y[kHeat] = 0.0;
  if (impact_) {
    y[kPosition] = 0.0;
    y[kVelocity] = impact_speed_;
  }
  if (walls_) y[wall_state()] = y[wall_state() + 1] = device_.ambient.temperature;  // T_w(0) = T_a
  return true;
}

void Model::state_scales(const double* y0, double* scale) const {
  // Each chamber on its own scale (a small chamber D is not integrated at the precision of the
  // whole gas), floored at 1 % of the total so that a chamber that starts nearly empty still
  // has a meaningful absolute tolerance; the weights also grow with |y| (integrators).
  const double m = y0[kMassC] + y0[kMassD];
  const double gas_scale = y0[kGasC] + y0[kGasD];
  double energy = options_.gas_model == GasModel::kEnergy ? gas_scale : 0.0;
  if (energy == 0.0) {
    const double p0 = std::max(y0[kGasC], y0[kGasD]);
    energy = p0 * (geom_.VC0 + geom_.VD0) * device_.gas.cv / device_.gas.R;
  }
  // Work and heat integrals: the energy of the gas, or the kinetic energy of the impact.
  if (impact_) energy = std::max(energy, 0.5 * params_[kPBodyMass] * impact_speed_ * impact_speed_);
  scale[kMassC] = std::max(y0[kMassC], 0.01 * m);
  scale[kMassD] = std::max(y0[kMassD], 0.01 * m);
  scale[kGasC] = std::max(y0[kGasC], 0.01 * gas_scale);
  scale[kGasD] = std::max(y0[kGasD], 0.01 * gas_scale);
  scale[kWorkGas] = scale[kWorkFriction] = scale[kHeat] = energy;
  if (impact_) {
    scale[kPosition] = device_.geometry.stroke;
    scale[kVelocity] = impact_speed_;
  }
  if (walls_) scale[wall_state()] = scale[wall_state() + 1] = device_.ambient.temperature;
}

}  // namespace paa
