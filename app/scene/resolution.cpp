// SPDX-License-Identifier: MIT
// `particles` (spacing, kernel, smoothing ratio, wall layers) and the geometry built at that
// resolution (`domain` / `vessel`, walls, obstacles, matrix: app/geometry.cpp).
#include <fmt/format.h>

#include <cmath>

#include "app/scene/draft.hpp"

namespace hemosph::app::scene {

template <int D>
void read_resolution(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  fluid::Model<D>& m = d.model;
  m.dp = r.quantity("particles.spacing");
  m.h = r.quantity("particles.smoothing_ratio") * m.dp;
  m.kernel = *fluid::kernel_by_name(r.choice("particles.kernel"));
  const double radius = m.support_radius();
  if (radius < 2.0 * m.dp * (1.0 - 1e-9))
    r.fail("particles.smoothing_ratio",
           fmt::format("gives the {} kernel a support radius of {:.3g} dp; it needs at least 2 dp to reach enough "
                       "neighbours (smoothing_ratio >= {:.3g} for this kernel)",
                       fluid::kernel_name(m.kernel), radius / m.dp, 2.0 / fluid::kernel_support(m.kernel)));
  const auto layers_given = r.optional_integer("particles.wall_layers");
  S.layout.wall_layers =
      layers_given ? static_cast<int>(*layers_given) : static_cast<int>(std::ceil(radius / m.dp - 1e-9));
  if (layers_given && *layers_given * m.dp < radius - 0.5 * m.dp)
    S.notes.push_back(
        fmt::format("particles.wall_layers = {} covers {:g} m, less than the kernel support {:g} m: "
                    "fluid next to walls sees a truncated kernel",
                    *layers_given, *layers_given * m.dp, radius));
  d.geometry = read_geometry<D>(r, m.dp, radius, S.layout.wall_layers);
  const Geometry<D>& geo = d.geometry;
  S.layout.conduit = geo.conduit;
  S.layout.gap = geo.gap;
  S.layout.vessel = geo.vessel;
  if (geo.vessel) {
    const long bins =
        r.optional_integer("output.axial_bins").value_or(std::max(4L, std::lround(geo.vessel->length / (2.0 * m.dp))));
    S.run.axial_bins = static_cast<int>(bins);
    S.run.reference_pressure = r.optional_quantity("vessel.reference_pressure");
  }
  const double grid_cells = ((geo.domain.hi - geo.domain.lo) / radius).prod();
  if (grid_cells > 2e9)
    r.fail("particles.spacing", fmt::format("too fine for this domain: {:.3g} neighbour cells", grid_cells));
  if (geo.vessel && geo.vessel->s0 > 0.0)
    S.notes.push_back(fmt::format(
        "stenosis: s0 = {:.4g}, throat radius {:.4g} m of {:.4g} m, length {:.4g} m at x = {:.4g} m", geo.vessel->s0,
        geo.vessel->throat_radius(), geo.vessel->radius, geo.vessel->stenosis_length, geo.vessel->center));
}

template void read_resolution<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void read_resolution<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene
