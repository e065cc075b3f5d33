// The directory store of ships' strip hydrodynamics (`seastrip rao/sea --cache DIR`,
// io/strip_hydrodynamics_cache.hpp): another process reads every field of every condition back to
// the bit (rejected and overtaking conditions, side elevations and hull pressures included) and
// solves nothing; a damaged file is reported and solved again; the command's second run writes the
// same files.
#include "seastrip/io/strip_hydrodynamics_cache.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "cli_support.hpp"
#include "seastrip/core/error.hpp"
#include "../../support/wigley.hpp"

namespace {

using namespace seastrip;
using seastrip::testing::scratch;

// Fn 0.3 on the 3 m model: head seas; following seas with omega_e > 0, omega_e = 0 (rejected:
// omega = g / U) and omega_e < 0 (overtaking); beam seas at rest.
const double speed = 9.81 / 6.0;
const std::vector<strip::WaveCondition> conditions{{speed, 180.0, 4.0}, {speed, 180.0, 6.5}, {speed, 0.0, 4.0},
                                                   {speed, 0.0, 6.0},   {speed, 0.0, 7.0},   {0.0, 90.0, 5.0}};
constexpr strip::SectionOutputs everything{.side_elevations = true, .hull_pressures = true};

void expect_identical(const strip::ConditionResult& a, const strip::ConditionResult& b, std::size_t c) {
  SCOPED_TRACE(c);
  EXPECT_EQ(a.condition.speed, b.condition.speed);
  EXPECT_EQ(a.condition.heading_deg, b.condition.heading_deg);
  EXPECT_EQ(a.condition.omega, b.condition.omega);
  EXPECT_EQ(a.wave_number, b.wave_number);
  EXPECT_EQ(a.encounter_frequency, b.encounter_frequency);
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.message, b.message);
  EXPECT_TRUE(a.added_mass == b.added_mass && a.damping == b.damping);
  EXPECT_TRUE(a.froude_krylov == b.froude_krylov && a.diffraction == b.diffraction && a.diffraction_haskind == b.diffraction_haskind &&
              a.excitation == b.excitation);
  ASSERT_EQ(a.section_added_mass.size(), b.section_added_mass.size());
  ASSERT_EQ(a.section_froude_krylov.size(), b.section_froude_krylov.size());
  ASSERT_EQ(a.section_side_diffracted_elevation.size(), b.section_side_diffracted_elevation.size());
  ASSERT_EQ(a.section_hull_pressures.size(), b.section_hull_pressures.size());
  for (std::size_t s = 0; s < a.section_added_mass.size(); ++s) {
    EXPECT_TRUE(a.section_added_mass[s] == b.section_added_mass[s] && a.section_damping[s] == b.section_damping[s]) << s;
  }
  for (std::size_t s = 0; s < a.section_froude_krylov.size(); ++s) {
    EXPECT_TRUE(a.section_froude_krylov[s] == b.section_froude_krylov[s] && a.section_diffraction[s] == b.section_diffraction[s]) << s;
  }
  for (std::size_t s = 0; s < a.section_side_diffracted_elevation.size(); ++s) {
    EXPECT_EQ(a.section_side_diffracted_elevation[s], b.section_side_diffracted_elevation[s]) << s;
  }
  for (std::size_t s = 0; s < a.section_hull_pressures.size(); ++s) {
    const auto &p = a.section_hull_pressures[s], &q = b.section_hull_pressures[s];
    EXPECT_TRUE(p.incident == q.incident && p.diffraction == q.diffraction && p.radiation == q.radiation) << s;
  }
}

TEST(DirectoryStripHydrodynamicsStore, ALaterRunReadsEveryFieldToTheBitAndSolvesNothing) {
  const auto directory = seastrip::testing::fresh_scratch("strip_hydrodynamics_cache");
  const auto ship = seastrip::testing::wigley_ship("III", 7, 12);
  const auto plain = strip::compute_hydrodynamics(ship, conditions, {}, everything);
  // The cases the file must carry: a rejected condition, an overtaking one, pressures and sides.
  ASSERT_FALSE(plain[3].valid);
  ASSERT_LT(plain[4].encounter_frequency, 0.0);
  ASSERT_TRUE(plain[4].valid);
  ASSERT_FALSE(plain[0].section_hull_pressures.empty());
  ASSERT_FALSE(plain[0].section_side_diffracted_elevation.empty());
  {
    io::DirectoryStripHydrodynamicsStore first(directory);
    (void)strip::compute_hydrodynamics(ship, conditions, {}, everything, &first);
    EXPECT_EQ(first.saved(), 1u);
    EXPECT_EQ(first.loaded(), 0u);
    EXPECT_TRUE(first.warnings().empty());
  }
  io::DirectoryStripHydrodynamicsStore second(directory);  // a new process
  std::size_t progress_calls = 0;
  const auto read = strip::compute_hydrodynamics(ship, conditions, [&](std::size_t, std::size_t) { ++progress_calls; }, everything, &second);
  EXPECT_EQ(second.loaded(), 1u);
  EXPECT_EQ(second.saved(), 0u);
  EXPECT_EQ(progress_calls, 0u);
  EXPECT_TRUE(second.warnings().empty());
  ASSERT_EQ(read.size(), plain.size());
  for (std::size_t c = 0; c < plain.size(); ++c) expect_identical(read[c], plain[c], c);
  // Other outputs are another key: solved and saved beside it.
  (void)strip::compute_hydrodynamics(ship, conditions, {}, {}, &second);
  EXPECT_EQ(second.saved(), 1u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(directory), std::filesystem::directory_iterator{}), 2);
}

TEST(DirectoryStripHydrodynamicsStore, ADamagedFileIsReportedAndTheHydrodynamicsSolvedAgain) {
  const auto directory = seastrip::testing::fresh_scratch("strip_hydrodynamics_cache_damaged");
  const auto ship = seastrip::testing::wigley_ship("III", 5, 12);
  const auto plain = strip::compute_hydrodynamics(ship, conditions);
  {
    io::DirectoryStripHydrodynamicsStore store(directory);
    (void)strip::compute_hydrodynamics(ship, conditions, {}, {}, &store);
  }
  for (const auto& entry : std::filesystem::directory_iterator(directory)) std::ofstream(entry.path(), std::ios::trunc) << "not a netCDF file";
  io::DirectoryStripHydrodynamicsStore store(directory);
  const auto solved = strip::compute_hydrodynamics(ship, conditions, {}, {}, &store);
  EXPECT_EQ(store.loaded(), 0u);
  EXPECT_EQ(store.saved(), 1u);
  ASSERT_EQ(store.warnings().size(), 1u);
  EXPECT_NE(store.warnings().front().find("could not be read"), std::string::npos) << store.warnings().front();
  for (std::size_t c = 0; c < plain.size(); ++c) expect_identical(solved[c], plain[c], c);
  io::DirectoryStripHydrodynamicsStore again(directory);  // written again: read by the next run
  (void)strip::compute_hydrodynamics(ship, conditions, {}, {}, &again);
  EXPECT_EQ(again.loaded(), 1u);
}

TEST(DirectoryStripHydrodynamicsStore, AFileWhereTheDirectoryShouldBeIsAnInputError) {
  const auto file = scratch("strip_hydrodynamics_cache_file");
  std::ofstream(file) << "x";
  EXPECT_THROW((void)io::DirectoryStripHydrodynamicsStore(file), InputError);
}

}  // namespace
