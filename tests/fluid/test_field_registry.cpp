// SPDX-License-Identifier: MIT
// The registry's re-sort and image copies, which run each field's elements in parallel
// above kParallelParticleLoop elements (while the cores are not contended): every field, of every
// element type, gathered as order says. And the probe that tells contended cores.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <thread>

#include "fluid/field_registry.hpp"
#include "fluid/parallel.hpp"
#include "fluid/vec.hpp"

using namespace hemosph::fluid;

namespace {

struct Fields {
  Field<double> a{"a", "m", kSorted | kImaged}, b{"b", "m", kSorted | kImaged};
  Field<Vec<3>> v{"v", "m/s", kSorted | kImaged}, w{"w", "m/s", kSorted};
  Field<std::uint32_t> id{"id", "", kSorted | kImaged};
  Field<std::uint8_t> kind{"kind", "", kSorted};
  Field<double> unsorted{"unsorted", "", 0};
  FieldRegistry registry;
  explicit Fields(std::size_t n) {
    for (FieldBase* f : std::initializer_list<FieldBase*>{&a, &b, &v, &w, &id, &kind, &unsorted}) {
      registry.add(*f);
      f->resize(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = 1.0 * static_cast<double>(i), b[i] = -2.0 * static_cast<double>(i), unsorted[i] = 0.5;
      v[i] = Vec<3>(static_cast<double>(i), 1.0, 2.0), w[i] = Vec<3>(3.0, static_cast<double>(i), 4.0);
      id[i] = static_cast<std::uint32_t>(i), kind[i] = static_cast<std::uint8_t>(i % 251);
    }
  }
};

}  // namespace

TEST(FieldRegistry, ParallelPermutationGathersEveryField) {
  const std::size_t n = static_cast<std::size_t>(kParallelParticleLoop) + 4321, sorted = n - 17;  // a tail kept
  Fields f(n);
  std::vector<std::uint32_t> order(sorted);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  g_cores_contended = false;  // the parallel path
  f.registry.permute_sorted(order);
  f.registry.permute_sorted(order);  // twice: the second sort reuses the scratch the first left
  omp_set_num_threads(before);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t src = k < sorted ? order[order[k]] : k;
    ASSERT_EQ(f.a[k], 1.0 * static_cast<double>(src)) << k;
    ASSERT_EQ(f.b[k], -2.0 * static_cast<double>(src)) << k;
    ASSERT_EQ(f.v[k][0], static_cast<double>(src)) << k;
    ASSERT_EQ(f.w[k][1], static_cast<double>(src)) << k;
    ASSERT_EQ(f.id[k], src) << k;
    ASSERT_EQ(f.kind[k], src % 251) << k;
    ASSERT_EQ(f.unsorted[k], 0.5) << k;  // not a sorted field: untouched
  }
}

TEST(FieldRegistry, ParallelImageCopyCopiesImagedFieldsOnly) {
  const std::size_t n = static_cast<std::size_t>(kParallelParticleLoop) + 1000;
  Fields f(2 * n);
  std::vector<std::uint32_t> dst(n), src(n);
  for (std::size_t k = 0; k < n; ++k)
    dst[k] = static_cast<std::uint32_t>(n + k), src[k] = static_cast<std::uint32_t>((7 * k) % n);
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  g_cores_contended = false;
  f.registry.copy_imaged(dst, src);
  omp_set_num_threads(before);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t d = n + k, s = src[k];
    ASSERT_EQ(f.a[d], 1.0 * static_cast<double>(s));
    ASSERT_EQ(f.v[d][0], static_cast<double>(s));
    ASSERT_EQ(f.id[d], s);
    ASSERT_EQ(f.w[d][1], static_cast<double>(d));  // not imaged: its own value
    ASSERT_EQ(f.kind[d], d % 251);
  }
}

// A thread that waits without running (here: sleeps) gets no CPU time over the loop's wall time,
// far below kContendedShare: the light loops then stay serial. One thread never sets the flag.
TEST(ContentionProbe, AThreadWithoutItsCoreMarksTheCoresContended) {
  g_cores_contended = false;
  {
    ContentionProbe probe;
    {
      const ContentionProbe::Thread t(probe);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    probe.finish(1);
  }
  EXPECT_FALSE(g_cores_contended.load());
  ContentionProbe probe;
  {
    const ContentionProbe::Thread t(probe);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  probe.finish(2);
  EXPECT_TRUE(g_cores_contended.load());
  EXPECT_FALSE(parallel_light_loop(10 * kParallelParticleLoop));
  g_cores_contended = false;
  EXPECT_TRUE(parallel_light_loop(10 * kParallelParticleLoop));
  EXPECT_FALSE(parallel_light_loop(kParallelParticleLoop / 2));
}
