// time_events.h: the kinematic drive's time events as the event loop meets them: its knots
// (the reversals of a sine or triangle, the rows of a recorded table: steps end exactly there,
// since the drive's velocity or its higher derivatives jump) and the ends of its cycles (for
// the energy of each cycle). The impact drive has none.
//
// Contract: next_knot() is the earliest knot not yet passed (+infinity when none); pass(t)
// passes every knot and cycle end due at t (up to t + eps) and says whether the drive is
// discontinuous there (a triangle's reversal: the integrator restarts) and how many cycles
// ended. segment() is the piece of the drive the run is in (the triangle's stroke, so that
// the right-hand side evaluates the stroke that ends at a knot; -1 when not segmented).
#pragma once

#include <cstddef>
#include <vector>

#include "core/drives.h"

namespace paa {

class DriveEvents {
 public:
  // `motion` null: the impact drive (no time events).
  DriveEvents(const KinematicMotion* motion, DriveKind kind);

  double next_knot() const;
  struct Passed {
    bool restart = false;  // the drive is discontinuous at t
    int cycles_ended = 0;  // cycle ends passed at t
  };
  Passed pass(double t, double eps);
  int segment() const { return segmented_ ? static_cast<int>(knot_index_) : -1; }

 private:
  const std::vector<double>* knots_ = nullptr;
  const std::vector<double>* cycle_bounds_ = nullptr;
  bool segmented_ = false;  // the triangle: every knot is a discontinuity of zdot
  size_t knot_index_ = 0;
  size_t cycle_index_ = 1;  // cycle_bounds[0] is the start
};

}  // namespace paa
