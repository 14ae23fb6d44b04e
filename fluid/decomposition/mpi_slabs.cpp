// SPDX-License-Identifier: MIT
#include "fluid/decomposition/mpi_slabs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "fluid/decomposition/slab_decomposition.hpp"
#include "fluid/parallel.hpp"

namespace hemosph::fluid {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kHaloTag = 7;  // the halo refreshes' messages

struct Timer {
  double& total;
  Clock::time_point t0 = Clock::now();
  ~Timer() { total += std::chrono::duration<double>(Clock::now() - t0).count(); }
};

// The active fields (those with `flag`, or all where flag is 0), in the registry's order.
std::vector<FieldBase*> active_fields(const FieldRegistry& r, unsigned flag) {
  std::vector<FieldBase*> out;
  for (FieldBase* f : r.fields())
    if (f->active() && (flag == 0 || f->has(static_cast<FieldFlag>(flag)))) out.push_back(f);
  return out;
}

std::size_t row_bytes(const std::vector<FieldBase*>& fields) {
  std::size_t b = 0;
  for (const FieldBase* f : fields) b += f->element_bytes();
  return b;
}

// out[k] = base[rows[k]] for elements of eb bytes: a copy of a size known at compile time for the
// fields' sizes (one instruction or two, where a memcpy of a run-time size is a call per element:
// the packing took 0.8 ns a byte so), threaded over large halos.
template <std::size_t EB>
void gather_fixed(char* out, const char* base, const std::vector<std::uint32_t>& rows) {
  const auto n = static_cast<std::int64_t>(rows.size());
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
  for (std::int64_t k = 0; k < n; ++k)
    std::memcpy(out + static_cast<std::size_t>(k) * EB, base + std::size_t{rows[static_cast<std::size_t>(k)]} * EB, EB);
}

void gather(char* out, const char* base, const std::vector<std::uint32_t>& rows, std::size_t eb) {
  switch (eb) {
    case 1: return gather_fixed<1>(out, base, rows);
    case 4: return gather_fixed<4>(out, base, rows);
    case 8: return gather_fixed<8>(out, base, rows);
    case 16: return gather_fixed<16>(out, base, rows);
    case 24: return gather_fixed<24>(out, base, rows);
    case 72: return gather_fixed<72>(out, base, rows);
    default:
      for (std::size_t k = 0; k < rows.size(); ++k) std::memcpy(out + k * eb, base + std::size_t{rows[k]} * eb, eb);
  }
}

// rows of every field, field after field, onto out; the position shifted along axis by shift[k]
// (where shift is given and the field is the position).
template <int D>
void pack(const ParticleSet<D>& p, const std::vector<FieldBase*>& fields, const std::vector<std::uint32_t>& rows,
          const std::vector<double>* shift, int axis, std::vector<char>& out) {
  out.resize(rows.size() * row_bytes(fields));
  char* at = out.data();
  for (const FieldBase* f : fields) {
    const std::size_t eb = f->element_bytes();
    gather(at, static_cast<const char*>(f->raw()), rows, eb);
    if (shift && f == &p.position) {
      for (std::size_t k = 0; k < rows.size(); ++k) {
        double x;
        std::memcpy(&x, at + k * eb + static_cast<std::size_t>(axis) * sizeof(double), sizeof(double));
        x += (*shift)[k];
        std::memcpy(at + k * eb + static_cast<std::size_t>(axis) * sizeof(double), &x, sizeof(double));
      }
    }
    at += rows.size() * eb;
  }
}

// count rows of every field from `in` (packed as above) into rows [first, first + count).
void unpack(const std::vector<FieldBase*>& fields, const char* in, std::size_t first, std::size_t count) {
  for (FieldBase* f : fields) {
    const std::size_t eb = f->element_bytes();
    std::memcpy(static_cast<char*>(f->raw()) + first * eb, in, count * eb);
    in += count * eb;
  }
}

// The blocks of every rank's message (recv_bytes each, in rank order), one after the other from row first.
void unpack_blocks(const std::vector<FieldBase*>& fields, const std::vector<char>& in,
                   const std::vector<int>& recv_bytes, std::size_t first) {
  const std::size_t rb = row_bytes(fields);
  const char* at = in.data();
  for (int b : recv_bytes) {
    const std::size_t rows = static_cast<std::size_t>(b) / rb;
    unpack(fields, at, first, rows);
    at += b;
    first += rows;
  }
}

}  // namespace

