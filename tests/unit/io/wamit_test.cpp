// WAMIT files: seastrip's export read back gives the strip-theory coefficients and RAOs again;
// the non-dimensional forms follow the WAMIT manual; a malformed file is refused with its line.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "../../support/s175_scenario.hpp"
#include "seastrip/io/dataset.hpp"
#include "seastrip/io/hull_files.hpp"
#include "seastrip/io/hydrodynamic_database.hpp"
#include "seastrip/io/wamit.hpp"
#include "seastrip/scenario/ship.hpp"

namespace {

using namespace seastrip;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("seastrip_wamit_" + name + "_" + std::to_string(::getpid()));  // ctest runs tests in parallel processes
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The S-175 at zero speed in head, bow-quartering and beam seas (examples/s175), Ikeda's roll
// damping iterated in 1 m waves: every mode and coupling of the export is exercised.
scenario::ShipScenario s175() {
  auto s = seastrip::testing::s175_scenario("S-175 test");
  s.conditions.headings_deg = {180.0, 135.0, 90.0};
  for (int i = 0; i < 12; ++i) s.conditions.omegas.push_back(0.25 + 0.09 * i);
  s.roll_damping.wave_amplitude = 1.0;
  return s;
}

double largest(const strip::Matrix6& m) { return std::max(m.cwiseAbs().maxCoeff(), 1e-300); }

// Worst |a - b| over a mode's RAO, relative to the mode's largest |RAO| (small values of a mode
// that barely moves are not magnified).
double worst_rao_difference(const scenario::ShipRaoResult& a, const scenario::ShipRaoResult& b) {
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) {
    double scale = 0.0, difference = 0.0;
    for (std::size_t c = 0; c < a.results.size(); ++c) {
      scale = std::max(scale, std::abs(a.results[c].motions_at_g(k)));
      difference = std::max(difference, std::abs(a.results[c].motions_at_g(k) - b.results[c].motions_at_g(k)));
    }
    if (scale > 0.0) worst = std::max(worst, difference / scale);
  }
  return worst;
}

class S175Export : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new scenario::ShipScenario(s175());
    native_ = new scenario::ShipRaoResult(scenario::raos(*scenario_));
    directory_ = new std::filesystem::path(scratch("s175"));
    for (const char* ext : {".1", ".3", ".3fk", ".3sc", ".hst"}) {
      (void)io::write_wamit(*directory_ / (std::string("s175") + ext), *native_, 7.0);  // ulen 7 m: every power counts
    }
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*directory_);
    delete scenario_;
    delete native_;
    delete directory_;
  }
  static hydrodb::HydrodynamicDatabase read() {
    return io::read_wamit_database(*directory_ / "s175.1", 7.0, native_->water_density, native_->gravity);
  }
  static scenario::ShipScenario* scenario_;
  static scenario::ShipRaoResult* native_;
  static std::filesystem::path* directory_;
};
scenario::ShipScenario* S175Export::scenario_ = nullptr;
scenario::ShipRaoResult* S175Export::native_ = nullptr;
std::filesystem::path* S175Export::directory_ = nullptr;

TEST_F(S175Export, ReadsBackTheStripTheoryCoefficients) {
  const auto d = read();
  const auto& run = *native_;
  ASSERT_EQ(d.omegas.size(), run.omegas.size());
  ASSERT_EQ(d.headings_deg, (std::vector<double>{90.0, 135.0, 180.0}));
  ASSERT_TRUE(d.has_force_parts());
  ASSERT_TRUE(d.hydrostatic_stiffness && d.infinite_frequency_added_mass && d.zero_frequency_added_mass);
  for (std::size_t w = 0; w < d.omegas.size(); ++w) {
    EXPECT_NEAR(d.omegas[w], run.omegas[w], 1e-9 * run.omegas[w]);
    const auto& r = run.results[run.index(0, 0, w)];
    EXPECT_LT((d.added_mass[w] - r.added_mass).cwiseAbs().maxCoeff(), 1e-8 * largest(r.added_mass)) << "omega " << run.omegas[w];
    EXPECT_LT((d.damping[w] - r.damping).cwiseAbs().maxCoeff(), 1e-8 * largest(r.damping)) << "omega " << run.omegas[w];
    for (std::size_t h = 0; h < 3; ++h) {
      const auto& rh = run.results[run.index(0, 2 - h, w)];  // the database's headings ascend
      const double scale = rh.excitation.cwiseAbs().maxCoeff();
      EXPECT_LT((d.excitation[d.index(w, h)] - rh.excitation).cwiseAbs().maxCoeff(), 1e-8 * scale);
      EXPECT_LT((d.froude_krylov[d.index(w, h)] - rh.froude_krylov).cwiseAbs().maxCoeff(), 1e-8 * scale);
    }
  }
  EXPECT_LT((*d.hydrostatic_stiffness - run.restoring).cwiseAbs().maxCoeff(), 1e-8 * largest(run.restoring));
  EXPECT_LT((*d.infinite_frequency_added_mass - *run.infinite_added_mass).cwiseAbs().maxCoeff(), 1e-8 * largest(*run.infinite_added_mass));
}

