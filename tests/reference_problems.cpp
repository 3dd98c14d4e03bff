#include "tests/reference_problems.h"

#include <cmath>
#include <cstdlib>

namespace paa::testing {

Scenario reference_impact() {
  Scenario s;
  s.controller.force_ref = 600.0;
  s.controller.hysteresis = 10.0;
  s.initial = {0.5e6, 0.5e6, 292.0, 292.0};
  s.drive.kind = DriveKind::kImpact;
  s.drive.impact = {5.0, 5.0, 10.0};
  return s;
}

Scenario reference_triangle() {
  Scenario s = reference_impact();
  s.controller.force_ref = 300.0;
  s.drive.kind = DriveKind::kTriangle;
  s.drive.triangle = {0.04, 0.25, 2};
  return s;
}

Scenario reference_sine() {
  Scenario s = reference_triangle();
  s.drive.kind = DriveKind::kSine;
  s.drive.sine = {0.04, 0.5 / (2.0 * M_PI * 0.04), 2};
  return s;
}

Scenario sealed_spring() {
  Scenario s = reference_sine();
  s.device.valve_area = 0.0;
  return s;
}

Scenario reference_table_from_sine() {
  Scenario s = reference_sine();
  const SineDrive sine = s.drive.sine;
  const double t_end = sine.cycles / sine.frequency;  // [s]
  const double dt = 1e-3;                             // [s] 1 kHz
  TableDrive table;
  table.source = "reference sine sampled at 1 kHz";
  for (long i = 0; i * dt < t_end; ++i) table.t.push_back(i * dt);
  if (t_end - table.t.back() < 0.5 * dt)
    table.t.back() = t_end;
  else
    table.t.push_back(t_end);
  for (double t : table.t)
    table.z.push_back(sine.amplitude * (1.0 - std::cos(2.0 * M_PI * sine.frequency * t)));
  s.drive.kind = DriveKind::kTable;
  s.drive.table = table;
  return s;
}

bool LinearDecay::rhs(double t, const double* y, double* ydot) const {
  ydot[0] = -lambda_ * y[0];
  return true;
}
void LinearDecay::events(double t, const double* y, double* g) const { g[0] = 0.5 - y[0]; }
void LinearDecay::event_rates(double t, const double* y, const double* ydot, double* gdot) const {
  gdot[0] = -ydot[0];
}
void LinearDecay::exact(double t, double* y) const { y[0] = std::exp(-lambda_ * t); }
double LinearDecay::event_time() const { return std::log(2.0) / lambda_; }

bool HarmonicOscillator::rhs(double t, const double* y, double* ydot) const {
  ydot[0] = y[1];
  ydot[1] = -omega_ * omega_ * y[0];
  return true;
}
void HarmonicOscillator::events(double t, const double* y, double* g) const {
  g[0] = y[0] - (1.0 - delta_);
}
void HarmonicOscillator::event_rates(double t, const double* y, const double* ydot,
                                     double* gdot) const {
  gdot[0] = ydot[0];
}
void HarmonicOscillator::exact(double t, double* y) const {
  y[0] = std::sin(omega_ * t);
  y[1] = omega_ * std::cos(omega_ * t);
}
double HarmonicOscillator::event_time() const {
  return delta_ > 0.0 ? std::asin(1.0 - delta_) / omega_ : INFINITY;
}

std::string source_dir() {
  if (const char* dir = std::getenv("PAA_SOURCE_DIR")) return dir;
#ifdef PAA_SOURCE_DIR
  return PAA_SOURCE_DIR;
#else
  return ".";
#endif
}

}  // namespace paa::testing