template <int D>
MpiSlabs<D>::MpiSlabs(MPI_Comm comm, int axis, double rebalance) : axis_(axis), rebalance_(rebalance) {
  if (axis < 0 || axis >= D) throw std::invalid_argument("domain decomposition: no axis " + std::to_string(axis));
  MPI_Comm_dup(comm, &comm_);
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  send_rows_.resize(static_cast<std::size_t>(size_));
  send_shift_.resize(static_cast<std::size_t>(size_));
  recv_rows_.assign(static_cast<std::size_t>(size_), 0);
}

template <int D>
MpiSlabs<D>::~MpiSlabs() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

template <int D>
int MpiSlabs<D>::owner(double x) const {
  const auto first = bounds_.begin() + 1, last = bounds_.end() - 1;  // the cuts between the slabs
  return static_cast<int>(std::upper_bound(first, last, x) - first);
}

template <int D>
void MpiSlabs<D>::cut(std::vector<double> coordinates) {
  std::optional<std::pair<double, double>> period;
  if (periodic_) period = std::make_pair(lo_, hi_);
  const auto s = decompose_slabs(std::move(coordinates), static_cast<std::size_t>(size_), reach_, period);
  if (const int r = thin_slab(s, reach_, periodic_); r >= 0) {
    const auto k = static_cast<std::size_t>(r);
    throw std::invalid_argument("domain decomposition: the slab of rank " + std::to_string(r) + " is " +
                                std::to_string(s.bounds[k + 1] - s.bounds[k]) +
                                " m wide, less than the lists' reach of " + std::to_string(reach_) +
                                " m (kernel support plus skin): run on fewer ranks");
  }
  bounds_ = s.bounds;
}

template <int D>
void MpiSlabs<D>::distribute(ParticleSet<D>& p, const Domain<D>& domain, double reach) {
  Timer timer{counters_.seconds};
  periodic_ = domain.periodic[axis_];
  lo_ = domain.lo[axis_];
  hi_ = domain.hi[axis_];
  reach_ = reach;
  std::vector<double> c(p.n_real);
  for (std::size_t i = 0; i < p.n_real; ++i) {
    Vec<D> x = p.position[i];
    domain.wrap(x);
    c[i] = x[axis_];
  }
  cut(c);
  // Every rank built the same scene: the same fields, or the messages' layouts differ.
  double b[2] = {static_cast<double>(row_bytes(active_fields(p.registry, 0))), static_cast<double>(p.n_real)};
  double lo[2] = {b[0], b[1]};
  MPI_Allreduce(MPI_IN_PLACE, b, 2, MPI_DOUBLE, MPI_MAX, comm_);
  MPI_Allreduce(MPI_IN_PLACE, lo, 2, MPI_DOUBLE, MPI_MIN, comm_);
  if (b[0] != lo[0] || b[1] != lo[1])
    throw std::logic_error("domain decomposition: the ranks built different scenes (particle fields or counts)");
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (owner(c[i]) == rank_) kept.push_back(static_cast<std::uint32_t>(i));
  p.keep(kept);
}

