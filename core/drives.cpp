#include "core/drives.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace paa {

namespace {

// Second derivatives of the natural cubic spline through (t, z): the tridiagonal system
// h_{i-1} m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_i m_{i+1} = 6 (s_i - s_{i-1}), m_0 = m_n = 0.
std::vector<double> natural_spline(const std::vector<double>& t, const std::vector<double>& z) {
  const size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  std::vector<double> diag(n, 0.0), rhs(n, 0.0), upper(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6.0 * ((z[i + 1] - z[i]) / h1 - (z[i] - z[i - 1]) / h0);
  }
  // Thomas algorithm on rows 1..n-2 (sub-diagonal of row i is h_{i-1}).
  for (size_t i = 2; i + 1 < n; ++i) {
    const double w = (t[i] - t[i - 1]) / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
    if (i == 1) break;
  }
  return m;
}

}  // namespace

KinematicMotion::KinematicMotion(const DriveSpec& spec) : kind_(spec.kind) {
  switch (spec.kind) {
    case DriveKind::kSine: {
      sine_ = spec.sine;
      const double f = sine_.frequency;
      t0_ = 0.0;
      t1_ = sine_.cycles / f;
      for (int k = 1; k < 2 * sine_.cycles; ++k) knots_.push_back(k / (2.0 * f));  // reversals
      for (int k = 0; k <= sine_.cycles; ++k) cycles_.push_back(k / f);
      break;
    }
    case DriveKind::kTriangle: {
      triangle_ = spec.triangle;
      const double half = 2.0 * triangle_.amplitude / triangle_.speed;  // one stroke 0 -> 2a
      stroke_time_ = half;
      t0_ = 0.0;
      t1_ = 2.0 * half * triangle_.cycles;
      for (int k = 1; k < 2 * triangle_.cycles; ++k) knots_.push_back(k * half);
      for (int k = 0; k <= triangle_.cycles; ++k) cycles_.push_back(2.0 * half * k);
      break;
    }
    case DriveKind::kTable: {
      if (spec.table.t.size() < 2 || spec.table.t.size() != spec.table.z.size())
        throw std::invalid_argument("table drive needs at least two (t, z) samples");
      t_ = spec.table.t;
      z_ = spec.table.z;
      m_ = natural_spline(t_, z_);
      t0_ = t_.front();
      t1_ = t_.back();
      knots_.assign(t_.begin() + 1, t_.end() - 1);
      cycles_ = {t0_, t1_};
      break;
    }
    case DriveKind::kImpact:
      throw std::invalid_argument("the impact drive is not kinematic");
  }
}

void KinematicMotion::evaluate(double t, double* z, double* zdot, double* zddot, size_t* hint,
                               int segment) const {
  switch (kind_) {
    case DriveKind::kSine: {
      // z = a (1 - cos 2 pi f t)  (MODEL.md 6)
      const double w = 2.0 * M_PI * sine_.frequency;
      const double c = std::cos(w * t), s = std::sin(w * t);
      *z = sine_.amplitude * (1.0 - c);
      *zdot = sine_.amplitude * w * s;
      *zddot = sine_.amplitude * w * w * c;
      return;
    }
    case DriveKind::kTriangle: {
      const double half = stroke_time_;
      if (segment >= 0) {
        // Stroke `segment` starts at segment * half: even strokes go in, odd ones out.
        const double tau = t - t0_ - segment * half;
        const bool in = segment % 2 == 0;
        *z = in ? triangle_.speed * tau : 2.0 * triangle_.amplitude - triangle_.speed * tau;
        *zdot = in ? triangle_.speed : -triangle_.speed;
        *zddot = 0.0;
        return;
      }
      const double period = 2.0 * half;
      const double q = (t - t0_) / period;
      double phase = (q - std::floor(q)) * period;  // cheaper than fmod in the hot path
      // Ties at a reversal go to the stroke that starts there: the integrators evaluate a
      // step that begins at a knot from its right.
      if (phase < half) {
        *z = triangle_.speed * phase;
        *zdot = triangle_.speed;
      } else {
        *z = triangle_.speed * (2.0 * half - phase);
        *zdot = -triangle_.speed;
      }
      *zddot = 0.0;
      return;
    }
    case DriveKind::kTable: {
      const size_t n = t_.size();
      size_t i = hint ? *hint : 0;
      if (i >= n - 1) i = n - 2;
      if (!(t_[i] <= t && t < t_[i + 1])) {
        // The integrators' calls move by less than a knot interval (a step's stages ahead, its
        // dense output and midpoint back): the neighbours first, then a binary search. Every
        // branch finds the one i with t_[i] <= t < t_[i+1] (or the end pieces).
        if (t >= t_[i + 1] && i + 2 < n && t < t_[i + 2]) {
          ++i;
        } else if (t < t_[i] && i > 0 && t >= t_[i - 1]) {
          --i;
        } else {
          const auto it = std::upper_bound(t_.begin(), t_.end(), t);
          i = it == t_.begin() ? 0 : static_cast<size_t>(it - t_.begin()) - 1;
          if (i >= n - 1) i = n - 2;
        }
      }
      if (hint) *hint = i;
      const double h = t_[i + 1] - t_[i];
      const double a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
      const double m0 = m_[i], m1 = m_[i + 1];
      *z = a * z_[i] + b * z_[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
      *zdot =
          (z_[i + 1] - z_[i]) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
      *zddot = a * m0 + b * m1;
      return;
    }
    case DriveKind::kImpact:
      break;
  }
  *z = *zdot = *zddot = 0.0;
}

}  // namespace paa
