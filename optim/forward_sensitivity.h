// forward_sensitivity.h: CVODES forward sensitivities of the absorber model (core/model.h) on
// the part of the dynamics where the outputs are smooth functions of the parameters.
//
// Contract: kinematic_sensitivity() integrates a kinematic drive (sine, triangle, table) with
// the valve held in one state for the whole run (open or closed: no relay, so no switching
// surface that a parameter could move), together with the sensitivities s_j = dy/dp_j of the
// state to the model's rhs parameters (Model::params(): valve area, discharge coefficient,
// friction, heat transfer coefficient, V_C0, V_D0) and to the initial pressure (both chambers;
// an initial-condition sensitivity: s(0) = dy0/dp0, zero rhs derivative). It returns the energy
// per cycle (loop integral of F_e dz = increment of the work states kWorkGas + kWorkFriction,
// MODEL.md 6) and its derivatives. It never throws for a numerical failure (ok = false with
// the reason); invalid input (an impact drive) throws std::invalid_argument.
//
// Method: CVODES BDF + dense Newton, CV_STAGGERED corrector for the sensitivities, the
// sensitivity right-hand side f_y s_j + f_p_j by a centred directional difference of
// Model::rhs along (s_j, e_j) with step delta_j = 1e-6 |p_j| (what CVODES's own difference
// quotient does; written out so that the initial-pressure sensitivity, which has no rhs
// parameter, fits the same call), p = model.params().data() perturbed in place; the
// sensitivities take part in the error test (CVodeSetSensErrCon). Integration stops at every
// knot and cycle end of the drive (times that do not depend on the parameters, so the
// sensitivities are continuous across them) and restarts there.
#pragma once

#include <string>
#include <vector>

#include "core/names.h"
#include "core/simulate.h"

namespace paa {

// The parameters of the local sensitivity (the kinematic solver takes the first seven).
enum class SensitivityParameter {
  kVolumeC0,         // [m^3] device.volume_C0
  kVolumeD0,         // [m^3] device.volume_D0
  kInitialPressure,  // [Pa] initial.pressure, both chambers
  kValveArea,        // [m^2] device.valve_area
  kDischarge,        // [-] device.discharge_coefficient
  kFriction,         // [N] device.friction
  kHeatTransfer,     // [W/(m^2 K)] device.heat_transfer_coefficient
  kForceRef,         // [N] controller.force_ref (relay only: finite differences)
  kHysteresis,       // [N] controller.hysteresis (relay only: finite differences)
};
// Each is a registry key (core/parameters.h): its value, unit and physical range are the
// registry entry's (with_parameter and parameter_value go through its accessor). The one table
// used both ways (kSensitivityParameterKeys.find("device.friction") -> kFriction).
constexpr NameTable<SensitivityParameter, 9> kSensitivityParameterKeys{{{
    {SensitivityParameter::kVolumeC0, "device.volume_C0"},
    {SensitivityParameter::kVolumeD0, "device.volume_D0"},
    {SensitivityParameter::kInitialPressure, "initial.pressure"},
    {SensitivityParameter::kValveArea, "device.valve_area"},
    {SensitivityParameter::kDischarge, "device.discharge_coefficient"},
    {SensitivityParameter::kFriction, "device.friction"},
    {SensitivityParameter::kHeatTransfer, "device.heat_transfer_coefficient"},
    {SensitivityParameter::kForceRef, "controller.force_ref"},
    {SensitivityParameter::kHysteresis, "controller.hysteresis"},
}}};
const char* sensitivity_parameter_name(SensitivityParameter p);  // the registry key
constexpr int kNumSmoothParameters = 7;

struct KinematicSensitivity {
  bool ok = false;
  std::string message;                        // reason when !ok
  std::vector<double> energy_per_cycle;       // [J]
  std::vector<std::vector<double>> d_energy;  // [cycle][parameter] dE/dp [J per unit of p]
  std::vector<double> parameter_values;       // p at the design point [SI]
  long steps = 0;
};

// `valve_open`: the valve state held throughout. `rtol`: CVODES relative tolerance (absolute
// ones from Model::state_scales). The scenario's controller and valve replay are ignored.
KinematicSensitivity kinematic_sensitivity(const Scenario& scenario, bool valve_open,
                                           double rtol = 1e-10);

// The scenario with parameter p set to `value` (for finite differences), and its value: the
// registry's accessor of its key (core/scenario.h).
Scenario with_parameter(const Scenario& scenario, SensitivityParameter p, double value);
double parameter_value(const Scenario& scenario, SensitivityParameter p);

}  // namespace paa