template <int D>
std::vector<char> MpiSlabs<D>::exchange(const std::vector<std::vector<char>>& blocks, std::vector<int>& recv_bytes) {
  const auto n = static_cast<std::size_t>(size_);
  std::vector<int> send_bytes(n), send_at(n), recv_at(n);
  for (std::size_t t = 0; t < n; ++t) {
    if (blocks[t].size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("domain decomposition: a message over 2 GiB (too few ranks for the scene)");
    send_bytes[t] = static_cast<int>(blocks[t].size());
  }
  if (recv_bytes.size() != n) {
    recv_bytes.assign(n, 0);
    MPI_Alltoall(send_bytes.data(), 1, MPI_INT, recv_bytes.data(), 1, MPI_INT, comm_);
  }
  std::vector<char> send;
  std::size_t total_send = 0, total_recv = 0;
  for (std::size_t t = 0; t < n; ++t) {
    send_at[t] = static_cast<int>(total_send);
    recv_at[t] = static_cast<int>(total_recv);
    total_send += blocks[t].size();
    total_recv += static_cast<std::size_t>(recv_bytes[t]);
  }
  send.reserve(total_send);
  for (const auto& b : blocks) send.insert(send.end(), b.begin(), b.end());
  std::vector<char> recv(total_recv);
  MPI_Alltoallv(send.data(), send_bytes.data(), send_at.data(), MPI_BYTE, recv.data(), recv_bytes.data(),
                recv_at.data(), MPI_BYTE, comm_);
  return recv;
}

template <int D>
void MpiSlabs<D>::migrate(ParticleSet<D>& p) {
  Timer timer{counters_.seconds};
  if (size_ == 1) return;
  // Re-cut where the counts drifted apart (particles crowd in a throat, or leave a slab).
  unsigned long long own = p.n_real, most = own, all = own;
  MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &all, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
  if (static_cast<double>(most) > (1.0 + rebalance_) * static_cast<double>(all) / size_) {
    std::vector<int> counts(static_cast<std::size_t>(size_)), at(static_cast<std::size_t>(size_));
    const int mine = static_cast<int>(own);
    MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
    std::partial_sum(counts.begin(), counts.end() - 1, at.begin() + 1);
    std::vector<double> c(p.n_real), every(all);
    for (std::size_t i = 0; i < p.n_real; ++i) c[i] = p.position[i][axis_];
    MPI_Allgatherv(c.data(), mine, MPI_DOUBLE, every.data(), counts.data(), at.data(), MPI_DOUBLE, comm_);
    cut(std::move(every));
    ++counters_.rebalances;
  }
  const auto fields = active_fields(p.registry, 0);
  std::vector<std::vector<std::uint32_t>> leaving(static_cast<std::size_t>(size_));
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    const int o = owner(p.position[i][axis_]);
    (o == rank_ ? kept : leaving[static_cast<std::size_t>(o)]).push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::vector<char>> blocks(static_cast<std::size_t>(size_));
  for (int t = 0; t < size_; ++t) {
    pack(p, fields, leaving[static_cast<std::size_t>(t)], nullptr, axis_, blocks[static_cast<std::size_t>(t)]);
    counters_.migrated += leaving[static_cast<std::size_t>(t)].size();
  }
  std::vector<int> recv_bytes;
  const std::vector<char> in = exchange(blocks, recv_bytes);
  const std::size_t rb = row_bytes(fields);
  p.keep(kept);
  const std::size_t first = p.n_real;
  std::size_t total = 0;
  for (int b : recv_bytes) total += static_cast<std::size_t>(b) / rb;
  p.set_real_count(first + total);
  unpack_blocks(fields, in, recv_bytes, first);
}

template <int D>
void MpiSlabs<D>::build_halo(ParticleSet<D>& p, double reach) {
  Timer timer{counters_.seconds};
  reach_ = reach;
  for (auto& r : send_rows_) r.clear();
  for (auto& s : send_shift_) s.clear();
  if (size_ == 1) return;  // the periodic images of the solver serve
  // The neighbouring slabs (one rank on both sides when there are two), and the shifts that bring a
  // particle next to them: across the wrap by the period.
  std::vector<int> targets;
  for (int t : {rank_ - 1, rank_ + 1}) {
    if (periodic_) t = (t + size_) % size_;
    if (t >= 0 && t < size_ && t != rank_ && std::find(targets.begin(), targets.end(), t) == targets.end())
      targets.push_back(t);
  }
  const double L = hi_ - lo_;
  const std::vector<double> shifts = periodic_ ? std::vector<double>{0.0, L, -L} : std::vector<double>{0.0};
  for (std::size_t i = 0; i < p.n_real; ++i) {
    const double x = p.position[i][axis_];
    for (int t : targets) {
      const auto T = static_cast<std::size_t>(t);
      for (double s : shifts) {
        if (x + s >= bounds_[T] - reach && x + s < bounds_[T + 1] + reach) {
          send_rows_[T].push_back(static_cast<std::uint32_t>(i));
          send_shift_[T].push_back(s);
        }
      }
    }
  }
  const auto fields = active_fields(p.registry, kImaged);
  std::vector<std::vector<char>> blocks(static_cast<std::size_t>(size_));
  for (std::size_t t = 0; t < blocks.size(); ++t) pack(p, fields, send_rows_[t], &send_shift_[t], axis_, blocks[t]);
  std::vector<int> recv_bytes;
  const std::vector<char> in = exchange(blocks, recv_bytes);
  const std::size_t rb = row_bytes(fields);
  std::size_t halo = 0;
  for (std::size_t t = 0; t < recv_bytes.size(); ++t) {
    recv_rows_[t] = static_cast<int>(static_cast<std::size_t>(recv_bytes[t]) / rb);
    halo += static_cast<std::size_t>(recv_rows_[t]);
  }
  p.resize_images(halo);
  for (std::size_t k = 0; k < halo; ++k) {
    p.image_source[k] = static_cast<std::uint32_t>(p.n_real + k);
    p.image_shift[k] = Vec<D>::Zero();
  }
  p.n_halo = halo;
  unpack_blocks(fields, in, recv_bytes, p.n_real);
  ++counters_.halo_builds;
}

// Point to point with the ranks that share a halo with this one (two at most: an all-to-all would
// touch every rank at every refresh), the packing timed apart from the messages.
template <int D>
void MpiSlabs<D>::refresh(ParticleSet<D>& p, const std::vector<FieldBase*>& fields) {
  if (size_ == 1 || fields.empty()) return;
  Timer timer{counters_.seconds};
  const std::size_t rb = row_bytes(fields);
  const auto n = static_cast<std::size_t>(size_);
  // The buffers stay between refreshes (their sizes only change at a rebuild): no allocation and
  // no zero fill of a megabyte per refresh.
  std::vector<std::vector<char>>& out = send_buffers_;
  std::vector<std::vector<char>>& in = recv_buffers_;
  out.resize(n);
  in.resize(n);
  std::vector<MPI_Request> requests;
  requests.reserve(4);
  for (std::size_t t = 0; t < n; ++t) {
    in[t].resize(static_cast<std::size_t>(recv_rows_[t]) * rb);
    if (recv_rows_[t] == 0) continue;
    MPI_Irecv(in[t].data(), static_cast<int>(in[t].size()), MPI_BYTE, static_cast<int>(t), kHaloTag, comm_,
              &requests.emplace_back());
  }
  {
    Timer packing{counters_.pack_seconds};
    for (std::size_t t = 0; t < n; ++t) pack(p, fields, send_rows_[t], &send_shift_[t], axis_, out[t]);
  }
  for (std::size_t t = 0; t < n; ++t) {
    if (out[t].empty()) continue;
    MPI_Isend(out[t].data(), static_cast<int>(out[t].size()), MPI_BYTE, static_cast<int>(t), kHaloTag, comm_,
              &requests.emplace_back());
    counters_.halo_bytes += out[t].size();
    ++counters_.halo_messages;
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  Timer unpacking{counters_.pack_seconds};
  std::size_t first = p.n_real;
  for (std::size_t t = 0; t < n; ++t) {
    unpack(fields, in[t].data(), first, static_cast<std::size_t>(recv_rows_[t]));
    first += static_cast<std::size_t>(recv_rows_[t]);
  }
  ++counters_.halo_refreshes;
}

template <int D>
void MpiSlabs<D>::refresh_halo(ParticleSet<D>& p, const std::vector<FieldBase*>& fields) {
  std::vector<FieldBase*> active;
  for (FieldBase* f : fields)
    if (f->active()) active.push_back(f);
  refresh(p, active);
}

template <int D>
void MpiSlabs<D>::refresh_halo(ParticleSet<D>& p, FieldBase& f) {
  if (f.active()) refresh(p, {&f});
}

template <int D>
void MpiSlabs<D>::reduce(double* values, int n, MPI_Op op) {
  Timer timer{counters_.seconds};
  MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, op, comm_);
}

template <int D>
void MpiSlabs<D>::max(double* values, int n) {
  reduce(values, n, MPI_MAX);
}

template <int D>
void MpiSlabs<D>::min(double* values, int n) {
  reduce(values, n, MPI_MIN);
}

template <int D>
void MpiSlabs<D>::sum(double* values, int n) {
  reduce(values, n, MPI_SUM);
}

template <int D>
double MpiSlabs<D>::sum(double value) {
  reduce(&value, 1, MPI_SUM);
  return value;
}

template <int D>
int MpiSlabs<D>::first_rank_with(bool flag) {
  int r = flag ? rank_ : size_;
  MPI_Allreduce(MPI_IN_PLACE, &r, 1, MPI_INT, MPI_MIN, comm_);
  return r < size_ ? r : -1;
}

template <int D>
std::string MpiSlabs<D>::broadcast(const std::string& text, int root) {
  int n = static_cast<int>(text.size());
  MPI_Bcast(&n, 1, MPI_INT, root, comm_);
  std::string out = rank_ == root ? text : std::string(static_cast<std::size_t>(n), '\0');
  MPI_Bcast(out.data(), n, MPI_CHAR, root, comm_);
  return out;
}

template <int D>
void MpiSlabs<D>::broadcast(double* values, int n, int root) {
  MPI_Bcast(values, n, MPI_DOUBLE, root, comm_);
}

template <int D>
void gather_particles(MPI_Comm comm, const ParticleSet<D>& from, ParticleSet<D>& into, int root) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const auto& ff = from.registry.fields();
  const auto& tf = into.registry.fields();
  for (std::size_t k = 0; k < ff.size(); ++k) tf[k]->set_active(ff[k]->active());
  int mine = static_cast<int>(from.n_real);
  std::vector<int> counts(static_cast<std::size_t>(size)), at(static_cast<std::size_t>(size));
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm);
  std::size_t total = 0;
  if (rank == root) {
    for (int c : counts) total += static_cast<std::size_t>(c);
    into.set_real_count(total);
  } else {
    into.set_real_count(0);
  }
  // Field by field: each rank's rows of the field, in rank order.
  for (std::size_t k = 0; k < ff.size(); ++k) {
    if (!ff[k]->active()) continue;
    const int eb = static_cast<int>(ff[k]->element_bytes());
    std::vector<int> bytes(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
    for (int r = 0; rank == root && r < size; ++r) {
      bytes[static_cast<std::size_t>(r)] = counts[static_cast<std::size_t>(r)] * eb;
      if (r > 0)
        offsets[static_cast<std::size_t>(r)] =
            offsets[static_cast<std::size_t>(r - 1)] + bytes[static_cast<std::size_t>(r - 1)];
    }
    MPI_Gatherv(ff[k]->raw(), mine * eb, MPI_BYTE, rank == root ? tf[k]->raw() : nullptr, bytes.data(), offsets.data(),
                MPI_BYTE, root, comm);
  }
}

template class MpiSlabs<2>;
template class MpiSlabs<3>;
template void gather_particles<2>(MPI_Comm, const ParticleSet<2>&, ParticleSet<2>&, int);
template void gather_particles<3>(MPI_Comm, const ParticleSet<3>&, ParticleSet<3>&, int);

}  // namespace hemosph::fluid
