// model.h: the state layout and the one right-hand side of the absorber (MODEL.md 2-6).
//
// Contract: a Model is built once per simulation from the immutable Device, effect values
// (core/effects.h), ModelOptions and drive; it is then const and may be shared by threads.
// Everything that changes during a simulation is either the continuous state y (layout below)
// or the discrete Mode (valve, friction direction). rhs() allocates nothing and returns false
// for a non-physical state (mass, energy or volume not positive) so that an integrator can
// reject the trial step.
//
// The device values the right-hand side reads are kept in one flat array indexed by
// ModelParameter, each a registry key (model_parameter_key). A parameter change makes a new
// Model: with_parameter() (what the forward sensitivities difference, optim/forward_sensitivity.h);
// a Model is never changed in place.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "core/device.h"
#include "core/drives.h"
#include "core/effects.h"
#include "core/names.h"
#include "core/valve_flow.h"

namespace paa {

// State layout. Energy model: kGasC/kGasD hold the internal energies U_C, U_D [J];
// constant-polytropic model: the pressures p_C, p_D [Pa].
enum StateIndex : int {
  kMassC = 0,         // [kg] m_C
  kMassD = 1,         // [kg] m_D
  kGasC = 2,          // [J] U_C or [Pa] p_C
  kGasD = 3,          // [J] U_D or [Pa] p_D
  kWorkGas = 4,       // [J] int F_gas zdot dt: work done on the gas force by the drive
  kWorkFriction = 5,  // [J] int F_friction zdot dt (Coulomb and viscous)
  kHeat = 6,          // [J] int (Q_C + Q_D) dt: heat the gas gives to the walls
  kPosition = 7,      // [m] z, impact drive only
  kVelocity = 8,      // [m/s] zdot, impact drive only
};
constexpr int kKinematicStates = 7;
constexpr int kImpactStates = 9;
// The wall_heating effect's wall temperatures T_w,C, T_w,D [K] follow the drive's states (at
// Model::wall_state() and the next index), present only when the effect is on: a run without
// it has the layout above, bit for bit.
constexpr int kWallStates = 2;
constexpr int kMaxStates = kImpactStates + kWallStates;

// The device values the right-hand side reads (Model::parameter()); the effects' values are
// read from the EffectValues the model holds. Each is the registry key model_parameter_key()
// names (core/parameters.h); V_C0 and V_D0 include the dead_volume effect.
enum ModelParameter : int {
  kPValveArea = 0,  // [m^2] A_v                    device.valve_area
  kPDischarge,      // [-] C_d                      device.discharge_coefficient
  kPFriction,       // [N] f_f                      device.friction
  kPHeatTransfer,   // [W/(m^2 K)] alpha            device.heat_transfer_coefficient
  kPVolumeC0,       // [m^3] V_C0 (+ dead volume)   device.volume_C0
  kPVolumeD0,       // [m^3] V_D0 (+ dead volume)   device.volume_D0
  kPBodyMass,       // [kg] impact: body mass M     test.mass
  kNumModelParameters
};
// The registry key of each model parameter, the one table used both ways
// (kModelParameterKeys.find("device.friction") -> kPFriction).
constexpr NameTable<ModelParameter, kNumModelParameters> kModelParameterKeys{{{
    {kPValveArea, "device.valve_area"},
    {kPDischarge, "device.discharge_coefficient"},
    {kPFriction, "device.friction"},
    {kPHeatTransfer, "device.heat_transfer_coefficient"},
    {kPVolumeC0, "device.volume_C0"},
    {kPVolumeD0, "device.volume_D0"},
    {kPBodyMass, "test.mass"},
}}};
// The registry key of a model parameter ("device.valve_area", ..., "test.mass").
const char* model_parameter_key(ModelParameter p);

// The discrete state of the hybrid system.
struct Mode {
  bool valve_open = false;  // the valve itself (A_v applied), after any dead time
  // [-] the open valve's flow area as a fraction of A_v: 1 for the relay's valve; the Ipopt
  // bound's continuous control u(t) in [0, 1] (optim/valve_optimal_control.h).
  double valve_opening = 1.0;
  int friction_sign = 1;          // impact: +1 moving in, -1 moving out (exact Coulomb law)
  int drive_segment = -1;         // kinematic: the piece of the drive between knots (-1: from t)
  mutable size_t table_hint = 0;  // kinematic table lookup cache (no physical meaning)
};

// Everything derived from a state at one instant, for events, outputs and figures.
struct Observables {
  double z = 0, zdot = 0, zddot = 0;  // [m], [m/s], [m/s^2]
  double V_C = 0, V_D = 0;            // [m^3]
  double p_C = 0, p_D = 0;            // [Pa]
  double T_C = 0, T_D = 0;            // [K]
  double m_C = 0, m_D = 0;            // [kg]
  double F_gas = 0;                   // [N] eq (1-5): p_C A1 - p_D (A1 - A2) - p_a A2
  double F_friction = 0;              // [N] Coulomb or Stribeck (+ viscous)
  double F_inertia = 0;               // [N] piston mass times zddot (piston_inertia effect)
  double F_e = 0;                     // [N] reaction force F_gas + F_f (+ inertia)
  double mdot_valve = 0;              // [kg/s] C -> D through valve and seal leak
  double mdot_rod = 0;                // [kg/s] D -> ambient
};

// The cheap subset of Observables the event functions and peak monitors need (no flows).
struct ForceState {
  double z = 0, zdot = 0;   // [m], [m/s]
  double p_C = 0, p_D = 0;  // [Pa]
  double F_gas = 0;         // [N]
  double F_friction = 0;    // [N] Coulomb (+ viscous), as in Observables
  double zddot = 0;         // [m/s^2] the kinematic drive's (an impact's: not computed)
};

// The gas temperatures of a state and their rates along the solution.
struct TemperatureState {
  double T_C = 0, T_D = 0;    // [K]
  double dT_C = 0, dT_D = 0;  // [K/s] (0 when no derivative was given)
};

// The rates of the pressures and of F_gas along the solution.
struct ForceRates {
  double dp_C = 0, dp_D = 0;  // [Pa/s]
  double dF_gas = 0;          // [N/s]
};

class Model {
 public:
  Model(const Device& device, const EffectValues& effects, const ModelOptions& options,
        const DriveSpec& drive);

