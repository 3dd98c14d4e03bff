#include "core/time_events.h"

#include <limits>

namespace paa {

DriveEvents::DriveEvents(const KinematicMotion* motion, DriveKind kind) {
  if (!motion) return;
  knots_ = &motion->knots();
  cycle_bounds_ = &motion->cycle_bounds();
  segmented_ = kind == DriveKind::kTriangle;
}

double DriveEvents::next_knot() const {
  if (!knots_ || knot_index_ >= knots_->size()) return std::numeric_limits<double>::infinity();
  return (*knots_)[knot_index_];
}

DriveEvents::Passed DriveEvents::pass(double t, double eps) {
  Passed p;
  if (!knots_) return p;
  while (knot_index_ < knots_->size() && (*knots_)[knot_index_] <= t + eps) {
    if (segmented_) p.restart = true;
    ++knot_index_;
  }
  while (cycle_index_ < cycle_bounds_->size() && (*cycle_bounds_)[cycle_index_] <= t + eps) {
    ++p.cycles_ended;
    ++cycle_index_;
  }
  return p;
}

}  // namespace paa
