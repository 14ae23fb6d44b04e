// SPDX-License-Identifier: MIT
#include "app/case/schema.hpp"

#include <fmt/format.h>

#include <regex>
#include <sstream>

#include "app/validation/validation_types.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/model.hpp"

namespace hemosph::app {
namespace {

template <class Table>
std::vector<std::string> names_of(const Table& t) {
  std::vector<std::string> out;
  for (const auto& c : t) out.emplace_back(c.name);
  return out;
}
// "name (meaning), name (meaning)": a choice's description from the table that defines it.
template <class Table>
std::string meanings_of(const Table& t) {
  std::string out;
  for (const auto& c : t) out += (out.empty() ? "" : "; ") + std::string(c.name) + ": " + std::string(c.meaning);
  return out;
}

KeySpec section(std::string path, std::string meaning) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::section;
  k.meaning = std::move(meaning);
  return k;
}
KeySpec quantity(std::string path, Dimension d, std::string unit, std::string def, std::string meaning) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::quantity;
  k.dimension = d;
  k.unit = std::move(unit);
  k.default_value = std::move(def);
  k.meaning = std::move(meaning);
  return k;
}
KeySpec positive(KeySpec k) {
  k.lower = 0.0;
  k.lower_inclusive = false;
  return k;
}
KeySpec non_negative(KeySpec k) {
  k.lower = 0.0;
  return k;
}
KeySpec range(KeySpec k, double lo, double hi) {
  k.lower = lo;
  k.upper = hi;
  return k;
}
KeySpec vector(std::string path, Dimension d, std::string unit, std::string def, std::string meaning) {
  KeySpec k = quantity(std::move(path), d, std::move(unit), std::move(def), std::move(meaning));
  k.kind = ValueKind::vector;
  return k;
}
KeySpec choice(std::string path, std::vector<std::string> choices, std::string def, std::string meaning) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::choice;
  k.choices = std::move(choices);
  k.default_value = std::move(def);
  k.meaning = std::move(meaning);
  return k;
}
KeySpec simple(std::string path, ValueKind kind, std::string def, std::string meaning) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = kind;
  k.default_value = std::move(def);
  k.meaning = std::move(meaning);
  return k;
}
KeySpec computed(KeySpec k, std::string how) {
  k.default_value.clear();
  k.computed_default = std::move(how);
  return k;
}
KeySpec optional(KeySpec k) {
  k.optional = true;
  return k;
}

