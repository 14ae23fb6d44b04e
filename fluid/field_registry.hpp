// SPDX-License-Identifier: MIT
// Registry of per-particle fields (structure of arrays). Each field says whether it follows the
// particles when they are re-sorted by cell key, whether it is written to snapshots, whether it
// belongs in a checkpoint and whether periodic images copy it; sorting, output and images walk
// the registry, so none of them can forget a field.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <omp.h>

#include "fluid/parallel.hpp"

namespace hemosph::fluid {

enum FieldFlag : unsigned {
  kSorted = 1u << 0,      // permuted with the particles
  kOutput = 1u << 1,      // written to snapshots
  kCheckpoint = 1u << 2,  // needed to continue a run
  kImaged = 1u << 3,      // copied to periodic images (ghosts) from their source particle
  kOptional = 1u << 4,    // a checkpoint may lack it (one of an older build): read as NaN, its owner rebuilds it
};

enum class ElementType { f64, u8, u32, i32 };

class FieldBase {
 public:
  FieldBase(std::string name, std::string unit, unsigned flags)
      : name_(std::move(name)), unit_(std::move(unit)), flags_(flags) {}
  virtual ~FieldBase() = default;
  FieldBase(const FieldBase&) = delete;
  FieldBase& operator=(const FieldBase&) = delete;

  const std::string& name() const { return name_; }
  const std::string& unit() const { return unit_; }
  bool has(FieldFlag f) const { return (flags_ & f) != 0; }
  void add_flag(FieldFlag f) { flags_ |= f; }  // e.g. the pressure is state under incompressible SPH
  bool active() const { return active_; }
  void set_active(bool a) { active_ = a; }

  virtual void resize(std::size_t n) = 0;
  virtual void shrink_to_fit() = 0;
  // Bytes the field holds (its capacity; 0 once released by an inactive field).
  virtual std::size_t bytes() const = 0;
  virtual std::size_t element_bytes() const = 0;
  // this[k] = old this[order[k]] for k < order.size(); entries past order.size() are kept. scratch:
  // room for order.size() elements, shared by all the fields that are sorted.
  virtual void permute(const std::vector<std::uint32_t>& order, void* scratch) = 0;
  virtual void copy_element(std::size_t dst, std::size_t src) = 0;
  // this[dst[k]] = this[src[k]] for k in [first, last) (no parallel region: the caller's).
  virtual void copy_elements(const std::uint32_t* dst, const std::uint32_t* src, std::size_t first,
                             std::size_t last) = 0;
  virtual std::size_t size() const = 0;
  virtual ElementType element_type() const = 0;
  virtual int components() const = 0;  // scalars per particle
  virtual const void* raw() const = 0;
  virtual void* raw() = 0;

 private:
  std::string name_, unit_;
  unsigned flags_;
  bool active_ = true;
};

namespace detail {
template <class T>
struct ElementTraits;
template <>
struct ElementTraits<double> {
  static constexpr ElementType type = ElementType::f64;
  static constexpr int n = 1;
};
template <>
struct ElementTraits<std::uint8_t> {
  static constexpr ElementType type = ElementType::u8;
  static constexpr int n = 1;
};
template <>
struct ElementTraits<std::uint32_t> {
  static constexpr ElementType type = ElementType::u32;
  static constexpr int n = 1;
};
template <>
struct ElementTraits<std::int32_t> {
  static constexpr ElementType type = ElementType::i32;
  static constexpr int n = 1;
};
template <class T>
requires requires { T::RowsAtCompileTime; }
struct ElementTraits<T> {
  static constexpr ElementType type = ElementType::f64;
  static constexpr int n = T::RowsAtCompileTime * T::ColsAtCompileTime;
};
}  // namespace detail

template <class T>
class Field final : public FieldBase {
  static_assert(alignof(T) <= alignof(std::max_align_t), "permute_sorted's scratch is aligned for max_align_t");

 public:
  using FieldBase::FieldBase;
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  std::vector<T>& data() { return data_; }
  const std::vector<T>& data() const { return data_; }

