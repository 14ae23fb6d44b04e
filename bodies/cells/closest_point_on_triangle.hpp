// SPDX-License-Identifier: MIT
// The point of a triangle nearest to a point, with its barycentric coordinates: the point's
// projection on the triangle's plane if it falls inside, else the nearest point of the nearest
// edge (or vertex), found by the Voronoi regions of the vertices and edges (Ericson 2005,
// Real-Time Collision Detection, section 5.1.5). Used to measure how far fluid lies from a
// membrane (coupling/membrane_barrier.hpp) and to clear the fluid lattice around a cell.
#pragma once
#include <array>

#include <Eigen/Core>

namespace hemosph::bodies {

struct TrianglePoint {
  Eigen::Vector3d point;
  std::array<double, 3> weight;  // barycentric: point = w0 a + w1 b + w2 c, the weights >= 0, sum 1
};

inline TrianglePoint closest_point_on_triangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ax = x - a;
  const double d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, {1.0, 0.0, 0.0}};  // vertex a's region
  const Eigen::Vector3d bx = x - b;
  const double d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0.0 && d4 <= d3) return {b, {0.0, 1.0, 0.0}};  // vertex b's
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {  // edge ab's
    const double v = d1 / (d1 - d3);
    return {a + v * ab, {1.0 - v, v, 0.0}};
  }
  const Eigen::Vector3d cx = x - c;
  const double d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0.0 && d5 <= d6) return {c, {0.0, 0.0, 1.0}};  // vertex c's
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {  // edge ac's
    const double w = d2 / (d2 - d6);
    return {a + w * ac, {1.0 - w, 0.0, w}};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {  // edge bc's
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), {0.0, 1.0 - w, w}};
  }
  const double denom = 1.0 / (va + vb + vc);  // inside the face
  const double v = vb * denom, w = vc * denom;
  return {a + v * ab + w * ac, {1.0 - v - w, v, w}};
}

}  // namespace hemosph::bodies
