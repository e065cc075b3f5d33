// The directory store of the sections' radiation data (`seastrip simulate --cache DIR`,
// io/radiation_cache.hpp): another process's memory built from the files is the same to the bit
// and solves nothing; a changed hull solves again; a damaged file is reported and solved again; a
// file where the directory should be is an input error.
#include "seastrip/io/radiation_cache.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli_support.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/memory/retardation.hpp"
#include "../../support/wigley.hpp"

namespace {

using namespace seastrip;
using seastrip::testing::scratch;

memory::StripMemoryOptions memory_options(std::shared_ptr<memory::SectionRadiationCache> cache) {
  memory::StripMemoryOptions options;
  options.time_step = 0.01;
  options.frequencies = 24;
  options.cache = std::move(cache);
  return options;
}

TEST(DirectoryRadiationStore, ALaterRunReadsEverySectionAndBuildsTheSameMemory) {
  const auto directory = seastrip::testing::fresh_scratch("radiation_cache");
  const auto ship = seastrip::testing::wigley_ship("III", 7, 16, 25);
  auto first_cache = std::make_shared<memory::SectionRadiationCache>(std::make_shared<io::DirectoryRadiationStore>(directory));
  const memory::StripMemory first(ship, 0.5, memory_options(first_cache));
  EXPECT_EQ(first_cache->loaded(), 0u);
  EXPECT_GT(first_cache->computed(), 0u);
  // A new process: a new cache over the same directory, another speed.
  auto store = std::make_shared<io::DirectoryRadiationStore>(directory);
  auto second_cache = std::make_shared<memory::SectionRadiationCache>(store);
  const memory::StripMemory second(ship, 0.8, memory_options(second_cache));
  EXPECT_EQ(second_cache->computed(), 0u);
  EXPECT_EQ(second_cache->loaded(), first_cache->computed());
  EXPECT_TRUE(store->warnings().empty());
  const memory::StripMemory plain_second(ship, 0.8, memory_options(nullptr));
  ASSERT_EQ(second.samples(), plain_second.samples());
  for (std::size_t n = 0; n < second.samples(); n += 5) {
    EXPECT_EQ(second.kernels().velocity[n], plain_second.kernels().velocity[n]) << n;  // bit for bit
    EXPECT_EQ(second.kernels().displacement[n], plain_second.kernels().displacement[n]) << n;
  }
  EXPECT_EQ(first.samples(), second.samples());
  // Other numerics (12 panels: other sections) find nothing to reuse.
  const auto coarser = seastrip::testing::wigley_ship("III", 7, 12, 25);
  auto third_cache = std::make_shared<memory::SectionRadiationCache>(std::make_shared<io::DirectoryRadiationStore>(directory));
  const memory::StripMemory third(coarser, 0.5, memory_options(third_cache));
  EXPECT_EQ(third_cache->loaded(), 0u);
  EXPECT_GT(third_cache->computed(), 0u);
}

TEST(DirectoryRadiationStore, ADamagedFileIsReportedAndTheSectionSolvedAgain) {
  const auto directory = seastrip::testing::fresh_scratch("radiation_cache_damaged");
  const auto ship = seastrip::testing::wigley_ship("III", 5, 12, 25);
  {
    auto cache = std::make_shared<memory::SectionRadiationCache>(std::make_shared<io::DirectoryRadiationStore>(directory));
    (void)memory::StripMemory(ship, 0.5, memory_options(cache));
  }
  std::size_t damaged = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    std::ofstream(entry.path(), std::ios::trunc) << "not a netCDF file";
    ++damaged;
  }
  ASSERT_GT(damaged, 0u);
  auto store = std::make_shared<io::DirectoryRadiationStore>(directory);
  auto cache = std::make_shared<memory::SectionRadiationCache>(store);
  const memory::StripMemory rebuilt(ship, 0.5, memory_options(cache));
  EXPECT_EQ(cache->loaded(), 0u);
  EXPECT_EQ(cache->computed(), damaged);
  ASSERT_EQ(store->warnings().size(), damaged);
  EXPECT_NE(store->warnings().front().find("could not be read"), std::string::npos) << store->warnings().front();
  // They were written again: a third run reads them.
  auto again = std::make_shared<memory::SectionRadiationCache>(std::make_shared<io::DirectoryRadiationStore>(directory));
  (void)memory::StripMemory(ship, 0.5, memory_options(again));
  EXPECT_EQ(again->loaded(), damaged);
}

TEST(DirectoryRadiationStore, AFileWhereTheDirectoryShouldBeIsAnInputError) {
  const auto file = scratch("radiation_cache_file");
  std::ofstream(file) << "x";
  EXPECT_THROW((void)io::DirectoryRadiationStore(file), InputError);
}

// netCDF-C turns HDF5's automatic error printing off for the thread that initialises it only;
// HDF5 keeps the setting per thread, so a load on a worker thread printed a page of HDF5-DIAG for
// each optional attribute netCDF probed (480 of them on stderr for the main example's cached
// run on 2 threads). A load on a new thread now prints nothing.
TEST(DirectoryRadiationStore, ALoadOnAnotherThreadPrintsNoHdf5Diagnostics) {
  const auto directory = seastrip::testing::fresh_scratch("radiation_cache_thread");
  const auto ship = seastrip::testing::wigley_ship("III", 7, 16, 25);
  const auto& solver = *ship.stations().front().solver;
  const auto data = memory::compute_radiation_data(solver, memory::automatic_frequency_grid(solver, 12));
  io::DirectoryRadiationStore store(directory);
  store.save("thread-test", data);
  // stderr into a file while the other thread loads.
  const auto captured = directory / "stderr.txt";
  std::fflush(stderr);
  const int saved_stderr = dup(2);
  std::FILE* sink = std::fopen(captured.c_str(), "w");
  ASSERT_NE(sink, nullptr);
  dup2(fileno(sink), 2);
  std::shared_ptr<const memory::RadiationData> loaded;
  std::thread([&] { loaded = store.load("thread-test"); }).join();
  std::fflush(stderr);
  dup2(saved_stderr, 2);
  close(saved_stderr);
  std::fclose(sink);
  ASSERT_NE(loaded, nullptr);
  EXPECT_EQ(loaded->omegas, data.omegas);
  std::ifstream in(captured);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("HDF5-DIAG"), std::string::npos) << text.str().substr(0, 400);
}

}  // namespace