  void resize(std::size_t n) override {
    if (active()) data_.resize(n);
  }
  void shrink_to_fit() override {
    if (active())
      data_.shrink_to_fit();
    else
      std::vector<T>().swap(data_);
  }
  std::size_t bytes() const override { return data_.capacity() * sizeof(T); }
  std::size_t element_bytes() const override { return sizeof(T); }
  void permute(const std::vector<std::uint32_t>& order, void* scratch) override {
    if (!active()) return;
    T* out = static_cast<T*>(scratch);
    const T* in = data_.data();
    const std::uint32_t* from = order.data();
    const auto n = static_cast<std::int64_t>(order.size());
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
    for (std::int64_t k = 0; k < n; ++k) out[k] = in[from[k]];
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
    for (std::int64_t k = 0; k < n; ++k) data_[k] = out[k];
  }
  void copy_element(std::size_t dst, std::size_t src) override {
    if (active()) data_[dst] = data_[src];
  }
  void copy_elements(const std::uint32_t* dst, const std::uint32_t* src, std::size_t first, std::size_t last) override {
    if (!active()) return;
    for (std::size_t k = first; k < last; ++k) data_[dst[k]] = data_[src[k]];
  }
  std::size_t size() const override { return data_.size(); }
  ElementType element_type() const override { return detail::ElementTraits<T>::type; }
  int components() const override { return detail::ElementTraits<T>::n; }
  const void* raw() const override { return data_.data(); }
  void* raw() override { return data_.data(); }

 private:
  std::vector<T> data_;
};

class FieldRegistry {
 public:
  void add(FieldBase& f) { fields_.push_back(&f); }
  const std::vector<FieldBase*>& fields() const { return fields_; }
  void resize(std::size_t n) {
    for (auto* f : fields_) f->resize(n);
  }
  // The sorted fields permuted through one scratch array, as large as the largest of them and
  // released afterwards: a scratch array per element type kept between sorts held 41 bytes per
  // particle (3D) for a copy made once per neighbour rebuild. Its elements are max_align_t, so it
  // is aligned for every field's element (Eigen's fixed-size vectors included).
  void permute_sorted(const std::vector<std::uint32_t>& order) {
    std::size_t widest = 0;
    for (auto* f : fields_)
      if (f->has(kSorted) && f->active()) widest = std::max(widest, f->element_bytes());
    std::vector<std::max_align_t> scratch((order.size() * widest + sizeof(std::max_align_t) - 1) /
                                          sizeof(std::max_align_t));
    for (auto* f : fields_)
      if (f->has(kSorted)) f->permute(order, scratch.data());
  }
  // Each field's capacity to its size (the particles were added one at a time, which leaves up to
  // twice the room), and the inactive ones released.
  void shrink_to_fit() {
    for (auto* f : fields_) f->shrink_to_fit();
  }
  std::size_t bytes() const {
    std::size_t b = 0;
    for (auto* f : fields_) b += f->bytes();
    return b;
  }
  void copy_imaged(std::size_t dst, std::size_t src) {
    for (auto* f : fields_)
      if (f->has(kImaged)) f->copy_element(dst, src);
  }
  // copy_imaged for a batch: dst[k] from src[k] (the images of one periodic axis, or all of them).
  // One parallel region for all the fields, sized by the whole copy: field by field, a small
  // scene's images (a few thousand) stayed serial, and the image refresh of every evaluation with
  // them (at 29k particles it did not scale from one thread to two).
  void copy_imaged(const std::vector<std::uint32_t>& dst, const std::vector<std::uint32_t>& src) {
    std::vector<FieldBase*> imaged;
    for (auto* f : fields_)
      if (f->has(kImaged) && f->active()) imaged.push_back(f);
    const std::size_t n = dst.size();
    const auto work = static_cast<std::int64_t>(n * imaged.size());
#pragma omp parallel if (parallel_light_loop(work))
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const auto T = static_cast<std::size_t>(omp_get_num_threads());
      for (auto* f : imaged) f->copy_elements(dst.data(), src.data(), n * t / T, n * (t + 1) / T);
    }
  }
  // Every active field of row src copied into row dst (a particle duplicated: open boundaries).
  void copy_row(std::size_t dst, std::size_t src) {
    for (auto* f : fields_) f->copy_element(dst, src);
  }
  // Only the rows `kept` stay, in that order (ascending: each row moves down or stays), every field
  // with them; the rest are dropped (particles removed: open boundaries).
  void keep_rows(const std::vector<std::uint32_t>& kept) {
    for (auto* f : fields_)
      if (f->active())
        for (std::size_t k = 0; k < kept.size(); ++k) f->copy_element(k, kept[k]);
    resize(kept.size());
  }
  FieldBase* find(const std::string& name) const {
    for (auto* f : fields_)
      if (f->name() == name) return f;
    return nullptr;
  }

 private:
  std::vector<FieldBase*> fields_;
};

}  // namespace hemosph::fluid