  // This model with one parameter set to `value` (its other values, geometry and drive shared).
  Model with_parameter(ModelParameter p, double value) const;

  bool is_impact() const { return impact_; }
  int size() const { return wall_state() + (walls_ ? kWallStates : 0); }
  // The index of T_w,C (T_w,D follows) when has_walls(): after the drive's states.
  int wall_state() const { return impact_ ? kImpactStates : kKinematicStates; }
  // The wall_heating effect is on: C_w > 0 and the energy model (the polytropic model has no
  // heat flow). Assumption: C_w = 0 (unset) is off, the walls held at T_a (MODEL.md eq 12).
  bool has_walls() const { return walls_; }
  // [K] the wall temperatures of a state (T_a for both without the effect).
  void wall_temperatures(const double* y, double* T_wC, double* T_wD) const;
  // [J] the heat the walls store over T_a: C_w (T_w,C - T_a + T_w,D - T_a) (0 without them).
  double wall_energy(const double* y) const;
  const Device& device() const { return device_; }
  const EffectValues& effects() const { return effects_; }
  const ModelOptions& options() const { return options_; }
  const ChamberGeometry& geometry() const { return geom_; }
  const KinematicMotion* motion() const { return motion_.get(); }
  double body_mass() const { return params_[kPBodyMass]; }
  double impact_speed() const { return impact_speed_; }
  double parameter(ModelParameter p) const { return params_[p]; }
  // [kg] the piston and rod mass of the piston_inertia effect (0 without it).
  double piston_mass() const;

  // Initial state: both chambers at their initial pressure and temperature, z and zdot from
  // the drive (impact: z = 0, zdot = v0), the work and heat integrals at zero. False (with
  // the reason in `why`) when the drive's start empties a chamber: a non-physical start, a
  // status of the run, never an exception.
  bool initial_state(const InitialState& initial, double t0, double* y,
                     std::string* why = nullptr) const;

  // dy/dt. Returns false (ydot unspecified) for a non-physical state.
  bool rhs(double t, const double* y, const Mode& mode, double* ydot) const;

  // The observables of a state (no derivative needed except zddot of the impact, computed
  // from the force balance).
  Observables observe(double t, const double* y, const Mode& mode) const;

  // z, zdot, pressures and forces only: what events and monitors evaluate many times a step.
  // `direction` (+1 / -1) takes the Coulomb law's one-sided limit for motion in that direction
  // where the kinematic drive's zdot is zero at a reversal (a peak of F_e lies on one side of
  // it); 0 takes sgn(zdot). The impact's direction is its mode (friction_sign).
  ForceState forces(double t, const double* y, const Mode& mode, int direction = 0) const;
  // The same and, from the state's derivative ydot, the rates of the pressures and of F_gas
  // (rates may be null): one evaluation for the events with their rates and the monitors.
  ForceState forces(double t, const double* y, const double* ydot, const Mode& mode, int direction,
                    ForceRates* rates) const;
  // The same and the gas temperatures (with their rates when ydot is given) into
  // *temperatures, on one evaluation of the drive and the chambers: what the figure monitor
  // needs at each point (the values are those of forces() and temperatures(), bit for bit).
  ForceState forces(double t, const double* y, const double* ydot, const Mode& mode, int direction,
                    ForceRates* rates, TemperatureState* temperatures) const;
  // forces() without the friction (F_friction = 0; the other fields and the rates as
  // forces()): what a kinematic run's event function (the relay's, on F_gas) needs.
  ForceState gas_forces(double t, const double* y, const double* ydot, const Mode& mode,
                        ForceRates* rates) const;
  // F_e [N] of a ForceState, as Observables::F_e.
  double reaction_force(const ForceState& f) const {
    return reaction_force(f.F_gas, f.F_friction, f.zddot);
  }

