#include "core/relay_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paa {

double scheduled_force_ref(const Controller& c, double impact_speed) {
  const std::vector<double>& v = c.schedule_speed;
  const std::vector<double>& f = c.schedule_force_ref;
  if (v.empty()) return c.force_ref;
  const double x = impact_speed * (1.0 + c.speed_error);
  if (x <= v.front()) return f.front();
  if (x >= v.back()) return f.back();
  const size_t k = static_cast<size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin());
  const double w = (x - v[k - 1]) / (v[k] - v[k - 1]);
  return f[k - 1] + w * (f[k] - f[k - 1]);
}

RelayController::RelayController(const Controller& controller, double delay, bool has_valve,
                                 const ValveSchedule* replay)
    : controller_(controller), delay_(delay), replay_(replay) {
  if (!has_valve) {
    kind_ = Kind::kNone;
  } else if (replay) {
    kind_ = Kind::kReplay;
  } else if (controller.sample_period > 0.0) {
    kind_ = Kind::kSampled;
  } else {
    kind_ = Kind::kIdeal;
  }
}

void RelayController::start(double t0, double F_gas) {
  t0_ = t0;
  if (kind_ == Kind::kReplay) {
    while (replay_index_ < replay_->t.size() && replay_->t[replay_index_] <= t0) {
      command_change(t0, replay_->command[replay_index_] != 0);
      ++replay_index_;
    }
  } else if (kind_ == Kind::kIdeal || kind_ == Kind::kSampled) {
    decide(t0, F_gas);
    tick_ = 1;
  }
}

void RelayController::on_threshold(double t) { relay_command(t, !command_); }

bool RelayController::in_dwell(double t) const {
  // Assumption: a time within 1e-12 s of the dwell's end is at it (the event loop's time
  // resolution, core/simulate.cpp eps_t).
  return controller_.min_dwell > 0.0 && t < last_command_ + controller_.min_dwell - 1e-12;
}

void RelayController::relay_command(double t, bool open) {
  if (open == command_) return;
  if (in_dwell(t)) {
    deferred_ = true;
    return;
  }
  deferred_ = false;
  last_command_ = t;
  command_change(t, open);
}

double RelayController::next_time() const {
  double t = std::numeric_limits<double>::infinity();
  if (kind_ == Kind::kSampled) t = t0_ + static_cast<double>(tick_) * controller_.sample_period;
  if (pending_head_ < pending_.size()) t = std::min(t, pending_[pending_head_].first);
  if (kind_ == Kind::kReplay && replay_index_ < replay_->t.size())
    t = std::min(t, replay_->t[replay_index_]);
  // The sampled relay's deferred change waits for a tick; the ideal one decides at the end.
  if (kind_ == Kind::kIdeal && deferred_) t = std::min(t, last_command_ + controller_.min_dwell);
  return t;
}

void RelayController::on_time(double t, double eps, double F_gas) {
  if (kind_ == Kind::kIdeal && deferred_ && last_command_ + controller_.min_dwell <= t + eps) {
    deferred_ = false;
    decide(t, F_gas);
  }
  if (kind_ == Kind::kSampled) {
    const double T_s = controller_.sample_period;
    if (t0_ + static_cast<double>(tick_) * T_s <= t + eps) {
      decide(t, F_gas);
      // The next tick after t (computed, not counted: a T_s below the time resolution must not
      // make the loop walk through ticks one at a time).
      const double next = std::floor((t + eps - t0_) / T_s) + 1.0;
      tick_ = std::max(tick_ + 1, next < 9e18 ? static_cast<long>(next) : tick_ + 1);
    }
  }
  while (pending_head_ < pending_.size() && pending_[pending_head_].first <= t + eps) {
    apply_valve(pending_[pending_head_].second);
    ++pending_head_;
  }
  if (pending_head_ == pending_.size()) {
    pending_.clear();
    pending_head_ = 0;
  }
  if (kind_ == Kind::kReplay) {
    while (replay_index_ < replay_->t.size() && replay_->t[replay_index_] <= t + eps) {
      command_change(t, replay_->command[replay_index_] != 0);
      ++replay_index_;
    }
  }
}

void RelayController::decide(double t, double F_gas) {
  // eq (23): open above F_ref + dF, close below F_ref - dF, keep the state in between.
  const double F_c = std::abs(F_gas);
  if (F_c > controller_.force_ref + controller_.hysteresis) relay_command(t, true);
  if (F_c < controller_.force_ref - controller_.hysteresis) relay_command(t, false);
}

void RelayController::command_change(double t, bool open) {
  if (open == command_) return;
  command_ = open;
  if (delay_ > 0.0) {
    pending_.emplace_back(t + delay_, open);
  } else {
    apply_valve(open);
  }
}

void RelayController::apply_valve(bool open) {
  if (open == valve_open_) return;
  valve_open_ = open;
  ++switches_;
}

}  // namespace paa