// The table, one key per line (kept out of clang-format).
// clang-format off
std::vector<KeySpec> build_schema() {
  using fluid::kDensityDiffusions, fluid::kDensityModels, fluid::kIntegrators, fluid::kViscosityModels;
  const std::vector<std::string> sides = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  std::vector<KeySpec> s;
  s.push_back(computed(simple("name", ValueKind::text, "", "Case name used in outputs."), "the file name without .yaml"));
  s.push_back(optional(simple("description", ValueKind::text, "", "What the case is for (free text).")));
  s.push_back(range(simple("dimension", ValueKind::integer, "", "Spatial dimension: 2 or 3."), 2, 3));

  s.push_back(optional(section("domain", "The box the fluid lives in. Walls are built outside it, on the faces listed in `walls`. Give this or `vessel`.")));
  s.push_back(vector("domain.min", dim::length, "m", "", "Lower corner of the domain."));
  s.push_back(vector("domain.max", dim::length, "m", "", "Upper corner of the domain."));
  s.push_back(simple("domain.periodic", ValueKind::axes, "[]", "Periodic axes, e.g. [x] (section 4.5.3)."));

  s.push_back(optional(section("vessel", "A vessel along x, periodic (instead of `domain` and `walls`): a plane channel between walls at y = +-R(x) (2D) or a tube of radius R(x) (3D), filled with fluid.")));
  s.push_back(choice("vessel.shape", {"channel", "tube"}, "", "channel (2D) or tube (3D)."));
  s.push_back(positive(quantity("vessel.radius", dim::length, "m", "", "R0: half-width of the channel, radius of the tube.")));
  s.push_back(positive(quantity("vessel.length", dim::length, "m", "", "Periodic length along x (a whole number of spacings).")));
  s.push_back(optional(section("vessel.stenosis", "Cosine stenosis R(x) = R0 [1 - s0 (1 + cos(2 pi (x - xc)/Ls))] over |x - xc| <= Ls/2 (Varghese et al. 2007). Give one of area_reduction, diameter_reduction, s0.")));
  s.push_back(optional(range(quantity("vessel.stenosis.area_reduction", dim::none, "", "", "Cross-section reduction at the throat (e.g. 75 %): of the disc in a tube, of the width in a channel."), 0.0, 0.99)));
  s.push_back(optional(range(quantity("vessel.stenosis.diameter_reduction", dim::none, "", "", "Diameter reduction at the throat, 2 s0."), 0.0, 0.99)));
  s.push_back(optional(range(quantity("vessel.stenosis.s0", dim::none, "", "", "Severity s0 (throat radius R0 (1 - 2 s0))."), 0.0, 0.495)));
  s.push_back(computed(positive(quantity("vessel.stenosis.length", dim::length, "m", "", "Stenosis length Ls.")), "4 vessel.radius (2 diameters, as Varghese et al.)"));
  s.push_back(computed(quantity("vessel.stenosis.center", dim::length, "m", "", "Throat position xc."), "vessel.length / 2"));
  s.push_back(optional(quantity("vessel.reference_pressure", dim::pressure, "Pa", "", "Absolute pressure of the outlet for reported wall pressures, e.g. 30 mmHg: the last axial bin's mean of a periodic segment, the prescribed open_boundaries.outlet.pressure of a vessel with open ends; without it pressures are relative (WCSPH).")));

  s.push_back(section("particles", "Resolution and kernel."));
  s.push_back(positive(quantity("particles.spacing", dim::length, "m", "", "Initial particle spacing dp.")));
  s.push_back(range(quantity("particles.smoothing_ratio", dim::none, "", "1.3", "Smoothing length over spacing, h/dp."), 0.5, 5.0));
  s.push_back(range(simple("particles.max_count", ValueKind::integer, "20000000", "Refuse a case whose spacing would make more particles than this (a guard against a mistyped unit exhausting the memory)."), 1, 2000000000));
  s.push_back(choice("particles.kernel", fluid::kernel_names(), "wendland_c2", "Smoothing kernel (Eq. 2-19..2-24, Wendland C2)."));
  s.push_back(computed(range(simple("particles.wall_layers", ValueKind::integer, "", "Layers of boundary particles behind each wall."), 1, 20),
                       "ceil(kernel support / dp), enough to cover the support"));

  s.push_back(section("fluid", "The fluid's properties and initial state."));
  s.push_back(positive(quantity("fluid.density", dim::density, "kg/m^3", "1000 kg/m^3", "Rest density rho0.")));
  s.push_back(optional(non_negative(quantity("fluid.kinematic_viscosity", dim::kinematic_viscosity, "m^2/s", "",
                                             "Kinematic viscosity nu; give this or dynamic_viscosity."))));
  s.push_back(optional(non_negative(quantity("fluid.dynamic_viscosity", dim::dynamic_viscosity, "Pa*s", "",
                                             "Dynamic viscosity mu; give this or kinematic_viscosity."))));
  s.push_back(computed(positive(quantity("fluid.sound_speed", dim::velocity, "m/s", "", "Artificial sound speed c0.")),
                       "10 max(U, sqrt(2 g H)), the lower bound of Eq. 3-19 with the velocity scale U of `hemosph check`; with a laminar viscosity raised to where the acoustic step equals the viscous one if that is faster (it costs no steps)"));
  s.push_back(choice("fluid.eos", {"tait", "linear"}, "tait", "Equation of state: Tait (Eq. 3-15) or linear (Eq. 3-17)."));
  s.push_back(range(quantity("fluid.gamma", dim::none, "", "7", "Tait exponent."), 1.0, 10.0));
  s.push_back(quantity("fluid.background_pressure", dim::pressure, "Pa", "0 Pa", "Added to the EOS pressure (reporting absolute pressure; Morris's p = c^2 rho is c0^2 rho0)."));
  s.push_back(range(quantity("fluid.inertia_scale", dim::none, "", "1", "Inertia scaling s for creeping flows: the fluid's density and every cell's mass are multiplied by s and the body force and gravity (accelerations) divided by it, so viscous stresses, pressure gradients, cell mechanics and time stay physical while the Reynolds and Womersley numbers grow by s and sqrt(s); the explicit viscous step grows by s. Valid while the scaled Reynolds number stays below fluid.max_scaled_reynolds (the flow remains Stokes flow; docs/coupling.md)."), 1.0, 1e6));
  s.push_back(range(quantity("fluid.max_scaled_reynolds", dim::none, "", "0.1", "Largest Reynolds number (by `hemosph check`'s flow scales) that fluid.inertia_scale may reach."), 1e-6, 10.0));
  s.push_back(section("fluid.region", "Box filled with fluid on the lattice; default: the whole domain."));
  s.push_back(computed(vector("fluid.region.min", dim::length, "m", "", "Lower corner of the fluid block."), "domain.min"));
  s.push_back(computed(vector("fluid.region.max", dim::length, "m", "", "Upper corner of the fluid block."), "domain.max"));
  s.push_back(vector("fluid.initial_velocity", dim::velocity, "m/s", "0", "Initial velocity of all fluid."));
  s.push_back(quantity("fluid.initial_shear_rate", Dimension{{0, 0, -1, 0, 0}}, "s^-1", "0 s^-1", "Initial simple shear added to the initial velocity: u_x += rate (y - y_c), y_c the middle of the fluid region along y (start a Couette flow at its steady profile)."));
  s.push_back(optional(section("initial_conditions", "Initial fields as expressions of position (x, y, z in m), e.g. a decaying vortex or a developed profile: evaluated at every fluid particle by muparser (operators + - * / ^, sin cos tan exp log sqrt abs min max and more, `pi`; app/case/expression.hpp). Values are SI: build them from `constants`, which carry units.")));
  s.push_back(optional(simple("initial_conditions.constants", ValueKind::constants, "", "Named constants of the expressions, each a quantity with its unit (`U: 1 mm/s`, `L: 1 mm`), used in SI.")));
  s.push_back(optional(simple("initial_conditions.velocity", ValueKind::expression_vector, "", "Initial fluid velocity (m/s), one expression per axis; replaces fluid.initial_velocity and fluid.initial_shear_rate.")));
  s.push_back(optional(simple("initial_conditions.pressure", ValueKind::expression, "", "Initial fluid pressure (Pa) relative to the background pressure; each particle starts at the density the equation of state gives it (replaces the hydrostatic start).")));
  s.push_back(optional(simple("initial_conditions.solute", ValueKind::expression, "", "Initial solute concentration (mol/m^3) of every fluid particle (needs the solute section; replaces solute.initial, solute.background and solute.region).")));
  s.push_back(simple("fluid.hydrostatic_start", ValueKind::boolean, "true", "Start with the hydrostatic density of the fluid column under gravity."));

  s.push_back(vector("gravity", dim::acceleration, "m/s^2", "0", "Gravity (conservative; balanced by hydrostatic pressure)."));
  constexpr Dimension kMolar{{-3, 0, 0, 1, 0}};
  s.push_back(optional(section("solute", "A solute (a drug) carried by the fluid particles, with molecular diffusion dC/dt = D lap C (Cleary & Monaghan 1999); walls exchange none. Written to the snapshots as `solute`.")));
  s.push_back(non_negative(quantity("solute.diffusivity", dim::kinematic_viscosity, "m^2/s", "0 m^2/s", "Molecular diffusivity D (lidocaine in skin: 1.38e-8 m^2/s, dissertation Table 3-1).")));
  s.push_back(non_negative(quantity("solute.initial", kMolar, "mol/m^3", "0 mol/m^3", "Initial concentration inside solute.region (42.67 mol/m^3 at the needle, Table 3-1).")));
  s.push_back(non_negative(quantity("solute.background", kMolar, "mol/m^3", "0 mol/m^3", "Initial concentration elsewhere.")));
  s.push_back(optional(section("solute.region", "Box of the initial concentration; default: all fluid (or the needle).")));
  s.push_back(vector("solute.region.min", dim::length, "m", "", "Lower corner."));
  s.push_back(vector("solute.region.max", dim::length, "m", "", "Upper corner."));
  s.push_back(optional(section("solute.needle", "A microneedle holding the drug (instead of solute.region): a cone (3D) or triangle (2D) with its tip at `tip` and its base `length` above it along +y (2D) or +z (3D). The fluid particles inside start at solute.initial and are the drug particles counted by solute.depth_plane; porous-matrix grains are kept out of it (the needle displaced the tissue).")));
  s.push_back(vector("solute.needle.tip", dim::length, "m", "", "Position of the tip."));
  s.push_back(positive(quantity("solute.needle.length", dim::length, "m", "600 um", "Needle length (600 um in the dissertation, 3.2.1).")));
  s.push_back(positive(quantity("solute.needle.base_diameter", dim::length, "m", "400 um", "Diameter (2D: width) of the base.")));
  s.push_back(optional(quantity("solute.depth_plane", dim::length, "m", "", "Height (y in 2D, z in 3D) of a plane below the needle, e.g. the dermis-fat interface 2 mm under the skin surface: drug_crossing.csv counts the drug particles below it at every probe.")));
  s.push_back(optional(positive(quantity("solute.dose", Dimension{{0, 0, 0, 1, 0}}, "mol", "", "Drug in the needle (1.072e-9 mol in the study): shared by the drug particles, it turns the count below the plane into a concentration there."))));
  s.push_back(optional(positive(quantity("solute.effective_concentration", kMolar, "mol/m^3", "", "Minimum effective concentration below the plane (0.004267 mol/m^3, Table 3-1): the summary reports when it is first reached."))));

  s.push_back(section("body_force", "Driving body force per unit mass f(t) = mean + amplitude sin(2 pi t / period + phase)."));
  s.push_back(vector("body_force.mean", dim::acceleration, "m/s^2", "0", "Mean part (a pressure gradient over density)."));
  s.push_back(vector("body_force.amplitude", dim::acceleration, "m/s^2", "0", "Oscillating part."));
  s.push_back(positive(quantity("body_force.period", dim::time, "s", "0.8 s", "Period T (one heartbeat).")));
  s.push_back(quantity("body_force.phase", dim::none, "rad", "0", "Phase (rad, or deg with unit)."));
  s.push_back(range(quantity("body_force.time_compression", dim::none, "", "1", "Run the pulse K times faster: the simulated period is period / K (time.end and output intervals are simulated time; probes add the physical time K t). For quasi-steady flow only: `hemosph check` prints the largest K for 1 % and 5 % error."), 1.0, 1e6));
  s.push_back(positive(quantity("body_force.max_compressed_womersley", dim::none, "", "0.5", "Bound on the compressed Womersley number R sqrt(K omega / nu) (R: vessel radius or half the gap); a larger one is refused.")));
  s.push_back(optional(simple("body_force.waveform", ValueKind::text, "", "CSV file (relative to the case) of time (s) and acceleration (m/s^2) over one period, repeated with `period`, along `direction`; replaces mean and amplitude.")));
  s.push_back(vector("body_force.direction", dim::none, "", "[1, 0, 0]", "Unit direction of the tabulated waveform (normalised)."));
  s.push_back(choice("body_force.region", {"all", "inlet_slab"}, "all", "Where the driving force acts: on all fluid, or only in a slab across the x axis (the dissertation drives from the inlet, 4.1 item 4)."));
  s.push_back(optional(positive(quantity("body_force.target_mean_velocity", dim::velocity, "m/s", "", "Vessels: scale the driving force so that the mean velocity over the unobstructed cross-section, Q / (pi R0^2) or q / (2 R0), follows this value times f(t)/mean f (start from the lubrication estimate, then integral feedback on the viscous time R0^2/nu)."))));
  s.push_back(quantity("body_force.slab_start", dim::length, "m", "0", "Start of the inlet slab along x."));
  s.push_back(optional(positive(quantity("body_force.slab_thickness", dim::length, "m", "", "Thickness of the inlet slab along x (required with region: inlet_slab)."))));

  s.push_back(simple("obstacles", ValueKind::list, "[]", "Solid bodies inside the domain (with `domain`): discs (2D) or spheres (3D) whose surface is a shell of boundary particles on the fluid lattice, fixed (e.g. one cylinder per periodic cell for flow through an array) or free (a Bullet rigid body moved by the fluid's force and torque). Periodic images are taken: an obstacle may straddle a periodic boundary."));
  s.push_back(vector("obstacles[].center", dim::length, "m", "", "Centre."));
  s.push_back(positive(quantity("obstacles[].radius", dim::length, "m", "", "Radius.")));
  s.push_back(computed(simple("obstacles[].name", ValueKind::text, "", "Name in probes and summaries."), "obstacle_N"));
  s.push_back(choice("obstacles[].motion", {"fixed", "free"}, "fixed", "fixed: a wall that never moves (the force on it is reported); free: a rigid body (Bullet btRigidBody) moved by the fluid's force and torque, in 2D in the plane (docs/coupling.md)."));
  s.push_back(optional(positive(quantity("obstacles[].density", dim::density, "kg/m^3", "", "Density of a free body (required with motion: free). At least 0.1 of the fluid's: lighter bodies make the explicit coupling unstable (added mass, docs/coupling.md)."))));
  s.push_back(vector("obstacles[].velocity", dim::velocity, "m/s", "0", "Initial velocity of a free body."));
  s.push_back(vector("obstacles[].acceleration", dim::acceleration, "m/s^2", "0", "Applied force on a free body per unit of its mass (e.g. the excess weight of a settling sphere, balanced by an opposite body force on the fluid in a periodic box). The driving body_force acts on a free body's volume too, as the pressure gradient it stands for: rho_fluid V f(t)."));
  s.push_back(optional(section("porous_matrix", "A fixed porous matrix (with `domain`): grains (discs in 2D, spheres in 3D) of boundary particles at a target porosity, placed at random (seeded) or on a jittered lattice, with a resolved gap between grains so that the fluid passes (one body, `porous_matrix`).")));
  s.push_back(range(quantity("porous_matrix.porosity", dim::none, "", "0.5", "Target porosity: fluid volume fraction of the matrix region (the grains take the rest)."), 0.05, 0.99));
  s.push_back(computed(positive(quantity("porous_matrix.grain_radius", dim::length, "m", "", "Grain radius (at least 2 particle spacings).")), "from porous_matrix.target_permeability"));
  s.push_back(optional(positive(quantity("porous_matrix.target_permeability", Dimension{{2, 0, 0, 0, 0}}, "m^2", "", "Calibrate the matrix to this Darcy permeability K (instead of grain_radius): the grain diameter is d = sqrt(K / k) with k = permeability_factor, the matrix's K/d^2 at this porosity and layout (K scales with d^2 at fixed porosity and layout: Stokes flow is geometrically similar)."))));
  s.push_back(optional(positive(quantity("porous_matrix.permeability_factor", dim::none, "", "", "k = K/d^2 of this layout at this porosity, as a darcy_permeability run reports it; default Kozeny-Carman eps^3 / (180 (1 - eps)^2), a first guess that a measurement replaces."))));
  s.push_back(computed(positive(quantity("porous_matrix.gap", dim::length, "m", "", "Smallest surface-to-surface gap between grains (at least 2 spacings; a throat of a spacing or two is sealed by the boundary particles' kernel).")), "4 particle spacings"));
  s.push_back(choice("porous_matrix.layout", {"random", "jittered_lattice", "lattice"}, "jittered_lattice", "random: random sequential addition (jams at low porosity with resolved gaps); jittered_lattice: a square/cubic lattice with every grain displaced at random within the gap; lattice: no displacement."));
  s.push_back(simple("porous_matrix.seed", ValueKind::integer, "1", "Random seed of the placement (same seed, same matrix)."));
  s.push_back(optional(section("porous_matrix.region", "Box holding the matrix; default: the whole domain.")));
  s.push_back(vector("porous_matrix.region.min", dim::length, "m", "", "Lower corner."));
  s.push_back(vector("porous_matrix.region.max", dim::length, "m", "", "Upper corner."));
  s.push_back(optional(section("porous_medium", "A porous medium as a continuum (Darcy-Brinkman): inside its region the fluid feels the Darcy drag -(mu/K) v, with the fluid's own viscous term as the Brinkman term. For media whose pores cannot be resolved; K of a resolved matrix comes from the darcy_permeability measurement.")));
  s.push_back(positive(quantity("porous_medium.permeability", Dimension{{2, 0, 0, 0, 0}}, "m^2", "", "Darcy permeability K (skin: 1e-17 m^2, Table 3-1).")));
  s.push_back(optional(range(quantity("porous_medium.porosity", dim::none, "", "", "Porosity of the medium (0.5 for the dermis, Table 3-1). The fluid's velocity here is the superficial (Darcy) one; drug particles riding this flow (drug_particles.flow) move in the pores at it over the porosity. Needed only then."), 0.01, 1.0)));
  s.push_back(optional(section("porous_medium.region", "Box of the medium; default: all fluid.")));
  s.push_back(vector("porous_medium.region.min", dim::length, "m", "", "Lower corner."));
  s.push_back(vector("porous_medium.region.max", dim::length, "m", "", "Upper corner."));
  s.push_back(simple("walls", ValueKind::list, "[]", "Walls of dynamic boundary particles on faces of the domain."));
  s.push_back(choice("walls[].side", sides, "", "The domain face the wall covers."));
  s.push_back(vector("walls[].velocity", dim::velocity, "m/s", "0", "Velocity of the wall surface sliding along itself (tangential). Along a periodic axis the particles translate with it (an endless plate); otherwise the surface slides in place (a lid)."));
  s.push_back(computed(simple("walls[].name", ValueKind::text, "", "Name in probes and summaries."), "the side"));

  s.push_back(optional(section("open_boundaries", "An open flow axis of a `domain` box (docs/open_boundaries.md): an inlet buffer zone outside its lower side where a velocity profile enters, an outlet buffer zone outside its upper side held at a pressure (Tafuni et al. 2018). Particles are created at the inlet and removed past the outlet; the axis is neither periodic nor walled, and the walls across it extend over the buffers. Dynamic walls and the symplectic integrator.")));
  s.push_back(choice("open_boundaries.axis", {"x", "y", "z"}, "x", "The flow axis: inlet at its lower side, outlet at its upper side (or the other way round: open_boundaries.inlet.side)."));
  s.push_back(optional(section("open_boundaries.inlet", "The inlet: the velocity that enters (required with open_boundaries).")));
  s.push_back(choice("open_boundaries.inlet.side", {"min", "max"}, "min", "Which side of the open axis the fluid enters through: min (the flow toward +axis) or max (toward -axis, e.g. an injection from a surface at y_max; boxes only, a vessel's inlet is at x = 0). The outlet is the other side."));
  s.push_back(choice("open_boundaries.inlet.profile", {"parabolic", "womersley", "uniform"}, "parabolic", "Velocity across the inlet: parabolic (developed laminar flow of the mean speed: 3/2 U (1 - s^2) in a channel, 2 U (1 - s^2) in a tube; a box needs walls on both sides of exactly one cross axis), womersley (the parabola for mean_speed and Womersley's developed profile at alpha = R sqrt(omega/nu) for the oscillating part, the same cross-sections), or uniform."));
  s.push_back(non_negative(quantity("open_boundaries.inlet.mean_speed", dim::velocity, "m/s", "0", "Mean speed U through the inlet (the flow rate over the cross-section); the inflow is U(t) = mean_speed + amplitude sin(2 pi t / period + phase).")));
  s.push_back(optional(non_negative(quantity("open_boundaries.inlet.flow_rate", Dimension{{3, 0, -1, 0, 0}}, "m^3/s", "", "3D: the mean flow rate Q instead of mean_speed (which becomes Q over the inlet's area: pi R0^2 of a vessel, the box's cross-section); amplitude stays a speed."))));
  s.push_back(optional(non_negative(quantity("open_boundaries.inlet.flow_rate_per_depth", Dimension{{2, 0, -1, 0, 0}}, "m^2/s", "", "2D: the mean flow rate per unit depth instead of mean_speed (which becomes it over the inlet's width: 2 R0 of a vessel, the box's extent across the axis); amplitude stays a speed."))));
  s.push_back(optional(simple("open_boundaries.inlet.waveform", ValueKind::text, "", "CSV file (relative to the case) of time (s) and mean speed (m/s) over one period (e.g. the heartbeat), repeated with `period`; replaces mean_speed and amplitude. Taken as its mean and first 24 harmonics (each with its own Womersley profile under profile: womersley).")));
  s.push_back(quantity("open_boundaries.inlet.amplitude", dim::velocity, "m/s", "0", "Oscillating part of the mean speed; where it exceeds mean_speed the flow reverses for part of the period (both buffers take backflow)."));
  s.push_back(positive(quantity("open_boundaries.inlet.period", dim::time, "s", "0.8 s", "Period of the oscillating part (one heartbeat).")));
  s.push_back(quantity("open_boundaries.inlet.phase", dim::none, "rad", "0", "Phase of the oscillating part (rad, or deg with unit)."));
  s.push_back(range(quantity("open_boundaries.inlet.time_compression", dim::none, "", "1", "Run the inflow's pulse K times faster: the simulated period is period / K (time.end and output intervals are simulated time; probes add the physical time K t). For quasi-steady flow only: `hemosph check` prints the largest K for 1 % and 5 % error."), 1.0, 1e6));
  s.push_back(positive(quantity("open_boundaries.inlet.max_compressed_womersley", dim::none, "", "0.5", "Bound on the compressed Womersley number R sqrt(K omega / nu) of the inflow (R: vessel radius or half the gap); a larger one is refused.")));
  s.push_back(optional(section("open_boundaries.outlet", "The outlet: the pressure it is held at.")));
  s.push_back(quantity("open_boundaries.outlet.pressure", dim::pressure, "Pa", "0", "Pressure held in the outlet buffer, relative to fluid.background_pressure (the pressure field there reads background + this)."));
  s.push_back(simple("open_boundaries.outlet.non_reflecting", ValueKind::boolean, "false", "Let acoustic waves leave through the outlet: the pressure held there follows the partially non-reflecting condition of Poinsot & Lele (1992), relaxing to `pressure` at the rate K = 0.25 c0 / L, instead of being held at it (which reflects a pressure pulse almost fully: docs/open_boundaries.md). Refused with a reversing inflow (backflow through it made its level run away)."));

  s.push_back(section("methods", "Numerical methods, by name."));
  s.push_back(computed(choice("methods.viscosity", names_of(kViscosityModels), "", "Viscosity model. " + meanings_of(kViscosityModels) + "."), "morris_1997; monaghan_2005 with free obstacles"));
  s.push_back(non_negative(quantity("methods.artificial_alpha", dim::none, "", "0.01", "alpha of the artificial viscosity (Eq. 3-9).")));
  s.push_back(choice("methods.density", names_of(kDensityModels), "continuity", "Density evolution. " + meanings_of(kDensityModels) + "."));
  s.push_back(choice("methods.density_diffusion", names_of(kDensityDiffusions), "fourtakas_2019", "Density diffusion term (none under methods.integrator: isph). " + meanings_of(kDensityDiffusions) + "."));
  s.push_back(range(quantity("methods.delta", dim::none, "", "0.1", "Density diffusion coefficient delta."), 0.0, 1.0));
  s.push_back(range(quantity("methods.xsph", dim::none, "", "0", "XSPH coefficient epsilon (Eq. 3-8)."), 0.0, 1.0));
  s.push_back(choice("methods.integrator", names_of(kIntegrators), "symplectic", "Time integrator. " + meanings_of(kIntegrators) + "."));
  s.push_back(choice("methods.shifting", {"none", "lind_2012"}, "none", "Particle shifting (Fickian form of Lind et al. 2012, Eq. 4-9..4-14)."));
  s.push_back(range(quantity("methods.shifting_coefficient", dim::none, "", "2", "A of Eq. 4-14 (1..6 proposed)."), 0.0, 10.0));
  s.push_back(simple("methods.shifting_free_surface", ValueKind::boolean, "true", "Free-surface correction of the shift, Eq. 4-15..4-17."));
  s.push_back(choice("methods.wall_model", names_of(fluid::kWallModels), "dynamic", "How walls act on the fluid (docs/wall_models.md compares them). " + meanings_of(fluid::kWallModels) + "."));
  s.push_back(computed(positive(quantity("methods.lj_strength", dim::velocity_squared, "m^2/s^2", "", "D of the Lennard-Jones walls (Eq. 4-18), a squared speed.")), "c0^2/40 (= 5 g H at the sound speed of Eq. 3-19, Monaghan 1994)"));
  s.push_back(positive(quantity("methods.repulsive_coefficient", dim::none, "", "0.02", "beta = coefficient c0^2 / y of Monaghan's repulsive walls (Eq. 4-19..4-21).")));
  s.push_back(computed(positive(quantity("methods.lj_range", dim::length, "m", "", "r0 of the Lennard-Jones walls (Eq. 4-18; Eq. 3-7 for the porous matrix's points): the force acts on fluid closer than r0 to a first-layer wall particle. At most the kernel support.")), "particles.spacing"));
  s.push_back(range(quantity("methods.lj_p1", dim::none, "", "12", "Repulsive exponent p1 of Eq. 4-18."), 2.0, 24.0));
  s.push_back(range(quantity("methods.lj_p2", dim::none, "", "4", "Attractive exponent p2 of Eq. 4-18 (Eq. 3-7 uses 6)."), 1.0, 12.0));
  s.push_back(range(quantity("methods.neighbour_skin", dim::none, "", "0.1", "Skin of the neighbour lists as a fraction of the kernel support: the lists hold the particles within (1 + skin) of the support and are rebuilt once a particle has moved half the skin (at most what the shortest periodic length leaves). 0 rebuilds them at every evaluation. A performance setting: results change only by round-off."), 0.0, 1.0));
  s.push_back(choice("methods.pairs", {"auto", "once", "both"}, "auto", "How the pair loop visits pairs: once evaluates each pair for both particles over half neighbour lists, with sums that stay independent of the thread count (slabs across z, each slab one thread, its shares to the next slab kept apart until all are done; docs/performance.md); both has each particle gather over all its neighbours; auto takes once where the terms allow it, the plain term set (dynamic walls, artificial or Morris viscosity, no XSPH, solute or compartments) without a coupling ledger (cells), an implicit viscosity or incompressible SPH, and where it was measured faster: 3D, with at least 8 slabs across the cell list's slowest axis (z); elsewhere it keeps both. once is refused where the terms do not allow it. A performance setting: the two differ by round-off only."));
  s.push_back(choice("methods.pair_loop", {"auto", "scalar", "avx2", "avx512"}, "auto", "The pair loop's instruction set: auto runs the widest vector loop this CPU has (AVX-512, else AVX2) for the plain term set (dynamic walls, artificial or Morris viscosity; no XSPH, solute or cytoplasm compartments) and the scalar loop otherwise; scalar is the reference loop, with the same results on every CPU; avx2 or avx512 ask for one and are refused where the CPU lacks it. A performance setting: the loops' results differ by round-off only (docs/performance.md)."));
  s.push_back(range(simple("methods.verlet_reset_steps", ValueKind::integer, "40", "Steps between the Euler steps of Verlet."), 1, 100000));
  s.push_back(range(quantity("methods.noslip_beta_max", dim::none, "", "10", "Cap of the no-slip factor beta = 1 + d_wall/d_fluid (Morris et al. 1997; their 1.5 clips the first wall layer and lets the fluid slip)."), 1.0, 100.0));
  s.push_back(range(quantity("methods.viscosity_eta2", dim::none, "", "0.001", "eta^2/h^2, the guard against r -> 0 in the laminar viscosity (Eq. 3-11 uses 0.01, which biases the viscosity low by 0.6-3.7 %)."), 0.0, 0.1));
  s.push_back(simple("methods.implicit_viscosity", ValueKind::boolean, "false", "Take the laminar viscosity backward-Euler (Morris operator solved by CG, or BiCGSTAB with adami_2012 walls): no viscous step limit. Needs a laminar viscosity and the symplectic integrator."));
  s.push_back(range(quantity("methods.implicit_tolerance", dim::none, "", "1e-8", "Relative residual at which the implicit viscosity solve stops."), 1e-14, 1e-2));
  s.push_back(range(simple("methods.implicit_max_iterations", ValueKind::integer, "2000", "Krylov iterations allowed per solve; more stops the run with an error."), 1, 1000000));
  s.push_back(range(quantity("methods.pressure_density_relaxation", dim::none, "", "0", "methods.integrator: isph: gamma of the density-invariance part of the pressure equation's source: the projected velocity's divergence is asked to be gamma (rho_sum / rho0 - 1) / dt, so that particles that clump (rho_sum > rho0) spread again over about dt / gamma steps (Asai et al. 2012, J. Appl. Math. 139583, relaxation of the density term). 0: divergence-free only."), 0.0, 1.0));
  s.push_back(range(quantity("methods.pressure_tolerance", dim::none, "", "1e-4", "methods.integrator: isph: relative residual at which the pressure Poisson solve (BiCGSTAB) stops."), 1e-14, 1e-2));
  s.push_back(range(simple("methods.pressure_max_iterations", ValueKind::integer, "2000", "methods.integrator: isph: BiCGSTAB iterations allowed per pressure solve; more stops the run with an error."), 1, 1000000));
  s.push_back(simple("methods.boundary_density_floor", ValueKind::boolean, "true", "Keep wall-particle density >= rho0 (no suction into walls). With open_boundaries the floor lies lower by twice the flow's pressure scale over c0^2 (the pressure near an inlet falls below the rest pressure in backflow, and walls floored at rho0 stopped the fluid from following)."));

  s.push_back(section("time", "Time span and step control."));
  s.push_back(positive(quantity("time.end", dim::time, "s", "", "Simulated end time.")));
  s.push_back(range(quantity("time.cfl_acoustic", dim::none, "", "0.4", "lambda_1 of Eq. 4-4."), 1e-4, 1.0));
  s.push_back(range(quantity("time.cfl_force", dim::none, "", "0.25", "lambda_2 of Eq. 4-4."), 1e-4, 1.0));
  s.push_back(range(quantity("time.cfl_advection", dim::none, "", "0.25", "methods.integrator: isph: dt <= cfl_advection h / |v|max (there is no acoustic limit)."), 1e-4, 1.0));
  s.push_back(range(quantity("time.cfl_viscous", dim::none, "", "0.125", "Factor of the viscous limit dt <= c h^2/nu."), 1e-4, 1.0));
  s.push_back(computed(positive(quantity("time.max_step", dim::time, "s", "", "Upper bound on the time step.")), "none: the stability limits alone"));
  s.push_back(non_negative(simple("time.max_steps", ValueKind::integer, "0", "Stop after this many steps (0: no limit).")));

  s.push_back(section("output", "What is written and how often."));
  s.push_back(computed(positive(quantity("output.interval", dim::time, "s", "", "Snapshot interval.")), "time.end / 20"));
  s.push_back(computed(positive(quantity("output.probe_interval", dim::time, "s", "", "Probe (CSV) interval.")), "output.interval / 10"));
  s.push_back(simple("output.snapshots", ValueKind::boolean, "true", "Write HDF5/XDMF snapshots."));
  s.push_back(non_negative(simple("output.checkpoint_steps", ValueKind::integer, "0", "Write checkpoint.h5 every this many steps (0: by wall time only). One is always written at the end and on SIGINT/SIGTERM.")));
  s.push_back(non_negative(quantity("output.checkpoint_wall_time", dim::time, "s", "30 min", "Write checkpoint.h5 every this much wall-clock time (0: off).")));
  s.push_back(computed(range(simple("output.axial_bins", ValueKind::integer, "", "Axial bins of the vessel probes (vessel.csv, wall_profile.csv)."), 1, 10000), "vessel.length / (2 dp), at least 4"));
  s.push_back(section("checks", "Blow-up detection: conditions that stop a run with a message."));
  s.push_back(range(quantity("checks.density_band", dim::none, "", "0.2", "Stop if any density leaves rho0 (1 +- band)."), 1e-4, 10.0));
  s.push_back(range(quantity("checks.growth_factor", dim::none, "", "1.3", "Stop if the fastest fluid particle speeds up by more than this factor (and faster than a start from rest, ((n)/(n-1))^3 at step n) in each of checks.growth_steps consecutive steps, or 100x within 10 steps: the geometric growth of a numerical instability, caught before it reaches NaN. A physical flow changes by a small fraction per step."), 1.01, 100.0));
  s.push_back(range(simple("checks.growth_steps", ValueKind::integer, "6", "Consecutive steps of growth that stop the run."), 2, 1000));
  s.push_back(range(quantity("checks.dt_floor", dim::none, "", "1e-4", "Stop if the stability limit of the step falls below this fraction of its value at the start (an instability feeding on itself)."), 0.0, 1.0));

  // Red blood cells (bodies/cells; docs/cells.md): the membrane model, and the cell-only
  // optical-tweezers experiment.
  constexpr Dimension kStiffness{{0, 1, -2, 0, 0}}, kEnergy{{2, 1, -2, 0, 0}}, kSurfaceViscosity{{0, 1, -1, 0, 0}},
      kRate{{0, 0, -1, 0, 0}};
  s.push_back(optional(section("cell", "A red blood cell: Evans-Fung resting shape as a Bullet soft body with the membrane model of Fedosov et al. (2010). All moduli physical.")));
  s.push_back(range(simple("cell.vertices", ValueKind::integer, "500", "Membrane mesh resolution: the geodesic mesh with the nearest vertex count is used (252, 492, 1002, 1962, ...)."), 42, 20000));
  s.push_back(range(quantity("cell.shear_modulus", kStiffness, "N/m", "5.5 uN/m", "In-plane shear modulus mu0 of the spectrin network (measured 5-10 uN/m); sets the WLC-POW spring constants."), 1e-7, 1e-3));
  s.push_back(range(quantity("cell.max_extension", dim::none, "", "2.2", "Maximum extension lmax / l0 of the worm-like-chain springs (strain hardening sets in as l -> lmax)."), 1.05, 10.0));
  s.push_back(range(quantity("cell.power_exponent", dim::none, "", "2", "Exponent m of the POW repulsion that makes each spring force-free at its rest length."), 1.01, 6.0));
  s.push_back(range(quantity("cell.bending_modulus", kEnergy, "J", "2e-19 J", "Helfrich bending modulus kappa (dihedral bending, kb = 2 kappa / sqrt(3))."), 0.0, 1e-16));
  s.push_back(range(quantity("cell.area_modulus_global", kStiffness, "N/m", "5 mN/m", "Global area-conservation modulus ka (penalty on the total area)."), 0.0, 10.0));
  s.push_back(range(quantity("cell.area_modulus_local", kStiffness, "N/m", "0.1 mN/m", "Local area-conservation modulus kd (penalty per triangle)."), 0.0, 10.0));
  s.push_back(range(quantity("cell.volume_modulus", dim::pressure, "Pa", "5 kPa", "Volume-conservation modulus kv (a pressure per relative volume change)."), 0.0, 1e8));
  s.push_back(range(quantity("cell.membrane_viscosity", kSurfaceViscosity, "N*s/m", "0 N*s/m", "Membrane (surface) viscosity eta_m, edge dashpots gamma = 4 eta_m / sqrt(3); measured about 0.5-1.5e-6 N s/m. 0 = off."), 0.0, 1e-3));
  s.push_back(range(quantity("cell.modulus_scale", dim::none, "", "1", "Capillary-number similarity k: every elastic modulus (shear, bending, area, volume) times k. In Stokes flow a cell's motion depends on the capillary number mu gamma a / mu_s and the strain gamma t: with the flow's rates times k as well (e.g. the shear rate), the run reproduces the cell at 1/k of those rates, k times faster (membrane viscosity and fluid viscosity unchanged). For the low-shear regime, whose physical periods are seconds; keep the Reynolds number small."), 1e-3, 1e6));
  s.push_back(positive(quantity("cell.mass", dim::mass, "kg", "100 pg", "Mass of the cell with the cytoplasm it carries, shared over the nodes by area.")));
  s.push_back(choice("cell.interior", {"empty", "cytoplasm", "fluid"}, "empty", "Cells in a fluid: `empty` leaves the interior without particles (the node masses carry the cytoplasm, volume conservation holds the shape; viscosity ratio 0); `cytoplasm` fills it with fluid particles of cell.cytoplasm_viscosity that interact with the membrane but not with the plasma outside (the inner flow's dissipation: tank-treading, the tumbling transition); `fluid` fills it with the suspending fluid itself (viscosity ratio 1), as the immersed-boundary coupling needs (cells.coupling: immersed_boundary). docs/coupling.md says which scenes need which."));
  s.push_back(positive(quantity("cell.cytoplasm_viscosity", dim::dynamic_viscosity, "Pa*s", "6 mPa*s", "Dynamic viscosity of the cytoplasm (cell.interior: cytoplasm); haemoglobin solution at 37 C, about 5 times plasma (Cokelet & Meiselman 1968).")));
  s.push_back(computed(positive(quantity("cell.time_step", dim::time, "s", "", "Membrane time step.")), "half the explicit stability limit of the membrane at rest"));

  s.push_back(optional(section("cells", "Red blood cells in the fluid (3D): each a Bullet soft body with the `cell` membrane model, two-way coupled to the fluid by the coupling layer (membrane vertices as moving boundary particles, the fluid's force on each vertex as its load; docs/coupling.md). Placed by hand (cells.at) or at a haematocrit in a vessel's lumen.")));
  s.push_back(simple("cells.at", ValueKind::list, "[]", "Cells placed by hand: centre and the direction of the resting disc's symmetry axis."));
  s.push_back(vector("cells.at[].center", dim::length, "m", "", "Centre of the cell."));
  s.push_back(optional(vector("cells.at[].axis", dim::none, "", "", "Symmetry axis of the resting disc (default z), normalised.")));
  s.push_back(optional(range(quantity("cells.haematocrit", dim::none, "", "", "Place cells at random (uniform orientations, seeded, no overlap) at this tube haematocrit: their volume over the lumen's, the integral of pi R(x)^2 along the vessel (vessel cases). How: cells.packing."), 1e-6, 0.6)));
  s.push_back(choice("cells.packing", {"growth", "random_addition"}, "growth", "How cells.haematocrit is reached: `growth` places the cells shrunk to 0.4 of their size and grows them back in small steps, pushing overlapping cells apart as rigid bodies after each (FIRE relaxation; cells may straddle a periodic end); where the rigid cells jam (from 0.85 of their size on) their own membrane forces inflate them the rest of the way against the overlap pushes, so that they deform to fit (area and volume within 1 % of rest): 0.45 in 14-40 um tubes. Where they jam earlier the case is refused with the haematocrit reached. `random_addition` adds full-size cells one at a time where they fit inside the segment, and jams near 0.2 in a lumen two cell diameters wide (docs/cells.md)."));
  s.push_back(range(simple("cells.max_count", ValueKind::integer, "20000", "Refuse a cells.haematocrit that needs more cells than this in the lumen (a guard against a mistyped haematocrit or vessel size starting an hours-long packing; the 2 mm vessel at 0.2 needs about 5300)."), 1, 1e6));
  s.push_back(simple("cells.seed", ValueKind::integer, "1", "Seed of the random placement."));
  s.push_back(optional(section("cells.inflow", "Cells through the inlet of a vessel with open_boundaries, instead of cells.at or cells.haematocrit: the vessel starts without cells, cells enter at a discharge haematocrit from a reservoir packed at it (conveyed at the inlet's mean speed) and leave through the outlet; cell_inflow.csv counts them and measures the discharge haematocrit at both ends (app/cells/cell_inflow.hpp, docs/open_boundaries.md).")));
  s.push_back(range(quantity("cells.inflow.discharge_haematocrit", dim::none, "", "", "Discharge haematocrit H_D at the inlet: the cells' share of the volume flux."), 1e-3, 0.45));
  s.push_back(simple("cells.inflow.seed", ValueKind::integer, "1", "Seed of the reservoir's packing and of each pass's turn about the axis."));
  s.push_back(range(simple("cells.inflow.reservoir_cells", ValueKind::integer, "8", "Cells in the reservoir column (its length follows from H_D and the inlet's radius); the column repeats, each pass turned about the axis."), 1, 1000));
  s.push_back(optional(range(simple("cells.inflow.pool", ValueKind::integer, "", "Cells of the pool (in the vessel, leaving it, or parked as spares); default 1.5 times the count H_D V_lumen / V_cell plus 2. A run whose pool is exhausted stops naming this key."), 1, 100000)));
  s.push_back(choice("cells.coupling", {"markers", "immersed_boundary"}, "markers", "How cells and fluid exchange forces: `markers` makes every membrane node a boundary particle of the fluid with the node's mass (explicit, partitioned; any flow with inertia); `immersed_boundary` makes the nodes inertia-free: the membrane's forces are spread onto the fluid filling both sides and the nodes move with the fluid velocity interpolated at them (Peskin 2002), so that the step is bounded by the membrane's stiffness against the viscosity, not by node mass. Creeping flow: needs methods.integrator: isph, implicit viscosity and cell.interior: fluid (docs/isph.md)."));
  s.push_back(computed(positive(quantity("cells.gap", dim::length, "m", "", "Smallest distance at placement between nodes of different cells, and from the wall.")), "one particle spacing"));
  s.push_back(positive(quantity("cells.contact_range", dim::length, "m", "0.3 um", "Range rc of the contact repulsion between nodes of different cells and against the vessel wall, U = k (rc - r)^2 / 2.")));
  s.push_back(positive(quantity("cells.contact_stiffness", kStiffness, "N/m", "0.1 mN/m", "Stiffness k of the contact repulsion.")));
  s.push_back(range(quantity("cells.barrier_range", dim::none, "", "0", "Markers with an empty interior: a one-sided barrier that pushes the fluid off the membranes' triangles (coupling/membrane_barrier.hpp) within this distance of the surface, in particle spacings (0: none; 0.8 holds the fluid off the gaps between the vertices at 0.8 um); the fluid lattice is then cleared inside the membranes and within barrier_range - 0.5 spacings of them, and within half a spacing of a vertex, instead of within 0.75 spacings of a vertex (docs/coupling.md)."), 0.0, 2.0));
  s.push_back(positive(quantity("cells.barrier_strength", dim::none, "", "1", "Strength beta of the barrier: the push is beta c0^2 / r0 (1 - s / r0) at a distance s < r0 from the membrane (c0 the sound speed).")));
  s.push_back(range(quantity("cells.time_step_safety", dim::none, "", "1", "Fraction of the membranes' stable explicit step used for the Bullet sub-steps inside each fluid step (their number is chosen from it every step)."), 1e-3, 1.0));
  s.push_back(optional(section("drug_particles", "Drug particles (with `domain`, `time`, `output`; no fluid sections: a flow comes from drug_particles.flow's own case): clusters of drug molecules that leave a microneedle (or a box) and random-walk through the pore space of a fixed matrix of overlapping grains, or ride a fluid case's flow, the Lagrangian form of advection-diffusion (fluid/brownian_drug.hpp). Without a flow: transport at low Peclet number, where the interstitial flow need not be solved (docs/porous.md). Writes drug_crossing.csv (particles below the depth plane per trial, ensemble mean and standard deviation).")));
  s.push_back(range(simple("drug_particles.count", ValueKind::integer, "1200", "Drug particles per trial (1200 in the dissertation's 2D study, about 8000 in 3D)."), 1, 10000000));
  s.push_back(positive(quantity("drug_particles.diffusivity", dim::kinematic_viscosity, "m^2/s", "1.38e-8 m^2/s", "Diffusivity of the drug in the pore liquid (1.38e-8 m^2/s, dissertation Table 3-1).")));
  s.push_back(optional(section("drug_particles.needle", "The microneedle the drug starts in: a cone (3D) or triangle (2D) with its tip at `tip` and its base `length` above it along +y (2D) or +z (3D); the particles start uniformly inside it and grains are kept out of it (the needle displaced the tissue).")));
  s.push_back(vector("drug_particles.needle.tip", dim::length, "m", "", "Position of the tip."));
  s.push_back(positive(quantity("drug_particles.needle.length", dim::length, "m", "600 um", "Needle length (600 um in the dissertation, 3.2.1).")));
  s.push_back(positive(quantity("drug_particles.needle.base_diameter", dim::length, "m", "400 um", "Diameter (2D: width) of the base.")));
  s.push_back(optional(section("drug_particles.region", "A box the particles start in uniformly (instead of the needle).")));
  s.push_back(vector("drug_particles.region.min", dim::length, "m", "", "Lower corner."));
  s.push_back(vector("drug_particles.region.max", dim::length, "m", "", "Upper corner."));
  s.push_back(quantity("drug_particles.depth_plane", dim::length, "m", "", "Height (y in 2D, z in 3D) of the plane whose crossing is counted, e.g. the dermis-fat interface 2 mm under the skin surface."));
  s.push_back(optional(positive(quantity("drug_particles.dose", Dimension{{0, 0, 0, 1, 0}}, "mol", "", "Drug in the needle (1.072e-9 mol in the study), shared by the particles: turns the count below the plane into a concentration there, and sets the molecules per particle for force_per_particle."))));
  s.push_back(optional(positive(quantity("drug_particles.effective_concentration", kMolar, "mol/m^3", "", "Minimum effective concentration below the plane (0.004267 mol/m^3, Table 3-1): the summary reports when the ensemble mean first reaches it."))));
  s.push_back(optional(positive(quantity("drug_particles.thickness", dim::length, "m", "", "2D only: the out-of-plane thickness that turns the area below the plane into a volume for the concentration; without it, concentrations are per metre of thickness."))));
  s.push_back(quantity("drug_particles.force_per_particle", dim::force, "N", "0 N", "Downward force on each particle (0.0005 N in the 2D study): it drifts a cluster of n molecules at F D / (n k_B T) (Einstein), n = dose N_A / count."));
  s.push_back(positive(quantity("drug_particles.temperature", Dimension{{0, 0, 0, 0, 1}}, "K", "310 K", "Temperature of the Einstein mobility (body temperature).")));
  s.push_back(optional(vector("drug_particles.drift_velocity", dim::velocity, "m/s", "", "Uniform drift of the particles relative to the grains (what a steady force on them gives; the grains block it, so in a matrix its mean is reduced like the diffusivity). Not the interstitial flow, which follows the pores: for a flow use drug_particles.flow.")));
  s.push_back(optional(positive(quantity("drug_particles.cylinder_radius", dim::length, "m", "", "3D: a cylindrical container of this radius about the vertical axis through the domain's centre (the study's 2.5 mm), its wall reflecting like the box's."))));
  s.push_back(optional(simple("drug_particles.flow", ValueKind::text, "", "A fluid case (relative to this file) run first to its end: its velocity, SPH-interpolated onto a grid at half its particle spacing and frozen, carries the drug particles (a steady flow: the same fluid solver moves the drug). Its domain must be this case's `domain`; no listed obstacles; its porous_matrix, if any, is the matrix the drug particles reflect off, and the flow is sampled in its pores only (nodes inside a grain hold zero).")));
  s.push_back(non_negative(quantity("drug_particles.flow_scale", dim::none, "", "1", "The frozen flow of drug_particles.flow times this factor. In creeping flow (Re << 1, the interstitial flow of a tissue) the velocity field is linear in the flow rate: one flow case then serves every injection rate (its check prints Re)."))); 
  s.push_back(optional(range(quantity("drug_particles.tortuosity_factor", dim::none, "", "", "With a flow through a continuum porous_medium: the factor D / D_pore by which the medium's pores slow diffusion (a drug_walk_matrix case measures it; 1.47 for overlapping spheres at porosity 0.5). The particles then diffuse at D over it and drift at the flow's Darcy velocity over the medium's porosity (volume-averaged transport, Bear 1972)."), 1.0, 1000.0)));
  s.push_back(optional(section("drug_particles.matrix", "The fixed porous matrix: overlapping grains (discs/spheres) at independent random centres (the Boolean model; porosity exp(-n v)), the particles reflected at their surfaces.")));
  s.push_back(range(quantity("drug_particles.matrix.porosity", dim::none, "", "0.5", "Target porosity (0.5 for the dermis, Table 3-1); at least 0.35 in 2D and 0.05 in 3D (the pore space must percolate)."), 0.05, 1.0));
  s.push_back(positive(quantity("drug_particles.matrix.grain_radius", dim::length, "m", "", "Grain radius: sets the pore size (and so the ensemble spread), not the effective diffusivity at a given porosity.")));
  s.push_back(simple("drug_particles.matrix.seed", ValueKind::integer, "1", "Seed of trial 1's matrix; trial k uses seed + k - 1."));
  s.push_back(range(simple("drug_particles.trials", ValueKind::integer, "1", "Trials (ensemble members), each with its own matrix and walk: the crossing curve's mean and standard deviation."), 1, 1000));
  s.push_back(simple("drug_particles.seed", ValueKind::integer, "1", "Seed of the walk and the start positions (trial k: seed + k - 1)."));
  s.push_back(computed(positive(quantity("drug_particles.step_length", dim::length, "m", "", "RMS step per axis, sqrt(2 D dt) (or the drift per step, if larger): the time step follows from it.")), "0.1 grain radius; without grains 1/100 of the domain's smallest side"));

  s.push_back(optional(section("stretch", "Optical-tweezers stretching of one cell (Mills et al. 2004): no fluid. Equal and opposite forces on the nodes of a contact patch at each end of the rim, quasi-static equilibrium at each force level (dynamic relaxation).")));
  s.push_back(simple("stretch.forces", ValueKind::text, "", "CSV file (relative to the case) whose first column `force_pN` lists the force levels (force on each bead), e.g. the measured data set."));
  s.push_back(positive(quantity("stretch.contact_diameter", dim::length, "m", "2 um", "Diameter of the bead contact patch: nodes within half of it from the rim's end point carry the force.")));
  s.push_back(positive(quantity("stretch.drag_rate", kRate, "s^-1", "2e5 s^-1", "Dynamic-relaxation drag c (force -c m v on every node): a numerical device; the equilibria do not depend on it.")));
  s.push_back(positive(quantity("stretch.tolerance", dim::length, "m", "0.1 nm", "Equilibrium reached when both diameters change by less than this over 50 us of relaxation.")));
  s.push_back(positive(quantity("stretch.max_relaxation", dim::time, "s", "50 ms", "Relaxation time allowed per force level; a level that has not settled by then is reported unconverged.")));
  s.push_back(simple("stretch.release", ValueKind::boolean, "false", "After the last level: remove the load and follow the shape recovery (needs cell.membrane_viscosity > 0); reports the recovery time constant."));
  s.push_back(positive(quantity("stretch.release_time", dim::time, "s", "0.6 s", "How long the recovery is followed.")));

  s.push_back(optional(section("validation", "Makes the case a validation case: metrics against a reference, pass/fail.")));
  s.push_back(choice("validation.type", validation_type_names(), "", "Which check (docs/validation.md); each experiment runs its own types."));
  s.push_back(optional(simple("validation.reference", ValueKind::text, "", "Reference data file (relative to the case file).")));
  s.push_back(optional(simple("validation.reference_b", ValueKind::text, "", "Second reference data file (rbc_stretch: the other digitisation of the same experiment; the pass band is the union of both data sets' error bars).")));
  s.push_back(positive(quantity("validation.tolerance", dim::none, "", "0.01", "Pass when the relative error is below this.")));
  s.push_back(optional(positive(quantity("validation.permeability", Dimension{{2, 0, 0, 0, 0}}, "m^2", "", "darcy_injection, or brinkman_channel with a resolved matrix (obstacles) in the channel: the matrix's Darcy permeability as measured in a periodic cell of it (cylinder_array / darcy_permeability), the K that Darcy's law (darcy_injection) or the Brinkman profile is compared with."))));
  s.push_back(optional(positive(quantity("validation.darcy_tolerance", dim::none, "", "", "brinkman_channel with a resolved matrix: tolerance of the row comparing the core cells with Darcy's law at validation.permeability; default: tolerance."))));
  s.push_back(optional(positive(quantity("validation.force_tolerance", dim::none, "", "", "Tolerance of force-balance rows (hydrostatic: wall force vs fluid weight); default: tolerance."))));
  s.push_back(optional(positive(quantity("validation.noise_tolerance", dim::none, "", "", "Tolerance of wall-pressure noise rows; default: tolerance (hydrostatic), 0.01 of the wall shear stress scale (start-up and Womersley flows)."))));
  s.push_back(optional(positive(quantity("validation.pressure_tolerance", dim::none, "", "", "open_channel_poiseuille: tolerance of the pressure-gradient row (relative) and of the outlet-pressure row (relative to the pressure drop over the channel or pipe); default: 0.05. darcy_injection: tolerance of the outlet-pressure row (relative to the injection pressure); default: 0.01."))));
  s.push_back(optional(positive(quantity("validation.phase_tolerance", dim::none, "rad", "", "Tolerance of phase rows (Womersley), an angle: e.g. 2 deg; default 2 deg."))));
  s.push_back(optional(choice("validation.regime", {"tumbling", "tank-treading"}, "", "rbc_shear: the regime the cell must show (without it the regime is reported only).")));
  s.push_back(optional(positive(quantity("validation.transient_tolerance", dim::none, "", "", "Tolerance of the start-up (unsteady) rows."))));
  s.push_back(optional(simple("validation.baseline", ValueKind::text, "", "Another validation case (relative to this file), run at this case's particle spacing, whose rows this case must match within baseline_ratio: e.g. an implicit-viscosity run against the explicit one at the same resolution.")));
  s.push_back(range(quantity("validation.baseline_ratio", dim::none, "", "1.5", "Largest allowed ratio of this case's error to the baseline's, row by row (an error below a tenth of the row's tolerance always passes)."), 1.0, 100.0));
  s.push_back(simple("validation.full_only", ValueKind::boolean, "false", "Run only with `hemosph validate --full` (a case with no short variant)."));
  s.push_back(optional(simple("validation.quick", ValueKind::overrides, "", "Overrides (key.path: value) of the fast variant used by the test suite and plain `hemosph validate`.")));
  return s;
}
// clang-format on

}  // namespace

