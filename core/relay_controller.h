// relay_controller.h: the valve's controller as the event loop drives it (MODEL.md 5): the
// ideal relay (its thresholds are events the integrator locates), the sampled relay (it
// decides at t = t0 + k T_s on the state there and holds until the next tick), the valve's
// dead time after a command, or a recorded valve command replayed instead of the relay.
// Either relay keeps the controller's minimum dwell between two commands (a replay does not:
// it is a recording).
//
// Contract: the controller owns the command and the valve state and nothing else; the event
// loop tells it what happened (a threshold event, a time event with the gas force there) and
// asks for the next time a step must end at and whether the valve moved (switches() grows by
// one per actual valve transition; the loop then restarts the integrator). Nothing allocates
// unless the dead time holds transitions in flight.
#pragma once

#include <utility>
#include <vector>

#include "core/device.h"

namespace paa {

// A recorded valve command (zero-order hold): command[i] holds from t[i] to t[i+1].
struct ValveSchedule {
  std::vector<double> t;     // [s] strictly increasing
  std::vector<int> command;  // 0 closed, 1 open
};

// The threshold an impact at `impact_speed` runs with: the schedule at the measured speed
// impact_speed (1 + speed_error) (linear, clamped), or force_ref without a schedule.
double scheduled_force_ref(const Controller& controller, double impact_speed);

class RelayController {
 public:
  enum class Kind {
    kNone,     // valve_area = 0: a sealed gas spring, nothing to control
    kIdeal,    // continuous relay, switches exactly at the threshold crossings
    kSampled,  // decides at the ticks t0 + k T_s
    kReplay,   // a recorded command
  };

  // `delay` [s] is the valve's whole dead time (the controller's and any effect's).
  RelayController(const Controller& controller, double delay, bool has_valve,
                  const ValveSchedule* replay);

  Kind kind() const { return kind_; }
  bool command() const { return command_; }
  bool valve_open() const { return valve_open_; }
  long switches() const { return switches_; }

  // eq (23), the ideal relay on F_c = |F_gas| with hysteresis dF: a function of F_gas that
  // rises through zero when the command must change (closed: F_c - (F_ref + dF); open:
  // (F_ref - dF) - F_c), and its time derivative from dF_gas/dt.
  double event_function(double F_gas) const {
    const double F_c = F_gas >= 0.0 ? F_gas : -F_gas;
    return command_ ? (controller_.force_ref - controller_.hysteresis) - F_c
                    : F_c - (controller_.force_ref + controller_.hysteresis);
  }
  double event_rate(double F_gas, double F_gas_rate) const {
    const double F_c_rate = F_gas >= 0.0 ? F_gas_rate : -F_gas_rate;  // d|F_gas|/dt
    return command_ ? -F_c_rate : F_c_rate;
  }

  // The run starts at t0 with gas force F_gas: the relay starts closed and decides at once
  // (it opens if the force is already above the threshold); a replay applies its commands up
  // to t0.
  void start(double t0, double F_gas);
  // The ideal relay's event fired at t: the command flips (or, within the minimum dwell since
  // the last command, the change waits for the dwell's end).
  void on_threshold(double t);
  // The earliest time at which a step must end for the controller (the next tick, valve
  // transition in flight, replayed change, or the end of a dwell that holds back a change of
  // the ideal relay); +infinity when there is none.
  double next_time() const;
  // The controller's time events due at t (up to t + eps): a sampled decision on F_gas (the
  // gas force at t), transitions whose dead time has run out, replayed changes, the ideal
  // relay's decision at the end of a dwell that held a change back. The command may change
  // here without the valve moving (a dead time): the caller compares command() before/after.
  void on_time(double t, double eps, double F_gas);

 private:
  void decide(double t, double F_gas);  // the relay's rule on F_c = |F_gas|
  // The relay's command change at t, unless within the minimum dwell of the last one (then
  // it is deferred: deferred_).
  void relay_command(double t, bool open);
  bool in_dwell(double t) const;
  void command_change(double t, bool open);
  void apply_valve(bool open);

  Controller controller_;
  Kind kind_;
  double delay_;
  const ValveSchedule* replay_;
  bool command_ = false;
  bool valve_open_ = false;
  long switches_ = 0;
  double t0_ = 0.0;
  long tick_ = 0;                                 // the next tick is t0 + tick T_s
  double last_command_ = -1e300;                  // [s] time of the relay's last command change
  bool deferred_ = false;                         // a change waits for the dwell's end
  size_t replay_index_ = 0;                       // the next replayed change
  std::vector<std::pair<double, bool>> pending_;  // valve transitions in flight (time, open)
  size_t pending_head_ = 0;                       // the first one not yet applied
};

}  // namespace paa
