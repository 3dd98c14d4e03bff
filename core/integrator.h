// integrator.h: what the event loop (simulate.h) asks of an integration path.
//
// Contract: an Integrator advances an OdeSystem one internal step at a time, never beyond the
// stop time it is given, locates the first rising zero crossing of the system's event
// functions inside a step (also one that rises through zero and falls back inside the step:
// event_search.h), and interpolates the state (and its derivative) inside the last step. It
// never throws for a numerical failure: step() returns kFailure, failure_reason() says why and
// failure_kind() what kind. Every run ends: a step size that becomes NaN, infinite or too
// small is a failure, and the work budget (IntegratorSettings: attempted steps, rejected ones
// included, and right-hand-side evaluations) is checked before every attempt. Two
// implementations: CvodeIntegrator (the SUNDIALS reference) and FastIntegrator (explicit
// Dormand-Prince 5(4) with dense output).
#pragma once

#include <string>
#include <utility>

#include "core/names.h"

namespace paa {

// The hybrid system as the integrators see it: a right-hand side for the current mode and
// event functions that trigger when they rise through zero.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  virtual int num_events() const = 0;
  // Returns false for a non-physical state: the integrator rejects the trial step.
  virtual bool rhs(double t, const double* y, double* ydot) const = 0;
  virtual void events(double t, const double* y, double* g) const = 0;
  // The time derivatives dg/dt of the event functions along the solution, from a state and its
  // derivative: the grazing test (event_search.h) looks for an interior maximum of g.
  virtual void event_rates(double t, const double* y, const double* ydot, double* gdot) const = 0;
  // Both at once (what an integrator needs at the ends of a step); a system may override it
  // to share the work.
  virtual void events_and_rates(double t, const double* y, const double* ydot, double* g,
                                double* gdot) const {
    events(t, y, g);
    event_rates(t, y, ydot, gdot);
  }
  // The state components events() reads (so that root location interpolates only those);
  // returns their count, or -1 for "all of them".
  virtual int event_components(int* index) const { return -1; }
  // Per-component absolute tolerances are rtol * scale[i].
  virtual void scales(double* scale) const = 0;
};

struct IntegratorStats {
  long steps = 0;              // accepted steps
  long rejected_steps = 0;     // error-test and non-physical rejections
  long rhs_evaluations = 0;    // every call of the right-hand side (Jacobian ones included)
  long event_evaluations = 0;  // calls of the event functions
  long restarts = 0;           // resets after a discontinuity
};

enum class StepResult {
  kStep,     // an ordinary step, t() < t_stop
  kStop,     // reached t_stop exactly
  kRoot,     // an event function crossed zero at t() (<= t_stop); see root_index()
  kFailure,  // see failure_reason()
};

enum class IntegratorKind { kFast, kCvode };
constexpr NameTable<IntegratorKind, 2> kIntegratorNames{{{
    {IntegratorKind::kFast, "fast"},
    {IntegratorKind::kCvode, "cvode"},
}}};
inline const char* integrator_name(IntegratorKind kind) { return kIntegratorNames.name(kind); }

// Which kind of failure ended a run (kNone while it runs).
enum class FailureKind {
  kNone,
  kWorkBudget,  // max_steps or max_rhs_evaluations reached
  kSettings,    // a setting the integrator refuses (an rtol below its floor)
  kNumerical,   // step size too small / not finite, a non-physical fixed step, a solver error
};

struct IntegratorSettings {
  double rtol = 1e-8;     // relative tolerance; absolute ones are rtol * scale
  double max_step = 0.0;  // [s] 0 = unbounded
  // The work budget of one simulation (every reset included). Assumption: the longest run the
  // suite makes (a long recorded drive, some 1e6 knots) needs a few million steps; these
  // bounds keep the worst case to seconds on the fast path (2e8 rhs x 13-45 ns).
  long max_steps = 20'000'000;             // attempted steps, rejected ones included
  long max_rhs_evaluations = 200'000'000;  // right-hand-side evaluations (Jacobian ones too)
  // Fast path only: > 0 switches error control off and steps with this size (still ending
  // at every stop time); used to measure the observed order of convergence.
  double fixed_step = 0.0;  // [s]
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // (Re)starts at (t, y): the right-hand side may have changed (a valve switch, a new mode).
  virtual void reset(double t, const double* y) = 0;
  virtual StepResult step(double t_stop) = 0;
  // The interval of the last step (shortened to the root on kRoot).
  double t() const { return t_; }
  double t_previous() const { return t_prev_; }
  const double* y() const { return y_; }
  virtual int root_index() const = 0;
  // State and derivative at t in [t_previous(), t()] (ydot may be null).
  virtual void interpolate(double t, double* y, double* ydot) const = 0;
  // Derivative of the solution at t_previous() and t() (the interpolant's, exact at nodes).
  virtual void end_derivatives(double* ydot_start, double* ydot_end) const = 0;
  virtual IntegratorStats stats() const = 0;
  // The size the next step will try, and a way to set it before a reset (0 = no opinion).
  virtual double step_proposal() const { return 0.0; }
  virtual void set_step_proposal(double h) {}
  // The size of the last accepted step (before any root shortened it; 0 = unknown).
  virtual double last_step() const { return 0.0; }
  const std::string& failure_reason() const { return failure_; }
  FailureKind failure_kind() const { return failure_kind_; }

 protected:
  // Records a failure; step() then returns kFailure.
  StepResult fail(FailureKind kind, std::string reason) {
    failure_kind_ = kind;
    failure_ = std::move(reason);
    return StepResult::kFailure;
  }

  double t_ = 0.0, t_prev_ = 0.0;
  double y_[16] = {};
  std::string failure_;
  FailureKind failure_kind_ = FailureKind::kNone;
};

}  // namespace paa
