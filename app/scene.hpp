// SPDX-License-Identifier: MIT
// A case turned into things that run: the fluid solver with its particles, the walls as bodies in
// the coupling layer, the run settings, and the scales `hemosph check` reports. Every cross-key rule
// (contradictions, impossible geometry, missing viscosity) is checked here with a located error.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/case/case_record.hpp"
#include "app/case/reader.hpp"
#include "app/geometry.hpp"
#include "coupling/coupling_layer.hpp"
#include "fluid/solver.hpp"

namespace hemosph::coupling {
class CellMarkers;
}

namespace hemosph::app {

struct RunSettings {
  std::string name;
  double end_time = 0.0;
  double output_interval = 0.0;
  double probe_interval = 0.0;
  bool snapshots = true;
  long checkpoint_steps = 0;  // 0: by wall time only
  double checkpoint_wall_seconds = 1800.0;
  long max_steps = 0;
  double density_band = 0.2;
  double dt_floor = 1e-4;      // of the first step's limit
  double growth_factor = 1.3;  // per-step growth of the top speed that, sustained, stops the run
  int growth_steps = 6;
  int axial_bins = 4;  // vessel probes
  // Flow-rate target (vessels): flow rate at the mean forcing, and the controller's time constant.
  std::optional<double> target_flow_rate;
  double target_time_constant = 0.0;
  std::optional<double> reference_pressure;  // vessel outlet level
  // Time compression of the pulse (body_force.time_compression): the forcing runs with period
  // physical_period / K; physical time = K t.
  double time_compression = 1.0;
  double physical_period = 0.0;
};

// Scales of the flow, estimated before running (Reynolds, Mach and the automatic sound speed).
struct FlowScales {
  double velocity = 0.0;        // U
  std::string velocity_source;  // how U was estimated
  double length = 0.0;          // L of the Reynolds number (gap between walls, or the fluid depth)
  double depth = 0.0;           // H of sqrt(2 g H)
  double kinematic_viscosity = 0.0;
};

struct ValidationSpec {
  std::string type;
  std::string reference;  // resolved path, may be empty
  double tolerance = 0.01;
  std::optional<double> transient_tolerance;
  std::optional<double> force_tolerance;
  std::optional<double> phase_tolerance;  // degrees
  std::optional<double> noise_tolerance;
  std::optional<double> pressure_tolerance;  // open_channel_poiseuille: the pressure gradient and outlet pressure rows
  std::string regime;                        // rbc_shear: the expected regime, empty = report only
  std::optional<double> permeability;        // brinkman_channel with a resolved matrix: its measured K
  std::optional<double> darcy_tolerance;     // ... and the tolerance of its core-against-Darcy row
  std::shared_ptr<const CaseReader> reader;  // the case as read, for a validation's reference run
};

template <int D>
class Monitor;  // app/validation/monitor.hpp

// What the walls make and how many particles went where: the part channel, pipe and vessel
// consumers (probes, monitors, check) ask for.
template <int D>
struct Layout {
  Conduit conduit = Conduit::none;              // a channel, a pipe, or neither
  double gap = 0.0;                             // channel width or pipe diameter
  std::optional<bodies::VesselProfile> vessel;  // for vessel cases
  int wall_layers = 0;
  std::size_t fluid_count = 0, boundary_count = 0;
};

// The obstacles (`obstacles`) and the porous matrix (`porous_matrix`), as the coupling layer holds them.
struct Obstacles {
  struct Listed {
    int body = -1;        // coupling body index
    double radius = 0.0;  // m
    bool free = false;    // a Bullet rigid body (motion: free)
  };
  std::vector<Listed> listed;                 // in the order of `obstacles`
  std::vector<int> bodies;                    // coupling body index of every obstacle wall, matrix grains included
  double solid_volume = 0.0;                  // of the obstacles and grains (area in 2D)
  double grain_radius = 0.0;                  // of the porous matrix, 0 without one
  std::optional<double> target_permeability;  // porous_matrix.target_permeability (calibration)
};

struct CellInflowPlan;  // app/cells/cell_inflow.hpp

// The red blood cells of a 3D case (`cells`).
struct CellsPart {
  int body = -1;                                   // coupling body index
  const coupling::CellMarkers* markers = nullptr;  // owned by the coupling layer
  std::vector<double> start_x;                     // each cell's centroid x at placement (m)
  double shear_modulus = 0.0;                      // of the membranes as run (N/m, with cell.modulus_scale)
  double modulus_scale = 1.0;
  std::shared_ptr<const CellInflowPlan> inflow;  // cells.inflow (app/cells/cell_inflow.hpp)
};

// The solute's start (`solute`): where it was put, and the needle's drug particles.
struct SoluteStart {
  bool box = false;
  std::vector<double> lo, hi;          // the region of solute.initial (all fluid if !box)
  double inside = 0.0, outside = 0.0;  // mol/m^3
  std::vector<char> drug;              // by particle id: started in the needle
  std::size_t drug_count = 0;
  std::optional<double> depth_plane, dose, effective;  // m, mol, mol/m^3
};

// A case turned into its parts. Each part is written by one section reader (app/scene/) and read
// by the consumers that need it.
template <int D>
struct Scene {
  RunSettings run;
  FlowScales scales;
  std::optional<ValidationSpec> validation;
  std::shared_ptr<Monitor<D>> monitor;  // the validation block's measurements (nullptr without one)
  std::unique_ptr<fluid::Solver<D>> solver;
  coupling::CouplingLayer<D> coupling;
  std::vector<std::string> notes;  // defaults the scene computed, printed by run and check
  Layout<D> layout;
  Obstacles obstacles;
  std::vector<std::pair<fluid::Vec<D>, double>> fixed_discs;  // every fixed obstacle and matrix grain: centre, radius
  std::optional<CellsPart> cells;
  std::optional<SoluteStart> solute;
  double inertia_scale = 1.0;  // fluid.inertia_scale
  CaseRecord record;           // the case's keys and overrides (checkpoints, provenance)
};

template <int D>
std::unique_ptr<Scene<D>> build_scene(const CaseReader& reader);

// Calls f.template operator()<D>() with the case's dimension as a compile-time constant.
template <class F>
decltype(auto) with_dimension(int dimension, F&& f) {
  if (dimension == 2) return f.template operator()<2>();
  return f.template operator()<3>();
}

}  // namespace hemosph::app
