#include "motor/bspline.h"

#include <algorithm>
#include <cmath>

namespace coverbal::motor {
namespace {

// Band widths of the interpolation matrix. Sorted by time, constraint row r involves the four control
// points of its span, which lie within r-3..r+3 for the knot layouts of trajectory formation (one double
// knot per breakpoint, single knots at inner points); partial pivoting widens the upper band to kl + ku.
constexpr int kLower = 3;
constexpr int kUpper = 3;
constexpr int kWidth = 2 * kLower + kUpper + 1;
static_assert(kWidth == 10);

constexpr double kSingular = 1e-12;

}  // namespace

// The values of the basis functions of every degree p = 0..3 nonzero on span s at x: n[p][j] is
// N_{s-p+j,p}(x), by the triangular Cox-de Boor scheme over the distances of x to the span's knots.
void basis_table(std::span<const double> t, int s, double x, double n[4][4]) {
  double left[4], right[4];
  n[0][0] = 1.0;
  for (int p = 1; p <= kSplineDegree; ++p) {
    left[p] = x - t[s + 1 - p];
    right[p] = t[s + p] - x;
    double carry = 0.0;
    for (int r = 0; r < p; ++r) {
      const double w = right[r + 1] + left[p - r];
      const double q = w > 0.0 ? n[p - 1][r] / w : 0.0;
      n[p][r] = carry + right[r + 1] * q;
      carry = left[p - r] * q;
    }
    n[p][p] = carry;
  }
}

void cubic_basis(std::span<const double> t, int s, double x, std::array<std::array<double, 4>, 4>& out,
                 int max_derivative) {
  // d[k][p][j]: k-th derivative of N_{s-p+j,p}, from N'_{i,p} = p (N_{i,p-1} / (t_{i+p} - t_i) -
  // N_{i+1,p-1} / (t_{i+p+1} - t_{i+1})); terms over zero-length knot intervals vanish.
  double d[4][4][4];
  basis_table(t, s, x, d[0]);
  auto inv = [&](int lo, int hi) {
    const double w = t[hi] - t[lo];
    return w > 0.0 ? 1.0 / w : 0.0;
  };
  for (int k = 1; k <= max_derivative; ++k) {
    for (int p = k; p <= kSplineDegree; ++p) {
      for (int j = 0; j <= p; ++j) {
        const int i = s - p + j;
        const double left = j > 0 ? d[k - 1][p - 1][j - 1] : 0.0;
        const double right = j < p ? d[k - 1][p - 1][j] : 0.0;
        d[k][p][j] = p * (left * inv(i, i + p) - right * inv(i + 1, i + p + 1));
      }
    }
  }
  for (int k = 0; k <= kSplineDegree; ++k) {
    for (int j = 0; j < kSplineOrder; ++j) out[k][j] = k <= max_derivative ? d[k][kSplineDegree][j] : 0.0;
  }
}

int find_span(std::span<const double> t, double x) {
  const int n = static_cast<int>(t.size()) - kSplineOrder - 1;  // index of the last control point
  if (x >= t[n + 1]) {
    int s = n;
    while (s > kSplineDegree && t[s] >= t[s + 1]) --s;  // the last span of nonzero length
    return s;
  }
  if (x <= t[kSplineDegree]) x = t[kSplineDegree];
  // The last s with t[s] <= x; it then has t[s+1] > x, so the span is nonempty.
  const auto it = std::upper_bound(t.begin() + kSplineDegree, t.begin() + n + 2, x);
  return static_cast<int>(it - t.begin()) - 1;
}

void CubicBSpline::reserve(int max_controls) {
  const auto n = static_cast<std::size_t>(std::max(max_controls, kSplineOrder));
  knots_.reserve(n + kSplineOrder);
  controls_.reserve(n);
  span_start_.reserve(n);
  coefficients_.reserve(n);
  span_bounds_.reserve(n);
  band_.reserve(n);
  rhs_.reserve(n);
  derivative_controls_.reserve(n);
}

bool CubicBSpline::interpolate(std::span<const double> knots, std::span<const SplineConstraint> constraints) {
  knots_.clear();
  controls_.clear();
  span_start_.clear();
  coefficients_.clear();
  span_bounds_.clear();
  const int count = static_cast<int>(knots.size()) - kSplineOrder;
  if (count < kSplineOrder || static_cast<int>(constraints.size()) != count) return false;
  for (std::size_t i = 1; i < knots.size(); ++i) {
    if (!(knots[i] >= knots[i - 1])) return false;
  }
  if (!(knots[kSplineDegree] < knots[count])) return false;

  // Assemble the band: row r holds the basis values (or derivatives) of constraint r.
  band_.assign(static_cast<std::size_t>(count), {});
  rhs_.resize(static_cast<std::size_t>(count));
  auto at = [&](int row, int col) -> double& { return band_[row][col - row + kLower]; };
  std::array<std::array<double, 4>, 4> basis;
  for (int r = 0; r < count; ++r) {
    const SplineConstraint& c = constraints[r];
    if (c.derivative < 0 || c.derivative > 1 || !(c.time >= knots[kSplineDegree] && c.time <= knots[count])) {
      return false;
    }
    const int s = find_span(knots, c.time);
    cubic_basis(knots, s, c.time, basis, 1);
    for (int j = 0; j < kSplineOrder; ++j) {
      const int col = s - kSplineDegree + j;
      if (basis[c.derivative][j] == 0.0) continue;
      if (col - r < -kLower || col - r > kUpper) return false;  // outside the band: a layout we do not know
      at(r, col) = basis[c.derivative][j];
    }
    rhs_[r] = c.value;
  }

  // Gaussian elimination with partial pivoting within the band.
  for (int k = 0; k < count; ++k) {
    const int last_row = std::min(count - 1, k + kLower);
    const int last_col = std::min(count - 1, k + kLower + kUpper);
    int pivot = k;
    for (int i = k + 1; i <= last_row; ++i) {
      if (std::abs(at(i, k)) > std::abs(at(pivot, k))) pivot = i;
    }
    if (!(std::abs(at(pivot, k)) > kSingular)) return false;
    if (pivot != k) {
      for (int j = k; j <= last_col; ++j) std::swap(at(k, j), at(pivot, j));
      std::swap(rhs_[k], rhs_[pivot]);
    }
    for (int i = k + 1; i <= last_row; ++i) {
      const double f = at(i, k) / at(k, k);
      if (f == 0.0) continue;
      for (int j = k; j <= last_col; ++j) at(i, j) -= f * at(k, j);
      rhs_[i] -= f * rhs_[k];
    }
  }
  controls_.resize(static_cast<std::size_t>(count));
  for (int i = count - 1; i >= 0; --i) {
    Vec3d v = rhs_[i];
    for (int j = i + 1; j <= std::min(count - 1, i + kLower + kUpper); ++j) v -= at(i, j) * controls_[j];
    controls_[i] = v / at(i, i);
    if (!controls_[i].allFinite()) {  // non-finite constraints (the pivots alone do not show them)
      controls_.clear();
      return false;
    }
  }
  knots_.assign(knots.begin(), knots.end());

  // Each nonempty span as a polynomial in local time: Taylor coefficients at its start. The curve's k-th
  // derivative is a spline of degree 3 - k over the differenced control points
  // P^(k)_i = (4 - k) (P^(k-1)_{i+1} - P^(k-1)_i) / (t_{i+4} - t_{i+k}), so the coefficients come from the
  // lower-degree basis values alone.
  derivative_controls_.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    auto& d = derivative_controls_[i];
    d[0] = controls_[i];
  }
  for (int k = 1; k <= kSplineDegree; ++k) {
    for (int i = 0; i + k < count; ++i) {
      const double w = knots_[i + kSplineOrder] - knots_[i + k];
      auto& d = derivative_controls_[i];
      d[k] = Vec3d::Zero();
      if (w > 0.0) d[k] = ((kSplineOrder - k) / w) * (derivative_controls_[i + 1][k - 1] - d[k - 1]);
    }
  }
  double n[4][4];
  for (int s = kSplineDegree; s < count; ++s) {
    if (!(knots_[s] < knots_[s + 1])) continue;
    basis_table(knots_, s, knots_[s], n);
    std::array<Vec3d, 4> c;
    constexpr double kFactorial[4] = {1.0, 1.0, 2.0, 6.0};
    for (int k = 0; k <= kSplineDegree; ++k) {
      // Degree 3 - k functions N_{s-(3-k)+j}, j = 0..3-k, weigh the k-th differenced points with index
      // s - 3 + j (the differencing shifts the support by k knots).
      const int p = kSplineDegree - k;
      c[k].setZero();
      for (int j = 0; j <= p; ++j) c[k] += n[p][j] * derivative_controls_[s - kSplineDegree + j][k];
      c[k] /= kFactorial[k];
    }
    span_start_.push_back(knots_[s]);
    coefficients_.push_back(c);
    std::array<Vec3d, 2> bounds = {controls_[s - kSplineDegree], controls_[s - kSplineDegree]};
    for (int j = 1; j < kSplineOrder; ++j) {
      bounds[0] = bounds[0].cwiseMin(controls_[s - kSplineDegree + j]);
      bounds[1] = bounds[1].cwiseMax(controls_[s - kSplineDegree + j]);
    }
    span_bounds_.push_back(bounds);
  }
  return true;
}

