#include "core/cvode_integrator.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/event_search.h"

namespace paa {

struct CvodeIntegrator::Impl {
  const OdeSystem* system = nullptr;
  IntegratorSettings settings;
  CvodeSettings cvode;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr, tmp = nullptr, atol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  int n = 0;
  int n_events = 0;
  bool initialised = false;
  std::string last_error;
  IntegratorStats banked;        // counters of earlier CVodeReInit segments (ReInit zeroes them)
  long grazing_evaluations = 0;  // event-function evaluations of the grazing search

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    // Non-physical trial state: recoverable failure, CVODE reduces the step.
    return self->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
  }
  static int roots(realtype t, N_Vector y, realtype* g, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->system->events(t, N_VGetArrayPointer(y), g);
    return 0;
  }
  static void error_handler(int code, const char* module, const char* function, char* msg,
                            void* user) {
    auto* self = static_cast<Impl*>(user);
    self->last_error = std::string(module) + " " + function + ": " + msg;
  }

  IntegratorStats current() const {
    IntegratorStats s;
    if (!initialised) return s;
    long v = 0;
    CVodeGetNumSteps(mem, &v);
    s.steps = v;
    CVodeGetNumRhsEvals(mem, &v);
    s.rhs_evaluations = v;
    if (!cvode.adams) {
      long lin = 0;
      CVodeGetNumLinRhsEvals(mem, &lin);
      s.rhs_evaluations += lin;
    }
    long fails = 0, nonlinear_fails = 0;
    CVodeGetNumErrTestFails(mem, &fails);
    CVodeGetNumNonlinSolvConvFails(mem, &nonlinear_fails);
    s.rejected_steps = fails + nonlinear_fails;
    CVodeGetNumGEvals(mem, &v);
    s.event_evaluations = v;
    return s;
  }
};

CvodeIntegrator::CvodeIntegrator(const OdeSystem& system, const IntegratorSettings& settings,
                                 const CvodeSettings& cvode)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.system = &system;
  d.settings = settings;
  d.cvode = cvode;
  d.n = system.size();
  d.n_events = system.num_events();
  if (SUNContext_Create(nullptr, &d.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  d.y = N_VNew_Serial(d.n, d.ctx);
  d.tmp = N_VNew_Serial(d.n, d.ctx);
  d.atol = N_VNew_Serial(d.n, d.ctx);
  d.mem = CVodeCreate(cvode.adams ? CV_ADAMS : CV_BDF, d.ctx);
  if (!d.mem || !d.y) throw std::runtime_error("CVodeCreate failed");
}

CvodeIntegrator::~CvodeIntegrator() {
  Impl& d = *impl_;
  if (d.mem) CVodeFree(&d.mem);
  if (d.LS) SUNLinSolFree(d.LS);
  if (d.A) SUNMatDestroy(d.A);
  if (d.NLS) SUNNonlinSolFree(d.NLS);
  if (d.y) N_VDestroy(d.y);
  if (d.tmp) N_VDestroy(d.tmp);
  if (d.atol) N_VDestroy(d.atol);
  if (d.ctx) SUNContext_Free(&d.ctx);
}

void CvodeIntegrator::reset(double t, const double* y) {
  Impl& d = *impl_;
  t_ = t_prev_ = t;
  std::memcpy(y_, y, sizeof(double) * d.n);
  std::memcpy(N_VGetArrayPointer(d.y), y, sizeof(double) * d.n);
  if (!d.initialised) {
    double scale[16];
    d.system->scales(scale);
    double* atol = N_VGetArrayPointer(d.atol);
    for (int i = 0; i < d.n; ++i) atol[i] = d.settings.rtol * scale[i];
    CVodeInit(d.mem, Impl::rhs, t, d.y);
    CVodeSetUserData(d.mem, &d);
    CVodeSetErrHandlerFn(d.mem, Impl::error_handler, &d);
    CVodeSVtolerances(d.mem, d.settings.rtol, d.atol);
    if (d.cvode.adams) {
      d.NLS = SUNNonlinSol_FixedPoint(d.y, 0, d.ctx);
      CVodeSetNonlinearSolver(d.mem, d.NLS);
    } else {
      d.A = SUNDenseMatrix(d.n, d.n, d.ctx);
      d.LS = SUNLinSol_Dense(d.y, d.A, d.ctx);
      CVodeSetLinearSolver(d.mem, d.LS, d.A);
    }
    if (d.cvode.max_order > 0) CVodeSetMaxOrd(d.mem, d.cvode.max_order);
    CVodeSetMaxNumSteps(d.mem, -1);  // the event loop counts steps itself
    CVodeSetMaxHnilWarns(d.mem, -1);
    if (d.settings.max_step > 0) CVodeSetMaxStep(d.mem, d.settings.max_step);
    if (d.n_events > 0) {
      CVodeRootInit(d.mem, d.n_events, Impl::roots);
      std::vector<int> dir(d.n_events, 1);  // every event fires on a rising crossing
      CVodeSetRootDirection(d.mem, dir.data());
      CVodeSetNoInactiveRootWarn(d.mem);
    }
    d.initialised = true;
  } else {
    const IntegratorStats s = d.current();
    d.banked.steps += s.steps;
    d.banked.rhs_evaluations += s.rhs_evaluations;
    d.banked.rejected_steps += s.rejected_steps;
    d.banked.event_evaluations += s.event_evaluations;
    CVodeReInit(d.mem, t, d.y);
  }
  ++d.banked.restarts;
}

StepResult CvodeIntegrator::step(double t_stop) {
  Impl& d = *impl_;
  root_ = -1;
  if (!(d.settings.rtol > 0.0 && d.settings.rtol < 1.0)) {
    return fail(FailureKind::kSettings,
                "CVODE: rtol " + std::to_string(d.settings.rtol) + " is outside (0, 1)");
  }
  if (!(t_stop > t_)) return StepResult::kStop;
  const IntegratorStats work = stats();
  if (work.steps + work.rejected_steps >= d.settings.max_steps) {
    return fail(FailureKind::kWorkBudget,
                "CVODE: work budget of " + std::to_string(d.settings.max_steps) +
                    " steps (rejected ones included) used up at t = " + std::to_string(t_) + " s");
  }
  if (work.rhs_evaluations >= d.settings.max_rhs_evaluations) {
    return fail(FailureKind::kWorkBudget,
                "CVODE: work budget of " + std::to_string(d.settings.max_rhs_evaluations) +
                    " right-hand-side evaluations used up at t = " + std::to_string(t_) + " s");
  }
  CVodeSetStopTime(d.mem, t_stop);
  realtype t_ret = t_;
  const int flag = CVode(d.mem, t_stop, d.y, &t_ret, CV_ONE_STEP);
  t_prev_ = t_;
  t_ = t_ret;
  std::memcpy(y_, N_VGetArrayPointer(d.y), sizeof(double) * d.n);
  StepResult result = StepResult::kStep;
  if (flag == CV_ROOT_RETURN) {
    std::vector<int> info(d.n_events, 0);
    CVodeGetRootInfo(d.mem, info.data());
    for (int i = 0; i < d.n_events; ++i) {
      if (info[i] > 0) {
        root_ = i;
        break;
      }
    }
    if (root_ >= 0) result = StepResult::kRoot;
  } else if (flag == CV_TSTOP_RETURN) {
    t_ = t_stop;
    result = StepResult::kStop;
  } else if (flag != CV_SUCCESS) {
    return fail(FailureKind::kNumerical, "CVODE failed (flag " + std::to_string(flag) +
                                             ") at t = " + std::to_string(t_) +
                                             " s: " + d.last_error);
  }
  if (d.n_events > 0 && find_grazing()) return StepResult::kRoot;
  return result;
}

bool CvodeIntegrator::find_grazing() {
  // CVODE's root finding sees sign changes between the ends of its steps; an event function
  // that rises through zero and falls back inside one step is found here, on the step's
  // interpolant (event_search.h), and ends the step there like a root.
  Impl& d = *impl_;
  const int n = d.n;
  double ya[16], yda[16], ydb[16], ga[8], gb[8], ra[8], rb[8];
  interpolate(t_prev_, ya, yda);
  interpolate(t_, nullptr, ydb);
  d.system->events_and_rates(t_prev_, ya, yda, ga, ra);
  d.system->events_and_rates(t_, y_, ydb, gb, rb);
  d.grazing_evaluations += 2;
  double ys[16], yds[16], t_root = t_;
  std::memcpy(ys, y_, sizeof(double) * n);
  std::memcpy(yds, ydb, sizeof(double) * n);
  const auto interp = [&](double t, double* y, double* ydot) { interpolate(t, y, ydot); };
  const int i = first_rising_crossing(
      *d.system, interp, t_prev_, t_, EventEnds{ga, gb, ra, rb}, CrossingSearch::kGrazingOnly,
      event_time_tolerance(d.settings.rtol), ys, yds, &t_root, &d.grazing_evaluations);
  if (i < 0 || !(t_root < t_)) return false;
  // The caller restarts (reset) at the crossing: CVODE's own state past it is discarded.
  interpolate(t_root, y_, nullptr);
  t_ = t_root;
  root_ = i;
  return true;
}

void CvodeIntegrator::interpolate(double t, double* y, double* ydot) const {
  Impl& d = *impl_;
  if (y) {
    CVodeGetDky(d.mem, t, 0, d.tmp);
    std::memcpy(y, N_VGetArrayPointer(d.tmp), sizeof(double) * d.n);
  }
  if (ydot) {
    CVodeGetDky(d.mem, t, 1, d.tmp);
    std::memcpy(ydot, N_VGetArrayPointer(d.tmp), sizeof(double) * d.n);
  }
}

void CvodeIntegrator::end_derivatives(double* ydot_start, double* ydot_end) const {
  if (ydot_start) interpolate(t_prev_, nullptr, ydot_start);
  if (ydot_end) interpolate(t_, nullptr, ydot_end);
}

IntegratorStats CvodeIntegrator::stats() const {
  IntegratorStats s = impl_->current();
  const IntegratorStats& b = impl_->banked;
  s.steps += b.steps;
  s.rhs_evaluations += b.rhs_evaluations;
  s.rejected_steps += b.rejected_steps;
  s.event_evaluations += b.event_evaluations + impl_->grazing_evaluations;
  s.restarts = b.restarts;
  return s;
}

}  // namespace paa
