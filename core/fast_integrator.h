// fast_integrator.h: the fast path. Explicit Dormand-Prince 5(4) (Hairer's DOPRI5
// coefficients), first-same-as-last, PI step-size control on the weighted RMS norm, Hairer's
// 4th-order dense output, and event location on that interpolant (event_search.h: sign
// changes and grazing crossings, by the Illinois method of root_locator.h).
//
// Contract: see integrator.h. Nothing allocates after construction (except a failure's
// message); a restart after a discontinuity costs one right-hand side evaluation and keeps the
// last step-size proposal (or the one set by set_step_proposal). An rtol outside
// [kFastRtolFloor, 1) is refused: step() fails with FailureKind::kSettings.
#pragma once

#include "core/integrator.h"

namespace paa {

// The smallest rtol the fast path accepts: 10 units of double round-off, the floor of Hairer's
// DOPRI5 (RTOL <= 10 UROUND is refused there too); below it no error test can pass.
constexpr double kFastRtolFloor = 10.0 * 2.220446049250313e-16;

class FastIntegrator final : public Integrator {
 public:
  FastIntegrator(const OdeSystem& system, const IntegratorSettings& settings);
  FastIntegrator(const FastIntegrator&) = delete;  // points into its own buffers
  FastIntegrator& operator=(const FastIntegrator&) = delete;

  void reset(double t, const double* y) override;
  StepResult step(double t_stop) override;
  int root_index() const override { return root_; }
  void interpolate(double t, double* y, double* ydot) const override;
  void end_derivatives(double* ydot_start, double* ydot_end) const override;
  IntegratorStats stats() const override { return stats_; }
  double step_proposal() const override { return h_; }
  double last_step() const override { return h_last_; }
  void set_step_proposal(double h) override {
    if (h > 0.0) {
      h_ = h;
      have_h_ = true;
    }
  }

 private:
  void initial_step_size();
  // The six stages of one Dormand-Prince step of size h from (t, y) with y'(t) = k1: the
  // 5th-order result in y1 and its derivative in k7. False for a non-physical stage.
  bool stages(double t, const double* y, const double* k1, double h, double* y1, double* k7);
  template <int N>  // N > 0: the state size at compile time; 0: n_
  bool stages_n(double t, const double* y, const double* k1, double h, double* y1, double* k7);
  // The weighted RMS norm of the embedded error estimate of the trial step of size h from y.
  double error_norm(const double* y, double h) const;
  template <int N>
  double error_norm_n(const double* y, double h) const;
  void build_dense() const;
  void evaluate_dense(double theta, double* y, double* ydot) const;
  // The longest step the events allow: kEventReach times the predicted time to the nearest
  // crossing of a rising event function.
  double event_reach() const;
  // The event search at the end of an accepted step; true (and t_, y_ at the root) on a root.
  bool find_root();
  // The dense output (and its derivative, when ydot is not null) of the components the
  // events read.
  void interpolate_events(double theta, double* y, double* ydot) const;

  const OdeSystem& system_;
  IntegratorSettings settings_;
  int n_;
  int n_events_;
  int event_index_[16];
  int n_event_components_;  // -1: events read the whole state
  double scale_[16];
  double h_ = 0.0;                           // next step size proposal
  double log_fac_old_ = -9.210340371976184;  // PI controller memory: log(1e-4)
  bool have_h_ = false;
  int root_ = -1;
  double y0_[16], k2_[16], k3_[16], k4_[16], k5_[16], k6_[16];
  double ystage_[16], y1_[16];
  // The derivatives: three buffers that rotate at each accepted step: k1_ the start of the
  // next step (first same as last), k7_ where the next step's end goes, kstart_ the last
  // step's start; kend_ a copy of its end (a reset overwrites k1_, the dense output of the
  // last step stays valid). ydot_end_: the last step's end derivative as reported (kend_, or
  // the dense output's at a root).
  double kbuf_[3][16];
  double* k1_ = kbuf_[0];
  double* k7_ = kbuf_[1];
  double* kstart_ = kbuf_[2];
  double kend_[16];
  double root_ydot_[16];
  const double* ydot_end_ = kend_;
  double g0_[8], g1_[8];  // event functions at the start and end of the step
  // The event search's interpolated state and derivative (components the events do not read
  // stay 0: finite).
  double event_y_[16] = {}, event_ydot_[16] = {};
  double gd0_[8], gd1_[8];  // their rates
  double h_last_ = 0.0;     // the last accepted step (before a root shortened it)
  double t_step0_ = 0.0;    // start of the last accepted step
  mutable double dense_[5][16];
  mutable bool dense_ready_ = false;
  IntegratorStats stats_;
};

}  // namespace paa