TEST_F(S175Export, RaosFromTheDatabaseEqualTheNativeRaos) {
  auto s = *scenario_;
  s.hydrodynamics.emplace();
  s.hydrodynamics->database = "s175.1";
  s.hydrodynamics->data = std::make_shared<const hydrodb::HydrodynamicDatabase>(read());
  const auto from_database = scenario::raos(s);
  ASSERT_EQ(from_database.results.size(), native_->results.size());
  const double worst = worst_rao_difference(*native_, from_database);
  RecordProperty("worst_rao_difference", fmt::format("{:.3g}", worst));
  EXPECT_LT(worst, 1e-6);
  // Ikeda's damping was linearised at the same roll amplitudes.
  for (std::size_t c = 0; c < native_->results.size(); ++c) {
    EXPECT_NEAR(from_database.results[c].roll_amplitude, native_->results[c].roll_amplitude, 1e-6 * native_->results[c].roll_amplitude + 1e-12);
  }
}

TEST_F(S175Export, ABodyWithoutAHullMovesAsTheShipOfTheSameMass) {
  // Potential damping only on both sides (Ikeda needs the hull): [body] with the ship's mass, G
  // and radii of gyration must give the ship's RAOs.
  auto native_scenario = *scenario_;
  native_scenario.roll_damping.model = strip::ShipRollDampingModel::Kind::none;
  const auto native = scenario::raos(native_scenario);
  scenario::ShipScenario s;
  s.source = "body test";
  s.conditions = native_scenario.conditions;
  s.roll_damping.model = strip::ShipRollDampingModel::Kind::none;
  s.hydrodynamics.emplace();
  s.hydrodynamics->data = std::make_shared<const hydrodb::HydrodynamicDatabase>(read());
  s.body.emplace();
  s.body->mass = native.mass.mass;
  s.body->centre_of_gravity = native.mass.centre_of_gravity;
  s.body->radii_of_gyration = strip::Vector3(native.mass.roll_gyradius, native.mass.pitch_gyradius, native.mass.yaw_gyradius);
  s.body->length = 175.0;
  const auto from_database = scenario::raos(s);
  EXPECT_LT((from_database.mass_matrix - native.mass_matrix).cwiseAbs().maxCoeff(), 1e-9 * largest(native.mass_matrix));
  const double worst = worst_rao_difference(native, from_database);
  RecordProperty("worst_rao_difference", fmt::format("{:.3g}", worst));
  EXPECT_LT(worst, 1e-6);
}

