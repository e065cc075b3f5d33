// The sections' radiation-data cache: two memories of one hull built through it solve each
// distinct section once and give the same kernels as without it, at any speed and time step.
#include <gtest/gtest.h>

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "seastrip/memory/strip_memory.hpp"
#include "../../support/wigley.hpp"

namespace {

using namespace seastrip;

TEST(SectionRadiationCache, SolvesEachSectionOnceAndChangesNothing) {
  const auto ship = seastrip::testing::wigley_ship("III", 11, 16, 25);
  memory::StripMemoryOptions options;
  options.time_step = 0.01;
  options.frequencies = 24;
  const memory::StripMemory plain(ship, 0.5, options);
  options.cache = std::make_shared<memory::SectionRadiationCache>();
  const memory::StripMemory first(ship, 0.5, options);
  // Wigley's fore and aft halves mirror each other: equal sections are solved once already.
  const auto distinct = options.cache->computed();
  EXPECT_LE(distinct, ship.stations().size());
  EXPECT_EQ(distinct + options.cache->reused(), ship.stations().size());
  auto other = options;
  other.time_step = 0.0125;  // another case's step and speed: the same sections' data
  const memory::StripMemory second(ship, 0.8, other);
  EXPECT_EQ(options.cache->computed(), distinct);  // the second memory solved nothing
  EXPECT_EQ(options.cache->computed() + options.cache->reused(), 2 * ship.stations().size());
  ASSERT_EQ(first.samples(), plain.samples());
  for (std::size_t n = 0; n < plain.samples(); n += 7) {
    EXPECT_EQ(first.kernels().velocity[n], plain.kernels().velocity[n]) << n;  // bit for bit
  }
  EXPECT_EQ(second.time_step(), 0.0125);
}

// The stations' memories are built in parallel; each is its own, so the ship's kernels and the
// Kramers-Kronig report are the same on one thread as on several, bit for bit.
TEST(StripMemory, IsTheSameOnAnyNumberOfThreads) {
  const auto ship = seastrip::testing::wigley_ship("III", 11, 16, 25);
  memory::StripMemoryOptions options;
  options.time_step = 0.01;
  options.frequencies = 24;
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
#endif
  const memory::StripMemory serial(ship, 0.5, options);
#ifdef _OPENMP
  omp_set_num_threads(std::max(threads, 3));
#endif
  const memory::StripMemory parallel(ship, 0.5, options);
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  ASSERT_EQ(parallel.samples(), serial.samples());
  for (std::size_t n = 0; n < serial.samples(); ++n) {
    ASSERT_EQ(parallel.kernels().velocity[n], serial.kernels().velocity[n]) << n;
    ASSERT_EQ(parallel.kernels().displacement[n], serial.kernels().displacement[n]) << n;
  }
  EXPECT_EQ(parallel.section_kramers_kronig_damping(), serial.section_kramers_kronig_damping());
}

}  // namespace
