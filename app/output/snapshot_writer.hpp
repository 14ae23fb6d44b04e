// SPDX-License-Identifier: MIT
// Particle snapshots: one HDF5 file per run (snapshots.h5), one group per frame
// (/frames/000012 with attributes time and step), one dataset per output field of the registry,
// rows in particle-id order; and an XDMF 3 sidecar (snapshots.xdmf, a temporal collection of
// Polyvertex grids) that ParaView opens directly. The file is closed after every frame and the
// XDMF is replaced atomically, so a run that dies keeps every frame it finished.
// Across ranks (issue 22) the ranks write one file together through MPI-IO (the parallel HDF5):
// the particles' values are exchanged so that each rank holds a contiguous block of rows (id
// order) and each writes its block; no rank gathers the particles, the file is the one process's
// file (tests/mpi/hemosph_across_ranks.sh), and rank 0 writes the XDMF.
#pragma once
#include <mpi.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fluid/particles.hpp"

namespace hemosph::app {

class SnapshotWriter {
 public:
  // Creates (truncates) DIR/snapshots.h5 and DIR/snapshots.xdmf; with resume_time, continues the
  // file of a stopped run instead: its frames after that time are deleted, the rest kept. With a
  // communicator every rank of it constructs the writer and calls each member alike (collectively).
  explicit SnapshotWriter(const std::string& directory, std::optional<double> resume_time = std::nullopt,
                          MPI_Comm ranks = MPI_COMM_NULL);
  // Records where the frames come from as root attributes: "provenance" (JSON, app/output/provenance.hpp)
  // of the run that created the file, "provenance_resumed" of the latest restart that continued it
  // (rank 0's text across ranks).
  void annotate(const std::string& provenance_json);
  template <int D>
  void write(const fluid::ParticleSet<D>& particles, double time, std::uint64_t step);
  std::size_t frames() const { return frames_.size(); }
  const std::string& h5_path() const { return h5_; }
  const std::string& xdmf_path() const { return xdmf_; }

  struct FieldInfo {
    std::string name;
    std::string number_type;  // XDMF NumberType
    int precision = 8;
    int components = 1;
  };

 private:
  struct Frame {
    std::string group;
    double time;
    std::size_t count;
    std::vector<FieldInfo> fields;
  };
  void write_xdmf() const;
  void resume(double time);

  std::string h5_, xdmf_;
  MPI_Comm ranks_;
  int rank_ = 0;
  std::vector<Frame> frames_;
  bool resumed_ = false;
};

}  // namespace hemosph::app
