#include "optim/forward_sensitivity.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "core/model.h"
#include "core/scenario.h"

namespace paa {

const char* sensitivity_parameter_name(SensitivityParameter p) {
  return kSensitivityParameterKeys.name(p);
}

Scenario with_parameter(const Scenario& s, SensitivityParameter p, double v) {
  return with_parameter(s, std::string_view(sensitivity_parameter_name(p)), v);
}

double parameter_value(const Scenario& s, SensitivityParameter p) {
  return parameter_value(s, std::string_view(sensitivity_parameter_name(p)));
}

namespace {

// The rhs parameter of each smooth parameter (-1: initial pressure, an initial condition).
// Assumption: no dead volume effect, so the model's V_C0 = the device's volume_C0
// (chamber_geometry adds the dead_volume effect's volume_C; its derivative is the same either
// way).
// The model parameter of the same registry key (the two tables used the other way).
int rhs_index(int j) {
  const std::optional<ModelParameter> k =
      kModelParameterKeys.find(sensitivity_parameter_name(static_cast<SensitivityParameter>(j)));
  return k ? static_cast<int>(*k) : -1;
}
const std::array<int, kNumSmoothParameters> kRhsIndex = [] {
  std::array<int, kNumSmoothParameters> out{};
  for (int j = 0; j < kNumSmoothParameters; ++j) out[static_cast<size_t>(j)] = rhs_index(j);
  return out;
}();

// Step of the centred difference in rhs parameter k: relative 1e-6 of its value.
double parameter_step(const Model& model, int k) {
  return 1e-6 * std::max(std::abs(model.parameter(static_cast<ModelParameter>(k))), 1e-30);
}

// The model and, per smooth parameter with an rhs index, the two models the centred
// difference evaluates (Model::with_parameter: the model itself is never changed). `model`
// must outlive the Problem (both live in kinematic_sensitivity's frame).
struct Problem {
  const Model* model;
  Mode mode;
  int n;
  std::vector<Model> plus, minus;  // per smooth parameter j (the model itself for k < 0)
  std::vector<double> delta;       // the step of parameter j (k >= 0)
  std::vector<double> yp, ym, fp, fm;
};

int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* P = static_cast<Problem*>(user);
  return P->model->rhs(t, N_VGetArrayPointer(y), P->mode, N_VGetArrayPointer(ydot)) ? 0 : 1;
}

// f_y s_j + f_p_j = d/de f(y + e s_j, p + e e_j) at e = 0, centred difference.
int sens_rhs(int ns, realtype t, N_Vector y, N_Vector ydot, N_Vector* yS, N_Vector* ySdot,
             void* user, N_Vector, N_Vector) {
  auto* P = static_cast<Problem*>(user);
  const double* yv = N_VGetArrayPointer(y);
  for (int j = 0; j < ns; ++j) {
    const int k = kRhsIndex[j];
    const double* s = N_VGetArrayPointer(yS[j]);
    // Step: relative 1e-6 of the parameter (the initial pressure's direction has no p part:
    // its scale is the pressure, 1e-6 of it).
    double delta = k >= 0 ? P->delta[j] : 1.0;
    if (k < 0) {
      // Unit of s_j is (state per Pa); choose e so that e * |s| is ~1e-6 of |y|.
      double num = 0, den = 0;
      for (int i = 0; i < P->n; ++i) num += std::abs(yv[i]), den += std::abs(s[i]);
      delta = den > 0 ? 1e-6 * num / den : 1.0;
    }
    for (int i = 0; i < P->n; ++i) {
      P->yp[i] = yv[i] + delta * s[i];
      P->ym[i] = yv[i] - delta * s[i];
    }
    const bool okp = P->plus[j].rhs(t, P->yp.data(), P->mode, P->fp.data());
    const bool okm = P->minus[j].rhs(t, P->ym.data(), P->mode, P->fm.data());
    if (!okp || !okm) return 1;  // recoverable: CVODES retries with a smaller step
    double* out = N_VGetArrayPointer(ySdot[j]);
    for (int i = 0; i < P->n; ++i) out[i] = (P->fp[i] - P->fm[i]) / (2 * delta);
  }
  return 0;
}

}  // namespace

