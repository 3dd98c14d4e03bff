#include "core/trajectory_recorder.h"

#include <algorithm>
#include <cmath>

namespace paa {

TrajectoryRecorder::TrajectoryRecorder(Trajectory* trajectory, const Model& model,
                                       const std::vector<double>& output_times,
                                       double output_interval, double t0, double t_end)
    : trajectory_(trajectory),
      model_(model),
      list_(output_times),
      grid_(output_times.empty()),
      t0_(t0),
      t_end_(t_end) {
  dt_ =
      output_interval > 0.0 ? output_interval : (model.is_impact() ? 1e-5 : (t_end - t0) / 2000.0);
  if (trajectory_) {
    trajectory_->samples.clear();
    trajectory_->switch_times.clear();
    trajectory_->restarts.clear();
    // One sample per listed time and the start's: reserved, so that a long list (a recording's
    // rows) is not copied as the vector grows.
    if (!grid_) trajectory_->samples.reserve(list_.size() + 1);
  }
}

bool TrajectoryRecorder::next_output(double* t_out) const {
  if (!grid_) {
    if (index_ >= list_.size()) return false;
    *t_out = list_[index_];
    return true;
  }
  if (!(dt_ > 0.0 && std::isfinite(dt_))) return false;  // no grid (a degenerate run)
  const double snap = 1e-9 * dt_;
  *t_out = t0_ + static_cast<double>(index_) * dt_;
  if (*t_out > t_end_ - snap) {
    if (model_.is_impact() && *t_out > t_end_) return false;
    // A kinematic run always ends with a sample at its last instant, once.
    if (index_ > 0 && t0_ + static_cast<double>(index_ - 1) * dt_ >= t_end_ - snap) return false;
    *t_out = std::min(*t_out, t_end_);
  }
  return true;
}

void TrajectoryRecorder::start(double t, const double* y, const Mode& mode, bool command) {
  if (!trajectory_) return;
  double t_out;
  while (next_output(&t_out) && t_out <= t) ++index_;
  record(t, y, mode, command);
}

void TrajectoryRecorder::step(const Integrator& integ, const Mode& mode, bool command) {
  if (!trajectory_) return;
  const double tb = integ.t();
  double t_out, ys[16];
  while (next_output(&t_out) && t_out <= tb) {
    integ.interpolate(t_out, ys, nullptr);
    record(t_out, ys, mode, command);
    ++index_;
  }
}

void TrajectoryRecorder::valve_switch(double t) {
  if (trajectory_) trajectory_->switch_times.push_back(t);
}

void TrajectoryRecorder::restart(double t, const Mode& mode) {
  if (trajectory_) trajectory_->restarts.push_back({t, mode});
}

void TrajectoryRecorder::finish(double t, const double* y, const Mode& mode, bool command) {
  if (!trajectory_ || !grid_) return;
  if (trajectory_->samples.empty() || trajectory_->samples.back().t < t)
    record(t, y, mode, command);
}

void TrajectoryRecorder::record(double t, const double* y, const Mode& mode, bool command) {
  const Observables o = model_.observe(t, y, mode);
  Sample s;
  s.t = t;
  s.z = o.z;
  s.zdot = o.zdot;
  s.F_e = o.F_e;
  s.F_gas = o.F_gas;
  s.p_C = o.p_C;
  s.p_D = o.p_D;
  s.T_C = o.T_C;
  s.T_D = o.T_D;
  s.m_C = o.m_C;
  s.m_D = o.m_D;
  s.valve = mode.valve_open ? 1 : 0;
  s.command = command ? 1 : 0;
  s.work_gas = y[kWorkGas];
  s.work_friction = y[kWorkFriction];
  s.heat = y[kHeat];
  s.internal_energy = model_.internal_energy(t, y, mode);
  trajectory_->samples.push_back(s);
}

}  // namespace paa