  // The direction of motion over [ta, tb] inside which the drive does not reverse: the
  // impact's mode, or the sign of the kinematic drive's zdot at the middle (+1, -1, 0).
  int direction_over(double ta, double tb, const Mode& mode) const;

  // dF_gas/dt along the solution, from a state and its derivative (eqs 1-5 and 8, 9).
  double gas_force_rate(double t, const double* y, const double* ydot, const Mode& mode) const;
  // dF_f/dt along an impact within one mode: Coulomb friction is constant there, the viscous
  // and Stribeck parts change with zddot (0 for a kinematic drive, whose F_f does not act on
  // the state).
  double friction_rate(const double* y, const double* ydot, const Mode& mode) const;
  // [N] the magnitude of the seal friction's law at speed zdot (before its sign and the
  // viscous term): f_f, or the stribeck_friction law f_f + (F_s - f_f) exp(-(zdot/v_st)^2).
  double friction_level(double zdot) const;
  // The stribeck_friction effect is on (F_s > 0 and v_st > 0; decided at construction).
  bool stribeck() const { return stribeck_; }
  // [N] the friction at rest that holds a stopped impact: F_s of the stribeck_friction effect,
  // else f_f (assumption of simulate.h: static friction is the friction level at zero speed).
  double static_friction() const;

  // Time derivatives of p_C, p_D along the solution (for locating pressure and force peaks
  // inside a step), from a state and its derivative.
  void pressure_rates(double t, const double* y, const double* ydot, const Mode& mode, double* dp_C,
                      double* dp_D) const;

  // The gas temperatures of a state and, from its derivative ydot (may be null), their rates
  // (for locating temperature peaks inside a step: the seals' limit).
  TemperatureState temperatures(double t, const double* y, const double* ydot,
                                const Mode& mode) const;

  // Total internal energy U_C + U_D [J] (energy model; for the polytropic model the same
  // formula m c_v T evaluated from the gas law).
  double internal_energy(double t, const double* y, const Mode& mode) const;

  // Per-component magnitudes for the integrators' absolute tolerances.
  void state_scales(const double* y0, double* scale) const;

 private:
  // F_f [N]: Coulomb (+ viscous) friction at speed zdot in the given mode (direction: see
  // forces()).
  double friction_force(double zdot, const Mode& mode, int direction = 0) const;
  // F_e [N], eq (5): F_gas + F_f plus the piston's inertia m zddot (impact: the force balance
  // (M + m) zddot = -(F_gas + F_f) gives F_e = (F_gas + F_f) M / (M + m)).
  double reaction_force(double F_gas, double F_friction, double zddot) const;
  void kinematics(double t, const double* y, const Mode& mode, double* z, double* zdot,
                  double* zddot) const;
  // The one conversion of a state to the chambers' gas (below).
  struct Chambers;
  template <bool kDivide, bool kTemperatures>
  Chambers chambers(const double* y, double z) const;
  // forces() and its variants: the friction when kFriction, the temperatures when
  // `temperatures` is not null.
  template <bool kFriction>
  ForceState forces_of(double t, const double* y, const double* ydot, const Mode& mode,
                       int direction, ForceRates* rates, TemperatureState* temperatures) const;
  // The temperatures of chambers `c` (kTemperatures) at drive speed zdot, and their rates
  // from ydot (may be null).
  TemperatureState temperatures_of(const Chambers& c, const double* y, const double* ydot,
                                   double zdot) const;

  Device device_;
  EffectValues effects_;
  ModelOptions options_;
  ChamberGeometry geom_;
  FlowConstants flow_;
  std::array<double, kNumModelParameters> params_{};
  bool impact_ = false;
  bool walls_ = false;
  bool stribeck_ = false;
  double impact_speed_ = 0.0;
  std::shared_ptr<const KinematicMotion> motion_;  // null for the impact drive
  double r_over_cv_ = 0.0;                         // R / c_v = kappa' - 1
};

}  // namespace paa
