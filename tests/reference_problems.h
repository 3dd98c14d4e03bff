// reference_problems.h: the scenarios the tests share, kept in one place.
// Each is the paper's device (MODEL.md table) unless its comment says otherwise.
#pragma once

#include <cmath>
#include <string>

#include "core/simulate.h"

namespace paa::testing {

// The benchmark impact of the kernel issue: M = 5 kg, v0 = 5 m/s, F_ref = 600 N, dF = 10 N,
// p_init = 0.5 MPa.
Scenario reference_impact();

// Two-cycle triangle at 0.25 m/s, amplitude 0.04 m, CTRL 300 N, p_init 0.5 MPa (Figures 11-12).
Scenario reference_triangle();

// Two-cycle sine at 0.5 m/s peak speed (a = 0.04 m, f = v / (2 pi a)), CTRL 300 N (Figure 9).
Scenario reference_sine();

// A sealed double-chamber gas spring (valve_area = 0) under the reference sine.
Scenario sealed_spring();

// The reference sine as a recorded table: z(t) sampled at 1 kHz over its two cycles (the
// last sample at the sine's end), driven through the natural cubic spline of the table drive.
Scenario reference_table_from_sine();

// --- Problems with exact solutions, for the generic integrator suite run on both paths
// (tests/core/integrators_test.cpp). Each is an OdeSystem with its exact state at any t.

class ExactProblem : public OdeSystem {
 public:
  virtual void exact(double t, double* y) const = 0;
  virtual double t_end() const = 0;  // [s] the run is [0, t_end]
  // The exact time of the first rising crossing of event 0 (infinity: none).
  virtual double event_time() const = 0;
  void scales(double* scale) const override {
    for (int i = 0; i < size(); ++i) scale[i] = 1.0;
  }
};

// y' = -lambda y, y(0) = 1: y = exp(-lambda t) on [0, 3 / lambda]. Event 0, g = 1/2 - y, rises
// through zero when y falls to 1/2: t* = ln 2 / lambda.
class LinearDecay final : public ExactProblem {
 public:
  explicit LinearDecay(double lambda = 2.0) : lambda_(lambda) {}
  int size() const override { return 1; }
  int num_events() const override { return 1; }
  bool rhs(double t, const double* y, double* ydot) const override;
  void events(double t, const double* y, double* g) const override;
  void event_rates(double t, const double* y, const double* ydot, double* gdot) const override;
  void exact(double t, double* y) const override;
  double t_end() const override { return 3.0 / lambda_; }
  double event_time() const override;

 private:
  double lambda_;  // [1/s]
};

// Harmonic oscillator y0' = y1, y1' = -w^2 y0 with y(0) = (0, w): y0 = sin(w t) on two
// periods. Event 0, g = y0 - (1 - delta): for a small delta > 0 it is above zero only for
// |w t - pi/2| < acos(1 - delta) ~ sqrt(2 delta), far shorter than any step (a grazing
// crossing): t* = asin(1 - delta) / w. delta < 0: g stays below zero (no event).
class HarmonicOscillator final : public ExactProblem {
 public:
  HarmonicOscillator(double omega, double delta) : omega_(omega), delta_(delta) {}
  int size() const override { return 2; }
  int num_events() const override { return 1; }
  bool rhs(double t, const double* y, double* ydot) const override;
  void events(double t, const double* y, double* g) const override;
  void event_rates(double t, const double* y, const double* ydot, double* gdot) const override;
  void exact(double t, double* y) const override;
  double t_end() const override { return 4.0 * M_PI / omega_; }
  double event_time() const override;

 private:
  double omega_;  // [1/s]
  double delta_;  // [-]
};

// The folder of the source tree (for data files the tests read).
std::string source_dir();

}  // namespace paa::testing
