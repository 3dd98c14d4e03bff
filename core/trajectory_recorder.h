// trajectory_recorder.h: the optional trajectory of one simulation: samples of the state on
// the caller's output times or on a uniform grid generated as the run goes (an impact's end is
// not known in advance, so nothing is allocated for the whole time limit), interpolated on the
// integrator's steps (output times never change the steps), the valve's switch times, and
// every restart of the integrator with the discrete state it restarted in.
//
// Contract: inactive (every call returns at once) when the trajectory pointer is null. The
// run's first instant is always sampled, and a kinematic run's last one (finish()).
#pragma once

#include <cstddef>
#include <vector>

#include "core/integrator.h"
#include "core/model.h"

namespace paa {

// One sample of the trajectory. SI units.
struct Sample {
  double t, z, zdot, F_e, F_gas, p_C, p_D, T_C, T_D, m_C, m_D;
  int valve;    // the valve itself (after any dead time): 1 open
  int command;  // the controller's command
  double work_gas, work_friction, heat, internal_energy;  // [J]
};

// A restart of the integrator (the run's start, and after each discontinuity: a valve switch,
// a drive knot, a relay command, the impact's stop): its time and the discrete state from
// there on. kernel_bench replays them to time the integrator alone (the event loop's floor).
struct Restart {
  double t;  // [s]
  Mode mode;
};

struct Trajectory {
  std::vector<Sample> samples;
  std::vector<double> switch_times;  // [s] every actual valve transition
  std::vector<Restart> restarts;     // in time order, the first at the run's start
};

class TrajectoryRecorder {
 public:
  // output_times: explicit sorted times, or (empty) a grid of output_interval (> 0) or, when
  // that is 0, of 1e-5 s for an impact and (t_end - t0) / 2000 for a kinematic drive.
  TrajectoryRecorder(Trajectory* trajectory, const Model& model,
                     const std::vector<double>& output_times, double output_interval, double t0,
                     double t_end);

  void start(double t, const double* y, const Mode& mode, bool command);
  // The samples due in the integrator's last step (up to its t()).
  void step(const Integrator& integrator, const Mode& mode, bool command);
  void valve_switch(double t);
  // The integrator restarts at t in `mode`.
  void restart(double t, const Mode& mode);
  // The run ended at (t, y): a grid run is sampled at its last instant.
  void finish(double t, const double* y, const Mode& mode, bool command);

 private:
  bool next_output(double* t_out) const;
  void record(double t, const double* y, const Mode& mode, bool command);

  Trajectory* trajectory_;
  const Model& model_;
  const std::vector<double>& list_;
  bool grid_;
  double dt_ = 0.0;  // [s] grid spacing
  double t0_, t_end_;
  size_t index_ = 0;  // the next entry of the list, or the next grid index
};

}  // namespace paa
