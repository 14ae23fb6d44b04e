// SPDX-License-Identifier: MIT
#include "bodies/cells/evans_fung_1972.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace hemosph::bodies {
namespace {

// H(s) = h(r)^2 with s = (r/R0)^2: a polynomial, 0.25 (1 - s) (c0 + c1 s + c2 s^2)^2.
double squared_half_thickness(const EvansFungShape& f, double s) {
  const double p = f.c0 + f.c1 * s + f.c2 * s * s;
  return 0.25 * (1.0 - s) * p * p;
}
double squared_half_thickness_ds(const EvansFungShape& f, double s) {
  const double p = f.c0 + f.c1 * s + f.c2 * s * s;
  const double dp = f.c1 + 2.0 * f.c2 * s;
  return 0.25 * (-p * p + 2.0 * (1.0 - s) * p * dp);
}

// Geodesic sphere: every icosahedron face split into f^2 triangles, points pushed to the sphere.
MembraneMesh geodesic_sphere(int f) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Eigen::Vector3d, 12> ico = {
      Eigen::Vector3d(-1, g, 0), Eigen::Vector3d(1, g, 0), Eigen::Vector3d(-1, -g, 0), Eigen::Vector3d(1, -g, 0),
      Eigen::Vector3d(0, -1, g), Eigen::Vector3d(0, 1, g), Eigen::Vector3d(0, -1, -g), Eigen::Vector3d(0, 1, -g),
      Eigen::Vector3d(g, 0, -1), Eigen::Vector3d(g, 0, 1), Eigen::Vector3d(-g, 0, -1), Eigen::Vector3d(-g, 0, 1)};
  const int faces[20][3] = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  MembraneMesh m;
  // Shared points are found by their position, rounded: lattice points of neighbouring faces
  // coincide exactly up to round-off.
  std::map<std::tuple<long, long, long>, int> index;
  auto vertex = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d u = p.normalized();
    const auto key = std::make_tuple(std::lround(u.x() * 1e9), std::lround(u.y() * 1e9), std::lround(u.z() * 1e9));
    const auto it = index.find(key);
    if (it != index.end()) return it->second;
    m.vertices.push_back(u);
    index.emplace(key, static_cast<int>(m.vertices.size()) - 1);
    return static_cast<int>(m.vertices.size()) - 1;
  };
  for (const auto& fc : faces) {
    const Eigen::Vector3d &a = ico[fc[0]], &b = ico[fc[1]], &c = ico[fc[2]];
    auto point = [&](int i, int j) { return vertex(a + (b - a) * (double(i) / f) + (c - a) * (double(j) / f)); };
    for (int i = 0; i < f; ++i)
      for (int j = 0; i + j < f; ++j) {
        m.triangles.push_back({point(i, j), point(i + 1, j), point(i, j + 1)});
        if (i + j + 1 < f) m.triangles.push_back({point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)});
      }
  }
  return m;
}

}  // namespace

double EvansFungShape::half_thickness(double r) const {
  const double s = (r / radius) * (r / radius);
  return s >= 1.0 ? 0.0 : std::sqrt(squared_half_thickness(*this, s));
}

double EvansFungShape::implicit(const Eigen::Vector3d& x) const {
  const double s = (x.x() * x.x() + x.y() * x.y()) / (radius * radius);
  return x.z() * x.z() - squared_half_thickness(*this, s);
}

Eigen::Vector3d EvansFungShape::implicit_gradient(const Eigen::Vector3d& x) const {
  const double s = (x.x() * x.x() + x.y() * x.y()) / (radius * radius);
  const double dh = squared_half_thickness_ds(*this, s) * 2.0 / (radius * radius);
  return {-dh * x.x(), -dh * x.y(), 2.0 * x.z()};
}

Eigen::Vector3d EvansFungShape::project(const Eigen::Vector3d& x) const {
  Eigen::Vector3d p = x;
  for (int it = 0; it < 20; ++it) {
    const double f = implicit(p);
    const Eigen::Vector3d g = implicit_gradient(p);
    const double g2 = g.squaredNorm();
    if (g2 == 0.0) break;
    p -= (f / g2) * g;
    if (std::abs(f) < 1e-14) break;
  }
  return p;
}

MembraneMesh make_evans_fung_mesh(int frequency, const EvansFungShape& shape) {
  if (frequency < 2) throw std::invalid_argument("Evans-Fung mesh: geodesic frequency must be >= 2");
  MembraneMesh m = geodesic_sphere(frequency);
  // The sphere's orientation is outward; the map below keeps it (it preserves the side of every
  // point and the order around it).
  for (auto& v : m.vertices) {
    const double rho = std::min(1.0, std::hypot(v.x(), v.y()));
    const double h = shape.half_thickness(rho * shape.radius);
    v = Eigen::Vector3d(shape.radius * v.x(), shape.radius * v.y(), v.z() >= 0 ? h : -h);
  }
  m.build_topology();
  // Tangential umbrella relaxation on the surface: each vertex moves halfway to the mean of its
  // neighbours, within its tangent plane, then back onto the surface. Evens the edge lengths
  // (the plain map crowds the rim) without moving the surface.
  std::vector<std::vector<int>> neighbours(m.vertices.size());
  for (const auto& e : m.edges) {
    neighbours[e[0]].push_back(e[1]);
    neighbours[e[1]].push_back(e[0]);
  }
  std::vector<Eigen::Vector3d> next(m.vertices.size());
  for (int it = 0; it < 400; ++it) {
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int j : neighbours[i]) mean += m.vertices[j];
      mean /= static_cast<double>(neighbours[i].size());
      Eigen::Vector3d d = 0.5 * (mean - m.vertices[i]);
      const Eigen::Vector3d n = shape.implicit_gradient(m.vertices[i]).normalized();
      d -= d.dot(n) * n;
      next[i] = shape.project(m.vertices[i] + d);
    }
    m.vertices.swap(next);
  }
  // Then springs of one common rest length (the mean edge), same tangential move and projection:
  // the umbrella step equalises angles, this one lengths.
  for (int it = 0; it < 600; ++it) {
    const double mean_edge = m.edge_lengths().mean;
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      for (int j : neighbours[i]) {
        const Eigen::Vector3d r = m.vertices[j] - m.vertices[i];
        const double l = r.norm();
        d += (l - mean_edge) / l * r;
      }
      d *= 0.1;
      const Eigen::Vector3d n = shape.implicit_gradient(m.vertices[i]).normalized();
      d -= d.dot(n) * n;
      next[i] = shape.project(m.vertices[i] + d);
    }
    m.vertices.swap(next);
  }
  return m;
}

int geodesic_frequency_for(int vertices) {
  int best = 2;
  for (int f = 2; f < 64; ++f)
    if (std::abs(10 * f * f + 2 - vertices) < std::abs(10 * best * best + 2 - vertices)) best = f;
  return best;
}

}  // namespace hemosph::bodies
