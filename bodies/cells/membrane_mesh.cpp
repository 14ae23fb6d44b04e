// SPDX-License-Identifier: MIT
#include "bodies/cells/membrane_mesh.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace hemosph::bodies {

void MembraneMesh::build_topology() {
  // Directed edge (i -> j) of a triangle, with the triangle's third vertex.
  std::map<std::pair<int, int>, int> opposite;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3], third = t[(k + 2) % 3];
      if (!opposite.emplace(std::make_pair(i, j), third).second)
        throw std::invalid_argument("membrane mesh: edge " + std::to_string(i) + "-" + std::to_string(j) +
                                    " used twice in the same direction (inconsistent orientation)");
    }
  edges.clear();
  hinges.clear();
  for (const auto& [e, a] : opposite) {
    const auto back = opposite.find({e.second, e.first});
    if (back == opposite.end())
      throw std::invalid_argument("membrane mesh: edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                                  " has one triangle (the surface is not closed)");
    if (e.first > e.second) continue;
    edges.push_back({e.first, e.second});
    hinges.push_back({a, e.first, e.second, back->second});
  }
}

double MembraneMesh::area() const {
  double a = 0.0;
  for (const auto& t : triangles)
    a += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  return a;
}

double MembraneMesh::volume() const {
  const Eigen::Vector3d c = centroid();
  double v = 0.0;
  for (const auto& t : triangles) v += (vertices[t[0]] - c).dot((vertices[t[1]] - c).cross(vertices[t[2]] - c)) / 6.0;
  return v;
}

EdgeStatistics MembraneMesh::edge_lengths() const {
  EdgeStatistics s;
  if (edges.empty()) return s;
  s.min = 1e300;
  for (const auto& e : edges) {
    const double l = (vertices[e[1]] - vertices[e[0]]).norm();
    s.min = std::min(s.min, l);
    s.max = std::max(s.max, l);
    s.mean += l;
  }
  s.mean /= static_cast<double>(edges.size());
  return s;
}

Eigen::Vector3d MembraneMesh::centroid() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) c += v;
  return vertices.empty() ? c : Eigen::Vector3d(c / static_cast<double>(vertices.size()));
}

double winding_number(const std::vector<Eigen::Vector3d>& v, const MembraneMesh& mesh, const Eigen::Vector3d& x) {
  double omega = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = v[t[0]] - x, b = v[t[1]] - x, c = v[t[2]] - x;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * M_PI);
}

}  // namespace hemosph::bodies
