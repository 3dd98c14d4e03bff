// drives.h: what moves the piston (MODEL.md section 6).
//
// Kinematic drives impose z(t) (sine, triangle, or a cubic spline through a recorded table);
// the impact drive integrates a body of mass M that meets the rod at z = 0 with speed v0.
// A Drive is immutable once built and answers z, zdot, zddot at any time, plus the times
// ("knots") where its motion is not smooth, which the integrators never step across.
#pragma once

#include <string>
#include <vector>

#include "core/names.h"

namespace paa {

struct SineDrive {
  double amplitude = 0.04;  // [m] a in z = a (1 - cos 2 pi f t)
  double frequency = 1.0;   // [Hz] f
  int cycles = 2;           // [-]
};

struct TriangleDrive {
  double amplitude = 0.04;  // [m] a: z goes from 0 to 2a and back
  double speed = 0.25;      // [m/s] constant speed |zdot|
  int cycles = 2;           // [-]
};

// z(t) from a recording: a natural cubic spline through the samples (knots at every sample).
struct TableDrive {
  std::vector<double> t;  // [s] strictly increasing
  std::vector<double> z;  // [m]
  std::string source;     // file the table came from (for messages)
};

struct ImpactDrive {
  double mass = 5.0;       // [kg] M
  double speed = 5.0;      // [m/s] v0 > 0 at first contact
  double max_time = 10.0;  // [s] give up (status kTimeLimit) if the impact has not ended
};

enum class DriveKind { kSine, kTriangle, kTable, kImpact };

struct DriveSpec {
  DriveKind kind = DriveKind::kImpact;
  SineDrive sine;
  TriangleDrive triangle;
  TableDrive table;
  ImpactDrive impact;
};

// The [test] drive names (a table drive is "kinematic": z(t) from a recording).
constexpr NameTable<DriveKind, 4> kDriveNames{{{
    {DriveKind::kSine, "sine"},
    {DriveKind::kTriangle, "triangle"},
    {DriveKind::kImpact, "impact"},
    {DriveKind::kTable, "kinematic"},
}}};
inline const char* drive_name(DriveKind kind) { return kDriveNames.name(kind); }

// A kinematic drive evaluated at time t (z, zdot, zddot), with its knots.
class KinematicMotion {
 public:
  explicit KinematicMotion(const DriveSpec& spec);

  double start_time() const { return t0_; }
  double end_time() const { return t1_; }
  // Sorted times in (start_time, end_time) where the motion is not smooth: steps end there.
  const std::vector<double>& knots() const { return knots_; }
  // Cycle boundaries (start and end included) for energy_per_cycle; a table has one cycle.
  const std::vector<double>& cycle_bounds() const { return cycles_; }

  // z [m], zdot [m/s], zddot [m/s^2] at time t; `hint` speeds up the table search.
  // `segment` >= 0 names the piece between knots that t belongs to (the integrators never
  // step across a knot, so a step that ends at a reversal is still evaluated on its own
  // stroke there); -1 decides from t alone (a reversal belongs to the stroke it starts).
  void evaluate(double t, double* z, double* zdot, double* zddot, size_t* hint = nullptr,
                int segment = -1) const;

 private:
  DriveKind kind_;
  SineDrive sine_;
  TriangleDrive triangle_;
  std::vector<double> t_, z_, m_;  // table: knots, values, second derivatives of the spline
  double t0_ = 0.0, t1_ = 0.0;
  double stroke_time_ = 0.0;  // [s] triangle: one stroke 0 -> 2a, 2a / v
  std::vector<double> knots_, cycles_;
};

}  // namespace paa
