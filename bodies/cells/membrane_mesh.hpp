// SPDX-License-Identifier: MIT
// A closed triangulated membrane: vertices, outward-oriented triangles, the unique edges and the
// hinges (two triangles sharing an edge) that the spring, area, volume and bending forces act on.
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

namespace hemosph::bodies {

struct EdgeStatistics {
  double min = 0.0, mean = 0.0, max = 0.0;
};

struct MembraneMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<std::array<int, 2>> edges;      // unique, i < j
  // Per edge: {a, b, c, d} with the edge b-c, triangle (b, c, a)-ordered on one side and d the
  // opposite vertex of the other triangle: the dihedral a-b-c-d.
  std::vector<std::array<int, 4>> hinges;

  // Builds edges and hinges from the triangles; throws if the surface is not closed and manifold.
  void build_topology();
  double area() const;
  double volume() const;  // enclosed, positive for outward triangles
  EdgeStatistics edge_lengths() const;
  Eigen::Vector3d centroid() const;
};

// Generalised winding number about x of the mesh's triangles placed at `positions` (the mesh's
// vertices as they move): 1 inside the closed surface, 0 outside (Jacobson et al. 2013, from the
// solid angles of Van Oosterom & Strackee 1983).
double winding_number(const std::vector<Eigen::Vector3d>& positions, const MembraneMesh& mesh,
                      const Eigen::Vector3d& x);

}  // namespace hemosph::bodies