int CubicBSpline::span_index(double t) const {
  const auto it = std::upper_bound(span_start_.begin(), span_start_.end(), t);
  return std::max(0, static_cast<int>(it - span_start_.begin()) - 1);
}

Vec3d CubicBSpline::evaluate(double t, int derivative) const {
  if (span_start_.empty() || derivative < 0 || derivative > kSplineDegree) return Vec3d::Zero();
  t = std::clamp(t, start_time(), end_time());
  const int i = span_index(t);
  const double u = t - span_start_[i];
  const auto& c = coefficients_[i];
  switch (derivative) {
    case 0:
      return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
    case 1:
      return c[1] + u * (2.0 * c[2] + u * 3.0 * c[3]);
    case 2:
      return 2.0 * c[2] + u * 6.0 * c[3];
    default:
      return 6.0 * c[3];
  }
}

void CubicBSpline::evaluate(double t, Vec3d* position, Vec3d* velocity) const {
  if (span_start_.empty()) {
    if (position) position->setZero();
    if (velocity) velocity->setZero();
    return;
  }
  t = std::clamp(t, start_time(), end_time());
  const int i = span_index(t);
  const double u = t - span_start_[i];
  const auto& c = coefficients_[i];
  if (position) *position = c[0] + u * (c[1] + u * (c[2] + u * c[3]));
  if (velocity) *velocity = c[1] + u * (2.0 * c[2] + u * 3.0 * c[3]);
}

Vec3d CubicBSpline::position_forward(double t, int& span) const {
  if (span_start_.empty()) return Vec3d::Zero();
  t = std::clamp(t, start_time(), end_time());
  const int last = static_cast<int>(span_start_.size()) - 1;
  span = std::clamp(span, 0, last);
  if (span_start_[span] > t) span = span_index(t);  // walked backwards: search
  while (span < last && span_start_[span + 1] <= t) ++span;
  const double u = t - span_start_[span];
  const auto& c = coefficients_[span];
  return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
}

double CubicBSpline::max_acceleration() const {
  double m = 0.0;
  for (std::size_t i = 0; i < span_start_.size(); ++i) {
    const double end = i + 1 < span_start_.size() ? span_start_[i + 1] : end_time();
    const auto& c = coefficients_[i];
    m = std::max(m, (2.0 * c[2]).norm());
    m = std::max(m, (2.0 * c[2] + (end - span_start_[i]) * 6.0 * c[3]).norm());
  }
  return m;
}

}  // namespace coverbal::motor