TEST_F(S175Export, ItsNetcdfFileReadsBackAsTheSameDatabase) {
  // seastrip's rao netCDF (Capytaine's layout, exp(-i omega t)) gives the WAMIT files' database.
  const auto path = *directory_ / "s175.nc";
  io::write_netcdf(path, io::rao_dataset(*native_));
  const auto nc = io::read_hydrodynamic_database(path, 1.0, 1.0, 1.0);  // rho and g from the file
  const auto wamit = read();
  EXPECT_EQ(nc.format, "seastrip netCDF");
  EXPECT_EQ(nc.water_density, native_->water_density);
  ASSERT_EQ(nc.omegas.size(), wamit.omegas.size());
  ASSERT_EQ(nc.headings_deg.size(), wamit.headings_deg.size());
  for (std::size_t w = 0; w < nc.omegas.size(); ++w) {
    EXPECT_LT((nc.added_mass[w] - wamit.added_mass[w]).cwiseAbs().maxCoeff(), 1e-8 * largest(wamit.added_mass[w]));
    EXPECT_LT((nc.damping[w] - wamit.damping[w]).cwiseAbs().maxCoeff(), 1e-8 * largest(wamit.damping[w]));
    for (std::size_t h = 0; h < nc.headings_deg.size(); ++h) {
      const auto& x = wamit.excitation[wamit.index(w, h)];
      EXPECT_LT((nc.excitation[nc.index(w, h)] - x).cwiseAbs().maxCoeff(), 1e-8 * x.cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT((*nc.inertia_matrix - native_->mass_matrix).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((*nc.hydrostatic_stiffness - native_->restoring).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(NetcdfDatabase, ADatabaseAtForwardSpeedIsRefused) {
  auto s = s175();
  s.conditions.froude_numbers = {0.2};
  s.conditions.omegas = {0.5};
  s.conditions.headings_deg = {180.0};
  const auto dir = scratch("speed_nc");
  io::write_netcdf(dir / "fn02.nc", io::rao_dataset(scenario::raos(s)));
  try {
    (void)io::read_netcdf_database(dir / "fn02.nc");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.issues().front().to_string().find("zero forward speed"), std::string::npos) << e.issues().front().to_string();
  }
  std::filesystem::remove_all(dir);
}

// Found by fuzzing: a netCDF classic header whose variable count (10^9) cannot fit the file made
// the netCDF-C library allocate 8 GB before failing. The counts are now checked against the file.
TEST(NetcdfDatabase, AHeaderWhoseCountsExceedTheFileIsRefusedBeforeTheLibraryAllocates) {
  const auto path = scratch("lying_header") / "header.nc";
  // CDF-1: magic, numrecs 0, one dimension "omega" of 6, no attributes, then 10^9 variables.
  const unsigned char header[] = {'C', 'D', 'F', 1,   0, 0, 0, 0,   0, 0, 0, 0x0A, 0, 0, 0, 1,   0, 0, 0, 5,
                                  'o', 'm', 'e', 'g', 'a', 0, 0, 0, 0, 0, 0, 6,    0, 0, 0, 0,   0, 0, 0, 0,
                                  0, 0, 0, 0x0B, 0x3B, 0x9A, 0xCA, 0x00};
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(header), sizeof(header));
    out << std::string(64, '\0');
  }
  try {
    (void)io::read_netcdf_database(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.issues().front().to_string().find("variable count 1000000000 exceeds the file"), std::string::npos)
        << e.issues().front().to_string();
  }
}

// Found by fuzzing: a NaN heading made the sort of the headings run forever; it is refused first.
TEST(NetcdfDatabase, ANonFiniteHeadingIsRefusedBeforeSorting) {
  try {
    (void)io::read_netcdf_database(std::string(SEASTRIP_SOURCE_DIR) + "/tests/data/fuzz-regressions/netcdf_nan_wave_direction.nc");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.issues().front().to_string().find("wave_direction"), std::string::npos) << e.issues().front().to_string();
  }
}

// Found by fuzzing: a coordinate with more values than a variable's dimension of that name made
// the reader index past the variable's values; it is an input error naming the variable.
TEST(NetcdfDatabase, ACoordinateBeyondAVariablesDimensionIsRefused) {
  try {
    (void)io::read_netcdf_database(std::string(SEASTRIP_SOURCE_DIR) + "/tests/data/fuzz-regressions/netcdf_coordinate_beyond_variable.nc");
    FAIL() << "no error";
  } catch (const InputError& e) {
    std::string all;
    for (const auto& issue : e.issues()) all += issue.to_string() + "\n";
    EXPECT_NE(all.find("out of range"), std::string::npos) << all;
  }
}

// Found by fuzzing (CI): a classic file's dimension lengths and record count are the header's
// word, not the file's bytes. A 1,297-byte file declaring 620,756,998 dof names made the reader
// allocate 3.1 GB for them (an out-of-memory); the values a file can hold are now checked before
// anything is allocated. The second file claims 2^31 - 1 records of the names in 374 bytes.
TEST(NetcdfDatabase, AVariableLargerThanTheFileIsRefusedBeforeAllocation) {
  const std::string folder = std::string(SEASTRIP_SOURCE_DIR) + "/tests/data/fuzz-regressions/";
  for (const auto& [file, shape, bytes] : {std::tuple{"netcdf_dimension_beyond_file.nc", "620756998 x 5 values", "1297"},
                                           std::tuple{"netcdf_record_count_beyond_file.nc", "2147483647 x 5 values", "374"}}) {
    try {
      (void)io::read_netcdf_database(folder + file);
      ADD_FAILURE() << file << ": no error";
    } catch (const InputError& e) {
      const std::string message = e.issues().front().to_string();
      EXPECT_NE(message.find("radiating_dof"), std::string::npos) << message;
      EXPECT_NE(message.find(shape), std::string::npos) << message;
      EXPECT_NE(message.find(fmt::format("a file of {} bytes cannot hold", bytes)), std::string::npos) << message;
    }
  }
}

TEST(WamitFiles, TheNonDimensionalFormsAreTheManuals) {
  // One row of each kind with ulen L = 2, rho = 1000, g = 10 (WAMIT manual, numeric output):
  // A = Abar rho L^k, B = Bbar rho omega L^k (k = 3, 4, 5), X = Xbar rho g L^m (m = 2, 3),
  // C = Cbar rho g L^k (k = 2, 3, 4).
  const double period = 2.0 * 3.141592653589793;  // omega = 1
  std::string one;
  for (int k = 1; k <= 6; ++k) one += fmt::format("{} {} {} 1.0 1.0\n", period, k, k);
  one += fmt::format("{} 3 5 1.0 1.0\n{} 5 5 2.0\n", period, 0.0);
  for (int k : {1, 2, 3, 4, 6}) one += fmt::format("0.0 {} {} 1.0\n", k, k);
  std::string three;
  for (int k = 1; k <= 6; ++k) three += fmt::format("{} 180.0 {} 1.0 90.0 0.0 1.0\n", period, k);
  io::WamitTexts texts;
  texts.radiation = io::WamitText{one, "t.1"};
  texts.excitation = io::WamitText{three, "t.3"};
  texts.hydrostatics = io::WamitText{"3 3 1.0\n3 5 1.0\n5 5 1.0\n", "t.hst"};
  const auto d = io::parse_wamit_database(texts, 2.0, 1000.0, 10.0);
  EXPECT_DOUBLE_EQ(d.omegas.front(), 1.0);
  EXPECT_DOUBLE_EQ(d.added_mass[0](2, 2), 1000.0 * 8.0);
  EXPECT_DOUBLE_EQ(d.added_mass[0](2, 4), 1000.0 * 16.0);
  EXPECT_DOUBLE_EQ(d.added_mass[0](4, 4), 1000.0 * 32.0);
  EXPECT_DOUBLE_EQ(d.damping[0](2, 4), 1000.0 * 16.0 * 1.0);
  EXPECT_DOUBLE_EQ((*d.infinite_frequency_added_mass)(4, 4), 2.0 * 1000.0 * 32.0);
  EXPECT_DOUBLE_EQ(d.excitation[0](2).imag(), 1000.0 * 10.0 * 4.0);
  EXPECT_DOUBLE_EQ(d.excitation[0](4).imag(), 1000.0 * 10.0 * 8.0);
  EXPECT_DOUBLE_EQ((*d.hydrostatic_stiffness)(2, 2), 1000.0 * 10.0 * 4.0);
  EXPECT_DOUBLE_EQ((*d.hydrostatic_stiffness)(2, 4), 1000.0 * 10.0 * 8.0);
  EXPECT_DOUBLE_EQ((*d.hydrostatic_stiffness)(4, 4), 1000.0 * 10.0 * 16.0);
}

// Every issue of parsing `one` (.1) and `three` (.3), one per line.
std::string problems_of(const std::string& one, const std::string& three) {
  io::WamitTexts texts;
  texts.radiation = io::WamitText{one, "bad.1"};
  texts.excitation = io::WamitText{three, "bad.3"};
  try {
    (void)io::parse_wamit_database(texts, 1.0, 1025.0, 9.81);
  } catch (const InputError& e) {
    std::string all;
    for (const auto& issue : e.issues()) all += issue.to_string() + "\n";
    return all;
  }
  return {};
}

// A valid two-period, two-heading database; tests break one thing at a time.
std::string good_one(double first = 10.0, double second = 5.0) {
  std::string s;
  for (double p : {first, second}) {
    for (int k = 1; k <= 6; ++k) s += fmt::format("{} {} {} 1.0 0.5\n", p, k, k);
  }
  return s;
}
std::string good_three() {
  std::string s;
  for (double p : {10.0, 5.0}) {
    for (double b : {0.0, 90.0}) {
      for (int k = 1; k <= 6; ++k) s += fmt::format("{} {} {} 1.0 0.0 1.0 0.0\n", p, b, k);
    }
  }
  return s;
}

TEST(WamitFiles, AValidDatabaseParses) { EXPECT_EQ(problems_of(good_one(), good_three()), ""); }

TEST(WamitFiles, MalformedRowsAreRefusedWithTheirLine) {
  auto one = good_one();
  one += "5.0 3 3 oops 1.0\n";       // line 13: not a number
  one += "5.0 3\n";                  // line 14: too few fields
  one += "5.0 7 7 1.0 1.0\n";        // line 15: mode 7 (a second body)
  const auto all = problems_of(one, good_three());
  EXPECT_NE(all.find("bad.1:13:"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.1:14:"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.1:15:"), std::string::npos) << all;
  EXPECT_NE(all.find("modes beyond 6"), std::string::npos) << all;
}

TEST(WamitFiles, DuplicatesMissingModesAndBrokenPeriodOrderAreRefused) {
  auto duplicate = good_one() + "5.0 2 2 1.0 0.5\n";
  EXPECT_NE(problems_of(duplicate, good_three()).find("duplicate entry"), std::string::npos);
  std::string missing_roll;
  for (double p : {10.0, 5.0}) {
    for (int k : {1, 2, 3, 5, 6}) missing_roll += fmt::format("{} {} {} 1.0 0.5\n", p, k, k);
  }
  EXPECT_NE(problems_of(missing_roll, good_three()).find("no diagonal entry for mode 4"), std::string::npos);
  const auto non_monotonic = good_one() + good_one(7.0, 8.0);  // 10, 5, then 7, 8
  EXPECT_NE(problems_of(non_monotonic, good_three()).find("monotonic"), std::string::npos) << problems_of(non_monotonic, good_three());
  const auto split = good_one() + "10.0 1 2 0.1 0.1\n";  // period 10 again after 5
  EXPECT_NE(problems_of(split, good_three()).find("not together"), std::string::npos);
}

TEST(WamitFiles, MissingHeadingsMismatchedPeriodsAndInconsistentColumnsAreRefused) {
  std::string three = good_three();
  // Drop period 5's rows of heading 90 (the last six lines).
  for (int i = 0; i < 6; ++i) three.erase(three.find_last_of('\n', three.size() - 2) + 1);
  EXPECT_NE(problems_of(good_one(), three).find("no rows for this heading"), std::string::npos) << problems_of(good_one(), three);
  EXPECT_NE(problems_of(good_one(10.0, 4.0), good_three()).find("not in the .1 file"), std::string::npos);
  auto swapped = good_three() + "";
  swapped.replace(swapped.find("1.0 0.0 1.0 0.0"), 15, "1.0 0.0 0.0 1.0");  // |X| phase 0 but Re = 0, Im = 1
  EXPECT_NE(problems_of(good_one(), swapped).find("do not match Re and Im"), std::string::npos);
}

TEST(WamitFiles, TheDatabaseFileMustBeTheDotOneFile) {
  EXPECT_THROW((void)io::read_hydrodynamic_database("body.3", 1.0, 1025.0, 9.81), InputError);
  EXPECT_THROW((void)io::read_hydrodynamic_database("no_such_file.1", 1.0, 1025.0, 9.81), InputError);
}

TEST(WamitFiles, AtSpeedEachSpeedGetsItsFileWithEncounterPeriods) {
  auto s = s175();
  s.conditions.froude_numbers = {0.0, 0.2};
  s.conditions.headings_deg = {180.0};
  s.conditions.omegas = {0.4, 0.6};
  const auto run = scenario::raos(s);
  const auto dir = scratch("speed");
  const auto written = io::write_wamit(dir / "s.3", run, 1.0);
  ASSERT_EQ(written.files.size(), 2u);
  EXPECT_EQ(written.files[0].filename(), "s_U0p00.3");
  EXPECT_EQ(written.files[1].filename(), "s_U8p29.3");  // Fn 0.2: 0.2 sqrt(9.81 * 175) = 8.286 m/s
  std::ifstream in(written.files[1]);
  double period = 0.0;
  in >> period;
  const auto& r = run.results[run.index(1, 0, 0)];  // the longest period (lowest omega_e) comes first
  EXPECT_NEAR(period, 2.0 * 3.141592653589793 / r.encounter_frequency, 1e-6 * period);
  std::filesystem::remove_all(dir);
}

}  // namespace