const std::vector<KeySpec>& case_schema() {
  static const std::vector<KeySpec> schema = build_schema();
  return schema;
}

std::string normalise_path(const std::string& path) {
  static const std::regex index(R"(\[[0-9]+\])");
  return std::regex_replace(path, index, "[]");
}

const KeySpec* find_key_spec(const std::string& path) {
  const std::string p = normalise_path(path);
  for (const auto& k : case_schema())
    if (k.path == p) return &k;
  return nullptr;
}

namespace {

// A key's type, default and meaning as the reference shows them.
struct Entry {
  std::string type, default_text, meaning;
};

Entry entry_of(const KeySpec& k) {
  Entry e;
  switch (k.kind) {
    case ValueKind::section: e.type = "section"; break;
    case ValueKind::list: e.type = "list of sections"; break;
    case ValueKind::quantity: e.type = "quantity"; break;
    case ValueKind::vector: e.type = "vector"; break;
    case ValueKind::integer: e.type = "integer"; break;
    case ValueKind::boolean: e.type = "boolean"; break;
    case ValueKind::choice: e.type = "one of"; break;
    case ValueKind::text: e.type = "text"; break;
    case ValueKind::axes: e.type = "axes"; break;
    case ValueKind::overrides: e.type = "map key.path: value"; break;
    case ValueKind::constants: e.type = "map name: quantity"; break;
    case ValueKind::expression: e.type = "expression"; break;
    case ValueKind::expression_vector: e.type = "vector of expressions"; break;
  }
  if (k.kind == ValueKind::choice) {
    e.type += ":";
    for (const auto& c : k.choices) e.type += " `" + c + "`";
  }
  e.default_text = !k.default_value.empty()       ? "`" + k.default_value + "`"
                   : !k.computed_default.empty()  ? k.computed_default
                   : k.kind == ValueKind::section ? ""
                   : k.optional                   ? "(absent)"
                                                  : "**required**";
  e.meaning = k.meaning;
  if (k.lower || k.upper) {
    e.meaning += " Range: ";
    if (k.lower) e.meaning += (k.lower_inclusive ? ">= " : "> ") + fmt::format("{:g}", *k.lower);
    if (k.lower && k.upper) e.meaning += ", ";
    if (k.upper) e.meaning += (k.upper_inclusive ? "<= " : "< ") + fmt::format("{:g}", *k.upper);
    e.meaning += k.unit.empty() ? "." : " (SI).";
  }
  return e;
}

}  // namespace