KinematicSensitivity kinematic_sensitivity(const Scenario& sc, bool valve_open, double rtol) {
  if (sc.drive.kind == DriveKind::kImpact) {
    throw std::invalid_argument("kinematic_sensitivity: needs a kinematic drive");
  }
  KinematicSensitivity out;
  Model model(sc.device, sc.effects, sc.options, sc.drive);
  const KinematicMotion& motion = *model.motion();
  const int n = model.size();
  const int ns = kNumSmoothParameters;
  Problem P{&model, Mode{}, n, {}, {}, {}, {}, {}, {}, {}};
  P.mode.valve_open = valve_open;
  P.yp.resize(n), P.ym.resize(n), P.fp.resize(n), P.fm.resize(n);
  P.delta.assign(ns, 0.0);
  for (int j = 0; j < ns; ++j) {
    const int k = kRhsIndex[j];
    if (k < 0) {
      P.plus.push_back(model);
      P.minus.push_back(model);
      continue;
    }
    const auto mp = static_cast<ModelParameter>(k);
    const double p0 = model.parameter(mp);
    P.delta[j] = parameter_step(model, k);
    P.plus.push_back(model.with_parameter(mp, p0 + P.delta[j]));
    P.minus.push_back(model.with_parameter(mp, p0 - P.delta[j]));
  }
  for (int j = 0; j < ns; ++j) {
    out.parameter_values.push_back(parameter_value(sc, static_cast<SensitivityParameter>(j)));
  }

  const double t0 = motion.start_time();
  std::vector<double> y0(n);
  if (std::string why; !model.initial_state(sc.initial, t0, y0.data(), &why))
    throw std::invalid_argument("kinematic_sensitivity: " + why);
  // Initial-condition sensitivities dy0/dp by centred differences of initial_state (which is
  // linear in the pressure and in the volumes: exact up to rounding). For the rhs parameters
  // that enter y0 (V_C0, V_D0 through the initial masses and energies).
  std::vector<std::vector<double>> s0(ns, std::vector<double>(n, 0.0));
  for (int j = 0; j < ns; ++j) {
    const int k = kRhsIndex[j];
    std::vector<double> a(n), b(n);
    if (k >= 0) {
      const double d = P.delta[j];
      P.plus[j].initial_state(sc.initial, t0, a.data());
      P.minus[j].initial_state(sc.initial, t0, b.data());
      for (int i = 0; i < n; ++i) s0[j][i] = (a[i] - b[i]) / (2 * d);
    } else {
      InitialState ip = sc.initial, im = sc.initial;
      const double d = 1e-6 * sc.initial.pressure_C;
      ip.pressure_C = ip.pressure_D = sc.initial.pressure_C + d;
      im.pressure_C = im.pressure_D = sc.initial.pressure_C - d;
      model.initial_state(ip, t0, a.data());
      model.initial_state(im, t0, b.data());
      for (int i = 0; i < n; ++i) s0[j][i] = (a[i] - b[i]) / (2 * d);
    }
  }

  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  N_Vector y = N_VNew_Serial(n, ctx), atol = N_VNew_Serial(n, ctx);
  N_Vector* yS = N_VCloneVectorArray(ns, y);
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y));
  std::vector<double> scale(n);
  model.state_scales(y0.data(), scale.data());
  for (int i = 0; i < n; ++i) N_VGetArrayPointer(atol)[i] = rtol * scale[i];
  for (int j = 0; j < ns; ++j) std::copy(s0[j].begin(), s0[j].end(), N_VGetArrayPointer(yS[j]));
  void* mem = CVodeCreate(CV_BDF, ctx);
  SUNMatrix A = SUNDenseMatrix(n, n, ctx);
  SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
  CVodeInit(mem, rhs, t0, y);
  CVodeSetUserData(mem, &P);
  CVodeSVtolerances(mem, rtol, atol);
  CVodeSetLinearSolver(mem, LS, A);
  CVodeSetMaxNumSteps(mem, 2'000'000);
  CVodeSensInit(mem, ns, CV_STAGGERED, sens_rhs, yS);
  // Sensitivity tolerances: rtol and the state's absolute tolerances scaled by |p_j| (the
  // sensitivities are compared in units of the state per relative parameter change).
  std::vector<double> abstolS(ns);
  {
    N_Vector* atolS = N_VCloneVectorArray(ns, y);
    for (int j = 0; j < ns; ++j) {
      const double pj = j == static_cast<int>(SensitivityParameter::kInitialPressure)
                            ? sc.initial.pressure_C
                            : std::max(std::abs(out.parameter_values[j]), 1e-30);
      for (int i = 0; i < n; ++i) N_VGetArrayPointer(atolS[j])[i] = rtol * scale[i] / pj;
    }
    CVodeSensSVtolerances(mem, rtol, atolS);
    N_VDestroyVectorArray(atolS, ns);
  }
  CVodeSetSensErrCon(mem, SUNTRUE);

  // Stop times: knots and cycle bounds.
  std::vector<double> stops = motion.knots();
  const std::vector<double>& cycles = motion.cycle_bounds();
  stops.insert(stops.end(), cycles.begin(), cycles.end());
  stops.push_back(motion.end_time());
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());

  auto work = [&](const double* v) { return v[kWorkGas] + v[kWorkFriction]; };
  double t = t0;
  double w_start = work(y0.data());
  std::vector<double> dw_start(ns);
  for (int j = 0; j < ns; ++j) dw_start[j] = work(s0[j].data());
  size_t next_cycle = 1;
  out.ok = true;
  for (double ts : stops) {
    if (ts <= t) continue;
    CVodeSetStopTime(mem, ts);
    double tret = t;
    const int flag = CVode(mem, ts, y, &tret, CV_NORMAL);
    if (flag < 0) {
      out.ok = false;
      out.message = std::string("CVODES failed: ") + CVodeGetReturnFlagName(flag) +
                    " at t = " + std::to_string(tret);
      break;
    }
    CVodeGetSens(mem, &tret, yS);
    t = tret;
    if (next_cycle < cycles.size() && std::abs(t - cycles[next_cycle]) <= 1e-12 * (1 + t)) {
      const double* yv = N_VGetArrayPointer(y);
      out.energy_per_cycle.push_back(work(yv) - w_start);
      std::vector<double> d(ns);
      for (int j = 0; j < ns; ++j) {
        const double wj = work(N_VGetArrayPointer(yS[j]));
        d[j] = wj - dw_start[j];
        dw_start[j] = wj;
      }
      out.d_energy.push_back(d);
      w_start = work(yv);
      ++next_cycle;
    }
    // Restart at the knot: the drive's acceleration may jump here (not the sensitivities).
    // ReInit zeroes the step counter: bank it first.
    long segment_steps = 0;
    CVodeGetNumSteps(mem, &segment_steps);
    out.steps += segment_steps;
    CVodeReInit(mem, t, y);
    CVodeSensReInit(mem, CV_STAGGERED, yS);
  }
  N_VDestroyVectorArray(yS, ns);
  N_VDestroy(y);
  N_VDestroy(atol);
  CVodeFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(A);
  SUNContext_Free(&ctx);
  return out;
}

}  // namespace paa
