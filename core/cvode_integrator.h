// cvode_integrator.h: the reference path. SUNDIALS CVODE (BDF, Newton iteration with a dense
// direct linear solver and difference-quotient Jacobian; Adams as an option) in one-step mode,
// with CVODE's own root finding (CVodeRootInit) for the events and CVodeSetStopTime for the
// time events. CVODE's root finding sees sign changes at the ends of its steps; after every
// step the event functions are also searched for a grazing crossing on the step's interpolant
// (CVodeGetDky; event_search.h), which then ends the step like a root. Contract: see
// integrator.h. A non-physical trial state is reported to CVODE as a recoverable
// right-hand-side failure (positive return), so CVODE retries with a smaller step. CVODE
// refuses an rtol below its own floor (too much accuracy requested): a kNumerical failure.
#pragma once

#include <memory>

#include "core/integrator.h"

namespace paa {

struct CvodeSettings {
  bool adams = false;  // false: BDF + Newton (default); true: Adams + fixed point
  int max_order = 0;   // 0 = CVODE's default
};

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(const OdeSystem& system, const IntegratorSettings& settings,
                  const CvodeSettings& cvode = {});
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void reset(double t, const double* y) override;
  StepResult step(double t_stop) override;
  int root_index() const override { return root_; }
  void interpolate(double t, double* y, double* ydot) const override;
  void end_derivatives(double* ydot_start, double* ydot_end) const override;
  IntegratorStats stats() const override;

 private:
  // The grazing search over the last step; true (and t_, y_, root_ at the crossing) if found.
  bool find_grazing();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  int root_ = -1;
};

}  // namespace paa
