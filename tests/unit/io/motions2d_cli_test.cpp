// The motions2d command-line and case-file contract: columns, the bundled example, one-line
// errors with file, line and key, and whole-body inputs converted to per metre.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "seastrip/core/error.hpp"
#include "seastrip/io/section_case.hpp"

namespace {

namespace fs = std::filesystem;

using namespace seastrip::testing;

const std::string triangle_case = std::string(SEASTRIP_SOURCE_DIR) + "/examples/triangle-cylinder/triangle.toml";

TEST(Motions2dCli, WritesTheDocumentedColumnsForEveryAmplitude) {
  const auto out = scratch("tri.csv");
  const auto r = run("motions2d " + triangle_case + " --quiet --out " + out.string() + " --out " +
                     scratch("tri.nc").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto text = read_csv(out);
  const std::string contract =
      "omega,sway_amp,sway_phase_deg,heave_amp,heave_phase_deg,roll_amp,roll_phase_deg,roll_damping_total";
  EXPECT_EQ(text.substr(0, contract.size()), contract);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 3 * 71);  // 3 amplitudes x 71 frequencies
  EXPECT_TRUE(fs::exists(scratch("tri.nc")));
  // The Ikeda eddy formula's limitation for this V-section is reported, not hidden.
  EXPECT_NE(r.output.find("warning: Ikeda's eddy formula gives C_R"), std::string::npos) << r.output;
}

TEST(Motions2dCli, EmbeddedExampleEqualsTheBundledFile) {
  const auto embedded = scratch("embedded_rao.csv");
  const auto bundled = scratch("bundled_rao.csv");
  ASSERT_EQ(run("motions2d --quiet --out " + embedded.string()).status, 0);
  ASSERT_EQ(run("motions2d " + triangle_case + " --quiet --out " + bundled.string()).status, 0);
  EXPECT_EQ(read_csv(embedded), read_csv(bundled));
}

TEST(Motions2dCase, WholeBodyValuesArePerMetreAndProblemsAreAllReported) {
  const auto path = scratch("bad.toml");
  std::ofstream(path) << "[section]\npoints = [[0.15, 0.0], [0.0, -0.15]]\nsymmetric = true\n"
                      << "[body]\nlength = 2.0\nroll_inertia = -1.0\n"          // line 6: negative
                      << "[waves]\namplitude = [0.01, -0.02]\n"                 // line 8: negative
                      << "[roll_damping]\nmodel = \"ikeda-ish\"\nlinear = 3.0\n"  // lines 10, 11
                      << "[numerics]\ntolerance = 1.0\nspeling = 2\n";          // lines 13, 14
  try {
    (void)seastrip::io::read_motions2d_case(path);
    FAIL() << "expected InputError";
  } catch (const seastrip::InputError& error) {
    std::string all;
    for (const auto& issue : error.issues()) all += issue.to_string() + "\n";
    EXPECT_NE(all.find(":6: field 'body.roll_inertia'"), std::string::npos) << all;
    EXPECT_NE(all.find(":8: field 'waves.amplitude' = '-0.02'"), std::string::npos) << all;
    EXPECT_NE(all.find(":10: field 'roll_damping.model' = 'ikeda-ish'"), std::string::npos) << all;
    EXPECT_NE(all.find(":11: field 'roll_damping.linear'"), std::string::npos) << all;
    EXPECT_NE(all.find(":13: field 'numerics.tolerance'"), std::string::npos) << all;
    EXPECT_NE(all.find(":14: field 'numerics.speling'"), std::string::npos) << all;
    EXPECT_NE(all.find("body.z_g"), std::string::npos) << all;  // missing centre of gravity
    EXPECT_EQ(error.issues().size(), 7u) << all;
  }
  const auto good = scratch("good.toml");
  std::ofstream(good) << "[section]\npoints = [[0.15, 0.0], [0.0, -0.15]]\nsymmetric = true\n"
                      << "[body]\nlength = 2.0\nkg = 0.1\nroll_radius_of_gyration = 0.08\n"
                      << "[roll_damping]\nmodel = \"linear-quadratic\"\nlinear = 3.0\nquadratic = 8.0\n"
                      << "bilge_keel_breadth = 0.01\nbilge_keel_length = 1.0\n";
  const auto c = seastrip::io::read_motions2d_case(good);
  const auto per_metre = seastrip::scenario::section_roll_damping(c.scenario);
  EXPECT_DOUBLE_EQ(per_metre.linear, 1.5);
  EXPECT_DOUBLE_EQ(per_metre.quadratic, 4.0);
  EXPECT_DOUBLE_EQ(per_metre.bilge_keels.length_fraction, 0.5);
  EXPECT_DOUBLE_EQ(*c.scenario.body->kg, 0.1);
}

TEST(Motions2dCli, UnstableBodyAndBadOutputAreClearErrors) {
  const auto path = scratch("unstable.toml");
  std::ofstream(path) << "[section]\npoints = [[0.15, 0.0], [0.0, -0.15]]\nsymmetric = true\n"
                      << "[body]\nz_g = 0.2\nroll_radius_of_gyration = 0.08\n";
  const auto r = run("motions2d " + path.string() + " --quiet --out " + scratch("u.csv").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("GM = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unstable in roll"), std::string::npos) << r.output;
  const auto bad_out = run("motions2d " + triangle_case + " --quiet --out result.txt");
  EXPECT_EQ(bad_out.status, 2) << bad_out.output;
  EXPECT_NE(bad_out.output.find("must end in .csv or .nc"), std::string::npos) << bad_out.output;
}

}  // namespace

namespace {

using namespace seastrip::testing;

TEST(Simulate2dCli, WritesTheTimeSeriesAndSummary) {
  const auto case_path = scratch("sim.toml");
  std::ofstream(case_path) << "[section]\npoints = [[0.1465, 0.0], [0.0, -0.1465]]\nsymmetric = true\n"
                           << "[body]\nz_g = -0.04\nroll_radius_of_gyration = 0.15\n"
                           << "[waves]\namplitude = 0.01\nomega = 6.0\n"
                           << "[simulation]\nduration = 6.0\nrestoring = \"nonlinear\"\n[environment]\nrho = 1000.0\n";
  const auto out = scratch("ts.csv");
  const auto r = run("simulate2d " + case_path.string() + " --quiet --out " + out.string() + " --out " +
                     scratch("ts.nc").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto text = read_csv(out);
  EXPECT_EQ(text.substr(0, 22), "t,zeta,sway,heave,roll");
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 300);
  EXPECT_EQ(read_csv(scratch("ts_summary.csv")).substr(0, 18), "quantity,unit,posi");
  EXPECT_TRUE(std::filesystem::exists(scratch("ts.nc")));
}

TEST(Simulate2dCli, IncompatibleOptionsAreReportedTogether) {
  const auto case_path = scratch("bad_sim.toml");
  std::ofstream(case_path) << "[section]\npoints = [[0.1465, 0.0], [0.0, -0.1465]]\nsymmetric = true\n"
                           << "[body]\nz_g = -0.04\nroll_radius_of_gyration = 0.15\n"
                           << "[waves]\ntype = \"irregular\"\nhs = 0.04\n"            // tp missing
                           << "[roll_damping]\nmodel = \"ikeda\"\n"                   // needs regular waves
                           << "[simulation]\nintegrator = \"adaptive\"\nengine = \"warp\"\n";  // lines 13, 14
  const auto r = run("simulate2d " + case_path.string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("waves.tp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ikeda-quadratic"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(":14: field 'simulation.engine' = 'warp'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("state-space radiation engine"), std::string::npos) << r.output;
}

}  // namespace
