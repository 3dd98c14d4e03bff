// device.h: the immutable description of an absorber, its gas and its controller (MODEL.md
// sections 1-5). The switchable effects of RECORDINGS.md are values of the effect registry
// (core/effects.h), not fields here.
//
// Contract: a Device is plain data, shared read-only by every simulation and thread.
// Nothing here allocates or integrates; validate() checks a programmer-built Device
// (config.h checks user input with file and key names before it ever gets here).
#pragma once

#include <string>
#include <vector>

#include "core/effects.h"
#include "core/names.h"

namespace paa {

struct Gas {
  double R = 296.8;    // [J/(kg K)] specific gas constant (Table 1)
  double cv = 743.0;   // [J/(kg K)] specific heat at constant volume
  double cp = 1039.0;  // [J/(kg K)] specific heat at constant pressure
  double kappa = 1.4;  // [-] isentropic exponent used in the valve law only (MODEL.md 3)
  // kappa' = 1 + R/cv: the adiabatic exponent of the energy model (MODEL.md 2).
  double kappa_energy() const { return 1.0 + R / cv; }
};

struct Ambient {
  double pressure = 100e3;     // [Pa] absolute
  double temperature = 292.0;  // [K] the walls stay at this temperature
};

// MODEL.md section 1, Table 1 defaults.
struct Geometry {
  double bore = 0.032;            // [m] D
  double piston_area = 8.042e-4;  // [m^2] A1
  double rod_area = 7.854e-5;     // [m^2] A2
  double volume_C0 = 9.402e-5;    // [m^3] head-side chamber C at z = 0
  double volume_D0 = 1.165e-5;    // [m^3] rod-side chamber D at z = 0
  double stroke = 0.1;            // [m] usable stroke s, z in [0, s]
};

struct Device {
  Geometry geometry;
  double valve_area = 3.0e-6;               // [m^2] A_v when open (assumed, MODEL.md 1); 0 = sealed
  double discharge_coefficient = 0.6;       // [-] C_d
  double friction = 15.0;                   // [N] Coulomb seal friction f_f (assumed)
  double heat_transfer_coefficient = 20.0;  // [W/(m^2 K)] alpha
  Gas gas;
  Ambient ambient;
};

// Relay with hysteresis on |F_gas| (MODEL.md 5).
struct Controller {
  double force_ref = 300.0;    // [N] F_ref ("CTRL")
  double hysteresis = 10.0;    // [N] Delta F: opens above F_ref + dF, closes below F_ref - dF
  double sample_period = 0.0;  // [s] T_s; 0 = ideal continuous relay
  double delay = 0.0;          // [s] tau, valve dead time after its command
  // [s] least time between two relay commands (a valve's minimum dwell); 0 = none. The ideal
  // relay defers a change due earlier to the end of the dwell (and decides there on the force
  // then), the sampled one to its first tick after it.
  double min_dwell = 0.0;
  // The adaptive schedule (issue 12): F_ref as a function of the impact speed the controller
  // measures, v_measured = v0 (1 + speed_error), linear between the points and clamped at the
  // ends ([controller.force_ref_schedule]). Empty: force_ref for every impact. An impact only.
  std::vector<double> schedule_speed;      // [m/s] strictly increasing, > 0
  std::vector<double> schedule_force_ref;  // [N] one per speed
  double speed_error = 0.0;                // [-] relative error of the measured impact speed
};

// Initial gas state of both chambers (absolute pressure, temperature).
struct InitialState {
  double pressure_C = 0.5e6;     // [Pa]
  double pressure_D = 0.5e6;     // [Pa]
  double temperature_C = 292.0;  // [K]
  double temperature_D = 292.0;  // [K]
};

enum class GasModel {
  kEnergy,      // MODEL.md 2: mass and energy balances with wall heat transfer (baseline)
  kPolytropic,  // MODEL.md 2: dp/dt = n p (mdot/m - Vdot/V), the paper's Figure 9 comparison
};

constexpr NameTable<GasModel, 2> kGasModelNames{{{
    {GasModel::kEnergy, "energy"},
    {GasModel::kPolytropic, "polytropic"},
}}};

// Modelling choices MODEL.md leaves to the implementation; each is stated where it is used.
struct ModelOptions {
  GasModel gas_model = GasModel::kEnergy;
  double polytropic_exponent = 1.4;  // [-] n of the constant-polytropic model
  // Paper eq 19 takes T_0 = max(T_C, T_D) in the valve law; the baseline uses the upstream
  // chamber's temperature (MODEL.md 3).
  bool inlet_temperature_max = false;
  // Above this pressure ratio the sqrt(1 - r) flow law is replaced by a straight line through
  // mdot = 0 (MODEL.md 3 allows it): keeps the right-hand side Lipschitz at r = 1.
  double linear_flow_ratio = 0.999;
  // Kinematic drives only: F_f = f_f tanh(zdot / v_s) when > 0, exact sign otherwise. The
  // impact drive always uses exact Coulomb friction with stick detection (simulate.h).
  double friction_smoothing_speed = 0.0;  // [m/s]
};

// Chamber volumes and wetted areas (MODEL.md 1-2), derived once from a Device.
struct ChamberGeometry {
  double A1 = 0.0;            // [m^2] piston area
  double A2 = 0.0;            // [m^2] rod area
  double AD = 0.0;            // [m^2] annulus A1 - A2
  double VC0 = 0.0;           // [m^3] C at z = 0, dead volume included
  double VD0 = 0.0;           // [m^3] D at z = 0, dead volume included
  double bore = 0.0;          // [m]
  double rod_diameter = 0.0;  // [m] sqrt(4 A2 / pi)
};

// With the dead_volume effect's volumes added to V_C0 and V_D0.
ChamberGeometry chamber_geometry(const Device& device, const EffectValues& effects);

// Programmer-error check of a Device built in code: returns an empty string when valid,
// otherwise the first rule broken (config.h turns user input errors into exceptions first).
std::string validate(const Device& device);

}  // namespace paa
