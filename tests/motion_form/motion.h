// Gestures written for the motion-form tests, rendered by `coverbal render` and measured from animation.bvh
// alone (forward kinematics of the built-in skeleton), as a user checking the output would.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "../support/rendered.h"

namespace coverbal::test {

// `murml` written to FOLDER/NAME.xml and rendered into FOLDER/NAME (a failed render fails the test).
inline Rendered render_text(const std::filesystem::path& folder, const std::string& name,
                            const std::string& murml) {
  const std::filesystem::path input = folder / (name + ".xml");
  std::ofstream(input) << murml;
  Rendered r = render(input, folder / name);
  EXPECT_EQ(r.run.status, 0) << r.run.out;
  return r;
}

// An utterance of one right-arm gesture on "this is how it goes" whose constraints are `constraints` (MURML
// inside <parallel>); the stroke spans the affiliate.
inline std::string one_gesture(const std::string& constraints) {
  return "<definition><utterance><specification>Look, <time id=\"t1\"/> this is how it goes around, "
         "<time id=\"t2\"/> you see.</specification><behaviorspec id=\"g\"><gesture><affiliate onset=\"t1\" "
         "end=\"t2\"/><constraints><parallel>" +
         constraints + "</parallel></constraints></gesture></behaviorspec></utterance></definition>";
}

// The right wrist's places in the body frame over the stroke of the render's first gesture (empty when it
// has none).
inline std::vector<Eigen::Vector3d> stroke_path(const Rendered& r) {
  std::vector<Eigen::Vector3d> out;
  if (r.timeline["gestures"].empty()) return out;
  for (const auto& p : r.timeline["gestures"][0]["phases"]) {
    if (p["type"] != "stroke") continue;
    for (int f = r.frame_at(p["start"].get<double>()); f <= r.frame_at(p["end"].get<double>()); ++f)
      out.push_back(r.right[f].cast<double>());
  }
  return out;
}

// A path's points in the plane through their mean with normal `n`, in two coordinates.
inline std::vector<Eigen::Vector2d> in_plane(const std::vector<Eigen::Vector3d>& path,
                                             const Eigen::Vector3d& n) {
  Eigen::Vector3d u = n.unitOrthogonal(), v = n.normalized().cross(u);
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : path) out.emplace_back(p.dot(u), p.dot(v));
  return out;
}

// The least-squares circle through points (Kasa's fit): its centre; nullopt for fewer than three.
inline std::optional<Eigen::Vector2d> circle_centre(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3) return std::nullopt;
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    a.row(static_cast<Eigen::Index>(i)) << points[i].x(), points[i].y(), 1.0;
    b(static_cast<Eigen::Index>(i)) = -(points[i].squaredNorm());
  }
  const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
  return Eigen::Vector2d(-x(0) / 2.0, -x(1) / 2.0);
}

// The smallest over the largest distance of the points from `centre`: 1 for a circle.
inline double roundness(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& centre) {
  double lo = 1e300, hi = 0.0;
  for (const auto& p : points) {
    lo = std::min(lo, (p - centre).norm());
    hi = std::max(hi, (p - centre).norm());
  }
  return hi > 0.0 ? lo / hi : 0.0;
}

// The roundness of a path seen along `normal`, about its least-squares circle: 0 for fewer than three points.
inline double path_roundness(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& normal) {
  const auto plane = in_plane(path, normal);
  const auto centre = circle_centre(plane);
  return centre ? roundness(plane, *centre) : 0.0;
}

}  // namespace coverbal::test