std::optional<std::string> schema_entry(const std::string& path) {
  const KeySpec* k = find_key_spec(path);
  if (!k) return std::nullopt;
  const Entry e = entry_of(*k);
  std::string out = k->path + "\n  type:    " + e.type + "\n";
  if (!k->unit.empty()) out += "  unit:    " + k->unit + "\n";
  if (!e.default_text.empty()) out += "  default: " + e.default_text + "\n";
  out += "  meaning: " + e.meaning + "\n";
  std::string children;
  const std::string prefix = k->path + (k->kind == ValueKind::list ? "[]." : ".");
  for (const auto& c : case_schema())
    if (c.path.rfind(prefix, 0) == 0 && c.path.find('.', prefix.size()) == std::string::npos)
      children += (children.empty() ? "" : ", ") + c.path.substr(prefix.size());
  if (!children.empty()) out += "  keys:    " + children + "\n";
  return out;
}

std::string schema_markdown() {
  std::ostringstream o;
  o << "# Case file reference\n\n"
       "Generated by `hemosph schema` from the schema the reader enforces (do not edit by hand: "
       "`build/hemosph schema > docs/cases.md`).\n\n"
       "A case is a YAML file. Quantities carry units (`dp: 0.5 um`, `1.0e-6 m^2/s`, `1.2 mPa*s`, "
       "`2.0e-4 m/s^2`, `120 mmHg`, `30 deg`); a number without a unit is refused for a dimensional key (only `0` may "
       "stay bare). Vectors have one entry per axis "
       "(`[2.0e-4 m/s^2, 0]`). Unknown keys, wrong types, missing required keys, values out of range and "
       "units of the wrong dimension are errors that name the file, line, column and key.\n\n"
       "| key | type | unit | default | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& k : case_schema()) {
    const Entry e = entry_of(k);
    o << "| `" << k.path << "` | " << e.type << " | " << (k.unit.empty() ? "" : "`" + k.unit + "`") << " | "
      << e.default_text << " | " << e.meaning << " |\n";
  }
  o << "\n## Validation types\n\n"
       "Each kind of case runs its own types (a flow case, a `stretch` experiment, a `drug_particles` walk); "
       "a type of another kind is refused before the run.\n\n"
       "| `validation.type` | case kind | compares |\n| --- | --- | --- |\n";
  for (const auto& t : validation_types()) o << "| `" << t.name << "` | " << t.experiment << " | " << t.what << " |\n";
  return o.str();
}

}  // namespace hemosph::app
