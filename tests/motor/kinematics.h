// Kinematic analysis of wrist paths sampled at 240 Hz, for the motor tests: finite-difference velocity,
// speed peaks, log dimensionless jerk, velocity continuity.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace coverbal::motor::testing {

inline constexpr double kRate = 240.0;

struct Sampled {
  double t0 = 0.0;
  double dt = 1.0 / kRate;
  std::vector<Eigen::Vector3d> x;  // positions at t0 + k dt

  double time(int k) const { return t0 + k * dt; }
  int index(double t) const { return static_cast<int>(std::lround((t - t0) / dt)); }
  int size() const { return static_cast<int>(x.size()); }

  // Central-difference velocity at sample k (one-sided at the ends).
  Eigen::Vector3d velocity(int k) const {
    const int n = size();
    if (k <= 0) return (x[1] - x[0]) / dt;
    if (k >= n - 1) return (x[n - 1] - x[n - 2]) / dt;
    return (x[k + 1] - x[k - 1]) / (2.0 * dt);
  }
  std::vector<double> speed() const {
    std::vector<double> s(x.size());
    for (int k = 0; k < size(); ++k) s[k] = velocity(k).norm();
    return s;
  }
};

inline Sampled sample(const std::function<Eigen::Vector3d(double)>& f, double t0, double t1) {
  Sampled s;
  s.t0 = t0;
  const int n = static_cast<int>(std::floor((t1 - t0) * kRate + 1e-9)) + 1;
  for (int k = 0; k < n; ++k) s.x.push_back(f(t0 + k / kRate));
  return s;
}

// Indices of the speed peaks in [from, to]: local maxima standing out by more than `prominence` times the
// largest speed there from the lowest speed on each side before a higher point (topographic prominence;
// of equal maxima only the last counts, so a flat top is one peak).
inline std::vector<int> speed_peaks(const std::vector<double>& v, int from, int to,
                                    double prominence = 0.05) {
  from = std::max(from, 0);
  to = std::min(to, static_cast<int>(v.size()) - 1);
  double vmax = 0.0;
  for (int k = from; k <= to; ++k) vmax = std::max(vmax, v[k]);
  std::vector<int> peaks;
  for (int k = from + 1; k < to; ++k) {
    if (!(v[k] > v[k - 1] && v[k] >= v[k + 1])) continue;
    double left = v[k], right = v[k];
    for (int j = k - 1; j >= from && v[j] <= v[k]; --j) left = std::min(left, v[j]);
    for (int j = k + 1; j <= to && v[j] < v[k]; ++j) right = std::min(right, v[j]);
    if (v[k] - std::max(left, right) > prominence * vmax) peaks.push_back(k);
  }
  return peaks;
}

// Log dimensionless jerk of the speed profile over samples [from, to] (Balasubramanian, Melendez-Calderon &
// Burdet 2012): -ln(T^3 / v_peak^2 * integral (d^2 v / dt^2)^2 dt) with v the speed, its second derivative by
// differences of the central-difference speeds. (The version on the velocity vector also counts the
// turning of the velocity: an ideal minimum-jerk semicircle scores -7.1 on it, but -5.3 on the speed.)
inline double log_dimensionless_jerk(const Sampled& s, int from, int to) {
  const double dt = s.dt;
  // Speeds from central differences only (one-sided ones at the ends would distort the second differences).
  std::vector<double> v;
  for (int k = std::max(from, 1); k <= std::min(to, s.size() - 2); ++k) v.push_back(s.velocity(k).norm());
  double vpeak = 0.0, integral = 0.0;
  for (double x : v) vpeak = std::max(vpeak, x);
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    const double a = (v[k + 1] - 2.0 * v[k] + v[k - 1]) / (dt * dt);
    integral += a * a * dt;
  }
  const double T = (to - from) * dt;
  return -std::log(T * T * T / (vpeak * vpeak) * integral);
}

// The largest frame-to-frame change of the finite-difference velocity (x_{k+1} - x_k) / dt.
inline double max_velocity_step(const Sampled& s, int from = 0, int to = -1) {
  if (to < 0) to = s.size() - 1;
  double m = 0.0;
  for (int k = from; k + 2 <= to; ++k) {
    const Eigen::Vector3d a = (s.x[k + 1] - s.x[k]) / s.dt, b = (s.x[k + 2] - s.x[k + 1]) / s.dt;
    m = std::max(m, (b - a).norm());
  }
  return m;
}

}  // namespace coverbal::motor::testing
