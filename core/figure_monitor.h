// figure_monitor.h: the running peaks of one simulation (MODEL.md 6), updated step by step:
// the chamber pressures, the gas temperatures, the reaction force F_e, |F_gas| and (impact)
// the contact force F_gas + F_f, and the work of each drive cycle. Peaks inside a step are located
// where their rate changes sign (the zero of the rate on the step's interpolant, root_locator.h),
// so the figures do not depend on where the steps fall.
//
// Contract: start() takes the first state, step() each integrator step in the mode it was
// taken in (the direction of motion over a step is the model's: Model::direction_over), and
// cycle_end() the state at the end of each drive cycle. All forces come from the model
// (Model::forces); nothing here knows a force law.
#pragma once

#include <limits>
#include <vector>

#include "core/figures.h"
#include "core/integrator.h"
#include "core/model.h"

namespace paa {

class FigureMonitor {
 public:
  explicit FigureMonitor(const Model& model);

  void start(double t, const double* y, const Mode& mode, int direction);
  // The integrator's last step [t_previous(), t()], taken in `mode`.
  void step(const Integrator& integrator, const Mode& mode);
  // A drive cycle ended at state y.
  void cycle_end(const double* y);

  // The peaks measured so far.
  // (body_mass and moving_mass must be set: the impact's F_e peak follows from them.)
  void measure(ImpactMeasurements* m) const;
  void measure(KinematicMeasurements* m) const;
  // False when a peak is not finite (a numerical failure, never a table entry).
  bool finite() const;

 private:
  struct Extremum {
    double max = -std::numeric_limits<double>::infinity();
    double min = std::numeric_limits<double>::infinity();
    void add(double v) {
      if (v > max) max = v;
      if (v < min) min = v;
    }
  };
  // The pressures, F_gas and temperatures of a state, and their rates.
  struct Point {
    double p_C = 0, p_D = 0, F_gas = 0;     // [Pa], [N]
    double dp_C = 0, dp_D = 0, dF_gas = 0;  // [Pa/s], [N/s]
    TemperatureState T;                     // [K], [K/s]
  };
  // Adds the point (t, y) in `mode` with motion in `direction`; returns its forces (and, with
  // ydot, their rates) and, in `temperatures` (may be null), its gas temperatures (with ydot,
  // their rates too): one evaluation per point.
  ForceState add(double t, const double* y, const Mode& mode, int direction,
                 const double* ydot = nullptr, ForceRates* rates = nullptr,
                 TemperatureState* temperatures = nullptr);
  void rates(double t, const double* y, const double* ydot, const Mode& mode, Point* p) const;

  const Model& model_;
  int n_;
  double y_prev_[16];  // the state at the start of the next step
  // The end of the last step: its point, and the derivative its rates came from (the next
  // step starts there; after a restart its start derivative differs and is evaluated anew).
  Point end_;
  double end_t_ = 0.0;
  double end_ydot_[16];
  bool end_valid_ = false;
  Extremum p_C_, p_D_, F_e_, F_contact_, F_gas_, T_C_, T_D_;
  double cycle_start_work_ = 0.0;
  std::vector<double> cycle_work_;
};

}  // namespace paa
