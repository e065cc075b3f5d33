// The ship commands end to end: `seastrip rao` writes the documented long-format CSV (issue 4),
// `seastrip sea` the statistics, `seastrip hydrostatics` the GZ curve; bad cases list every error.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/io/ship_case.hpp"

namespace {

using seastrip::testing::read;
using seastrip::testing::read_csv;
using seastrip::testing::run;
using seastrip::testing::scratch;

const std::string examples = SEASTRIP_SOURCE_DIR "/examples/";

// Every issue (one per line) of a ship case that must be rejected; fails the test if it is not.
std::string issues_of(const std::string& text, const std::string& source) {
  try {
    (void)seastrip::io::parse_ship_case(text, source, ".");
  } catch (const seastrip::InputError& error) {
    std::string all;
    for (const auto& issue : error.issues()) all += issue.to_string() + "\n";
    return all;
  }
  ADD_FAILURE() << source << ": expected InputError";
  return {};
}

TEST(RaoCli, WritesOneRowPerSpeedHeadingAndFrequencyWithTheIssueColumns) {
  const auto csv = scratch("wigley_rao.csv");
  const auto nc = scratch("wigley_rao.nc");
  const auto r = run(fmt::format("rao {}wigley-iii/wigley3.toml --quiet --out {} --out {}", examples, csv.string(), nc.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string text = read_csv(csv);
  EXPECT_EQ(text.rfind("froude,speed,heading_deg,omega,omega_e,heave_amp,heave_phase_deg,pitch_amp,pitch_phase_deg,"
                       "sway_amp,sway_phase_deg,roll_amp,roll_phase_deg,yaw_amp,yaw_phase_deg,",
                       0),
            0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 2 * 26);  // 2 speeds x 1 heading x 26 wave lengths
  EXPECT_TRUE(std::filesystem::exists(nc));
}

// [[pressure_points]]: a point without its station's x is refused with its line by the reader;
// names that cannot be column names, or repeat, by the scenario's checks, all at once.
TEST(ShipCase, PressurePointsWithoutXOrWithBadNamesAreReported) {
  const std::string hull = "[hull]\ngenerator = \"wigley\"\nmodel = \"III\"\n[loading]\ndraft = 0.1875\nkg = 0.12\n";
  const auto missing_x = issues_of(hull + "[[pressure_points]]\nname = \"keel\"\ngirth = 0.0\n", "no_x.toml");
  EXPECT_NE(missing_x.find("no_x.toml:7"), std::string::npos) << missing_x;  // the entry's [[pressure_points]] line
  EXPECT_NE(missing_x.find("pressure_points[1].x"), std::string::npos) << missing_x;
  const auto names = issues_of(
      hull + "[[pressure_points]]\nname = \"a b\"\nx = 0.0\ngirth = 0.0\n[[pressure_points]]\nname = \"k\"\nx = 0.0\ngirth = 0.0\n"
             "[[pressure_points]]\nname = \"k\"\nx = 1e9\ngirth = 0.0\n",
      "names.toml");
  EXPECT_NE(names.find("names.toml:8: field 'pressure_points[1].name'"), std::string::npos) << names;
  EXPECT_NE(names.find("another [[pressure_points]] entry has this name"), std::string::npos) << names;
  EXPECT_NE(names.find("must be finite and within"), std::string::npos) << names;
}

// [[pressure_points]] give two columns each; --hull-pressures writes every panel's pressure as
// netCDF (the values are checked in tests/unit/strip/hull_pressure_test.cpp) and must end in .nc.
TEST(RaoCli, WritesThePressuresOfThePointsAndOfEveryHullPanel) {
  const auto csv = scratch("s175_pressure_rao.csv");
  const auto panels = scratch("s175_panels.nc");
  const auto r = run(fmt::format("rao {}s175/s175.toml --quiet --out {} --hull-pressures {}", examples, csv.string(), panels.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string header = read_csv(csv).substr(0, read_csv(csv).find('\n'));
  EXPECT_NE(header.find(",added_resistance_reflection,drift_force_y_reflection,drift_moment_z_reflection,"
                        "drift_force_y_beam_sea,drift_moment_z_beam_sea,keel_midship_pressure_amp,keel_midship_pressure_phase_deg,"
                        "bilge_port_pressure_amp,bilge_port_pressure_phase_deg,bow_starboard_pressure_amp,"
                        "bow_starboard_pressure_phase_deg"),
            std::string::npos)
      << header;
  EXPECT_GT(std::filesystem::file_size(panels), 0u);
  const auto refused = run(fmt::format("rao {}s175/s175.toml --quiet --out {} --hull-pressures {}", examples, csv.string(),
                                       scratch("panels.csv").string()));
  EXPECT_NE(refused.status, 0);
  EXPECT_NE(refused.output.find("--hull-pressures"), std::string::npos) << refused.output;
}

TEST(SeaCli, WritesStatisticsAndSpectra) {
  const std::string case_text = R"(
[hull]
generator = "wigley"
model = "IV"
stations = 21
[loading]
draft = 0.1875
kg = 0.15
pitch_gyradius = 0.75
[numerics]
panels = 12
[environment]
rho = 1000.0
[[sea_states]]
name = "oblique"
hs = 0.05
tp = 1.6
heading_deg = 150.0
spreading = 1.0
directions = 5
froude_number = 0.1
)";
  const auto case_path = scratch("sea.toml");
  std::ofstream(case_path) << case_text;
  const auto out = scratch("sea.csv");
  const auto r = run(fmt::format("sea {} --quiet --out {}", case_path.string(), out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string text = read_csv(out);
  EXPECT_NE(text.find("oblique,jonswap,0.05,1.6,150,1,"), std::string::npos);
  EXPECT_NE(text.find(",heave,m,"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(scratch("sea_spectra.csv")));
}

TEST(HydrostaticsCli, PrintsTheTableAndWritesTheGzCurve) {
  const auto out = scratch("gz.csv");
  const auto r = run(fmt::format("hydrostatics {}s175/s175.toml --heel 0:30:4 --out {}", examples, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("block coefficient Cb"), std::string::npos);
  const std::string gz = read_csv(out);
  EXPECT_EQ(std::count(gz.begin(), gz.end(), '\n'), 5);
}

TEST(ShipCase, EveryProblemIsReportedWithItsLine) {
  const std::string text = R"(
[hull]
generator = "wigley"
model = "V"
[loading]
draft = -1.0
kg = 0.1
gm = 0.02
[conditions]
froude_numbers = [-0.1]
colour = "red"
[numerics]
excitation = "guess"
[[sea_states]]
name = "a"
hs = 2.0
tp = 8.0
[[sea_states]]
name = "a"
hs = -2.0
tp = 8.0
)";
  const std::string all = issues_of(text, "bad.toml");
  // The scenario's rules (validate) get the line of the key they name, in the right entry.
  EXPECT_NE(all.find("bad.toml:20: field 'sea_states[2].hs' = '-2'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.toml:19: field 'sea_states[2].name' = 'a': another [[sea_states]] entry"), std::string::npos) << all;
  EXPECT_NE(all.find("model"), std::string::npos) << all;
  EXPECT_NE(all.find("give kg or gm, not both"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.toml:10"), std::string::npos) << all;  // froude_numbers < 0
  EXPECT_NE(all.find("conditions.colour"), std::string::npos) << all;
  EXPECT_NE(all.find("numerics.excitation"), std::string::npos) << all;
  const auto r = run("rao /nonexistent/case.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("cannot open the case file"), std::string::npos);
}

}  // namespace

namespace {

// A Wigley III in regular waves at Fn 0.2, non-linear, 10 s: a simulation of a second or so.
std::filesystem::path small_simulation_case(const std::string& name) {
  const auto path = scratch(name);
  std::ofstream(path) << R"(
[hull]
generator = "wigley"
model = "III"
stations = 15
[loading]
draft = 0.1875
kg = 0.12
pitch_gyradius = 0.75
[numerics]
panels = 12
[environment]
rho = 1000.0
[simulation]
froude_number = 0.2
force_model = "nonlinear-hydrostatics+fk"
wave = "regular"
wave_length_ratio = 1.25
wave_amplitude = 0.01
duration = 10.0
memory_frequencies = 32
[loads]
cuts = [{ name = "midship", x = 0.0 }]
)";
  return path;
}

TEST(SimulateCli, WritesTheTimeSeriesColumnsAndTheSummary) {
  const auto case_path = small_simulation_case("simulate.toml");
  const auto out = scratch("ts.csv");
  const auto nc = scratch("ts.nc");
  const auto r = run(fmt::format("simulate {} --quiet --out {} --out {}", case_path.string(), out.string(), nc.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string text = read_csv(out);
  EXPECT_EQ(text.rfind("t,zeta,surge,sway,heave,roll,pitch,yaw,midship_shear,midship_moment\n", 0), 0u);
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 900);  // dt = T_e/100 over 10 s
  const std::string summary = read_csv(scratch("ts_summary.csv"));
  EXPECT_EQ(summary.rfind("quantity,unit,mean,positive_mean,negative_mean", 0), 0u);
  EXPECT_NE(summary.find("\nheave,m,"), std::string::npos);
  EXPECT_NE(summary.find("\nmidship_moment,N m,"), std::string::npos);
  const std::string peaks = read_csv(scratch("ts_peaks.csv"));
  EXPECT_EQ(peaks.rfind("quantity,cycle,positive_peak,negative_peak\n", 0), 0u);
  EXPECT_NE(peaks.find("\nheave,1,"), std::string::npos) << peaks.substr(0, 200);
  EXPECT_TRUE(std::filesystem::exists(nc));
  EXPECT_EQ(read(nc).rfind("\x89HDF", 0), 0u);  // netCDF-4 (HDF5) signature
}

// --cache DIR: the second run of the case above reads every section's radiation data and the
// components' exciting forces, and writes the same record to the byte (its exact transforms are tested in radiation_cache_test.cpp).
TEST(SimulateCli, ASecondRunWithTheCacheSolvesNoSectionAndWritesTheSameRecord) {
  const auto case_path = small_simulation_case("simulate_cached.toml");
  const auto cache = scratch("simulate_cache");
  std::filesystem::remove_all(cache);
  const auto first = run(fmt::format("simulate {} --out {} --cache {}", case_path.string(), scratch("cached1.csv").string(), cache.string()));
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_NE(first.output.find("0 sections read from the cache"), std::string::npos) << first.output;
  const auto second = run(fmt::format("simulate {} --out {} --cache {}", case_path.string(), scratch("cached2.csv").string(), cache.string()));
  ASSERT_EQ(second.status, 0) << second.output;
  EXPECT_NE(second.output.find(", 0 solved"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("wave components' exciting forces: read from the cache"), std::string::npos) << second.output;
  EXPECT_EQ(read_csv(scratch("cached1.csv")), read_csv(scratch("cached2.csv")));
  // Beside the sections' files, one of the wave components' exciting forces, which the second run read.
  std::size_t sections = 0, forces = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cache)) {
    const auto name = entry.path().filename().string();
    sections += name.rfind("section_", 0) == 0;
    forces += name.rfind("strip_", 0) == 0;
  }
  EXPECT_GT(sections, 0u);
  EXPECT_EQ(forces, 1u);
}

// rao and sea --cache DIR: the second run reads the strip hydrodynamics and writes the same files
// to the byte (the store's round trip is tested in strip_hydrodynamics_cache_test.cpp).
TEST(RaoCli, ASecondRunWithTheCacheReadsTheHydrodynamicsAndWritesTheSameFiles) {
  const auto cache = scratch("rao_sea_cache");
  std::filesystem::remove_all(cache);
  for (const std::string command : {"rao", "sea"}) {
    const auto out = [&](int n) { return scratch(fmt::format("cached_{}{}.csv", command, n)); };
    const auto first = run(fmt::format("{} {}s175/s175.toml --out {} --cache {}", command, examples, out(1).string(), cache.string()));
    ASSERT_EQ(first.status, 0) << first.output;
    EXPECT_NE(first.output.find("section hydrodynamics: solved, and saved in the cache"), std::string::npos) << first.output;
    const auto second = run(fmt::format("{} {}s175/s175.toml --out {} --cache {}", command, examples, out(2).string(), cache.string()));
    ASSERT_EQ(second.status, 0) << second.output;
    EXPECT_NE(second.output.find("section hydrodynamics: read from the cache"), std::string::npos) << second.output;
    EXPECT_EQ(read_csv(out(1)), read_csv(out(2))) << command;
  }
}

TEST(SimulateCli, MissingSimulationTableAndBadKeysAreReported) {
  const auto r = run(fmt::format("simulate {}wigley-iii/wigley3.toml --quiet", examples));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("[simulation]"), std::string::npos) << r.output;
  const std::string text = R"(
[hull]
generator = "wigley"
model = "III"
[loading]
draft = 0.1875
kg = 0.12
[simulation]
force_model = "wild"
integrator = "euler"
wave = "regular"
duration = -1.0
)";
  const std::string all = issues_of(text, "sim.toml");
  EXPECT_NE(all.find("simulation.force_model"), std::string::npos) << all;
  EXPECT_NE(all.find("simulation.integrator"), std::string::npos) << all;
  EXPECT_NE(all.find("simulation.duration"), std::string::npos) << all;
  EXPECT_NE(all.find("wave_omega"), std::string::npos) << all;
}

TEST(ShipCaseLoads, BadCutsAndMassTablesAreReportedTogether) {
  const std::string text = R"(
[hull]
generator = "wigley"
model = "III"
[loading]
draft = 0.1875
kg = 0.12
[loads]
cuts = [{ name = "mid ship", x = 0.0 }, { name = "fwd" }]
mass_x = [0.0, 1.0]
mass_per_length = [1.0]
)";
  const std::string all = issues_of(text, "loads.toml");
  EXPECT_NE(all.find("loads.cuts[1].name"), std::string::npos) << all;
  EXPECT_NE(all.find("loads.cuts[2].x"), std::string::npos) << all;
  EXPECT_NE(all.find("same length"), std::string::npos) << all;
  const auto d = seastrip::io::parse_mass_distribution_csv("x,mass_per_length\n-1.5, 10\n# comment\n1.5,30\n", "m.csv");
  EXPECT_NEAR(d.mass(), 60.0, 1e-12);
  try {
    (void)seastrip::io::parse_mass_distribution_csv("x,m\n0,1\n1,abc\n", "m.csv");
    FAIL() << "expected InputError";
  } catch (const seastrip::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("m.csv:3"), std::string::npos) << error.what();
  }
}

}  // namespace
