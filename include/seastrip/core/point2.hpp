#pragma once
/// \file
/// A point or vector in the plane of a ship cross-section: y horizontal (to port), z up [m].

#include <cmath>

namespace seastrip {

struct Point2 {
  double y = 0.0;  ///< horizontal coordinate, positive to port [m]
  double z = 0.0;  ///< vertical coordinate, positive up, z = 0 the still waterline [m]

  friend constexpr Point2 operator+(Point2 a, Point2 b) { return {a.y + b.y, a.z + b.z}; }
  friend constexpr Point2 operator-(Point2 a, Point2 b) { return {a.y - b.y, a.z - b.z}; }
  friend constexpr Point2 operator*(double s, Point2 a) { return {s * a.y, s * a.z}; }
  friend constexpr bool operator==(Point2 a, Point2 b) = default;
};

[[nodiscard]] constexpr double dot(Point2 a, Point2 b) { return a.y * b.y + a.z * b.z; }
/// z-component of the 2D cross product a x b (positive when b is anticlockwise from a).
[[nodiscard]] constexpr double cross(Point2 a, Point2 b) { return a.y * b.z - a.z * b.y; }
/// Euclidean length (plain sqrt: section coordinates never approach overflow, and hypot is slow).
[[nodiscard]] inline double norm(Point2 a) { return std::sqrt(a.y * a.y + a.z * a.z); }

}  // namespace seastrip
