// The hydro2d command-line contract: columns, files, exit codes and one-line errors.
#include <gtest/gtest.h>

#include "seastrip/scenario/sweep.hpp"

#include "cli_support.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <netcdf.h>

#include <sstream>
#include <string>

#include "seastrip/core/version.hpp"

namespace {

namespace fs = std::filesystem;

using namespace seastrip::testing;

TEST(Hydro2dCli, WritesTheDocumentedColumnsAndInfiniteFrequencyFile) {
  const auto out = scratch("semi.csv");
  const std::string section = std::string(SEASTRIP_SOURCE_DIR) + "/examples/sections/semicircle.csv";
  const auto r = run("hydro2d --section " + section + " --symmetric --omega 0.5:2.0:4 --panels 16 --quiet --out " +
                     out.string() + " --out " + scratch("semi.nc").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto text = read_csv(out);
  const std::string contract = "omega,a22,a24,a42,a33,a44,a23,a34,b22,b24,b42,b33,b44,b23,b34,absF2,absF3,absF4";
  EXPECT_EQ(text.substr(0, contract.size()), contract);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 5);  // header + 4 frequencies
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  while (std::getline(lines, line)) EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
  const auto inf = read_csv(scratch("semi_inf.csv"));
  EXPECT_EQ(inf.substr(0, 15), "a22,a24,a42,a33");
  EXPECT_TRUE(fs::exists(scratch("semi.nc")));
}

std::string netcdf_global_text(const fs::path& path, const char* name) {
  int id = 0;
  if (nc_open(path.c_str(), NC_NOWRITE, &id) != NC_NOERR) return "(cannot open)";
  std::size_t length = 0;
  std::string value;
  if (nc_inq_attlen(id, NC_GLOBAL, name, &length) == NC_NOERR) {
    value.resize(length);
    if (nc_get_att_text(id, NC_GLOBAL, name, value.data()) != NC_NOERR) value = "(unreadable)";
  } else {
    value = "(missing)";
  }
  nc_close(id);
  return value;
}

TEST(Provenance, EveryOutputCarriesTheVersion) {
  const auto out = scratch("provenance.csv");
  const auto nc = scratch("provenance.nc");
  const auto r = run("hydro2d --omega 0.5:0.5:1 --panels 16 --quiet --out " + out.string() + " --out " + nc.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string line = "# " + seastrip::version_string() + "\n";
  EXPECT_EQ(read(out).substr(0, line.size()), line);
  EXPECT_EQ(read(scratch("provenance_inf.csv")).substr(0, line.size()), line);
  EXPECT_EQ(netcdf_global_text(nc, "Conventions"), "CF-1.8");
  EXPECT_EQ(netcdf_global_text(nc, "source"), seastrip::version_string());
  EXPECT_EQ(netcdf_global_text(nc, "history").rfind(seastrip::version_string() + ": hydro2d of ", 0), 0u);
  const auto version = run("--version");
  EXPECT_EQ(version.status, 0);
  // The version string, and whether sweeps can run over MPI ranks.
  EXPECT_EQ(version.output, seastrip::version_string() + (seastrip::scenario::sweep_has_mpi() ? ", with MPI" : "") + "\n");
  EXPECT_NE(std::string(seastrip::git_describe()), "");
}

TEST(Hydro2dCli, EmbeddedExampleEqualsTheBundledFile) {
  const auto embedded = scratch("embedded.csv");
  const auto bundled = scratch("bundled.csv");
  const std::string section = std::string(SEASTRIP_SOURCE_DIR) + "/examples/sections/midship.csv";
  ASSERT_EQ(run("hydro2d --omega 0.5:0.5:1 --panels 16 --quiet --out " + embedded.string()).status, 0);
  ASSERT_EQ(run("hydro2d --section " + section + " --symmetric --omega 0.5:0.5:1 --panels 16 --quiet --out " +
                bundled.string())
                .status,
            0);
  EXPECT_EQ(read_csv(embedded), read_csv(bundled));
}

TEST(Hydro2dCli, CaseFileGivesTheSameResultAsTheFlags) {
  const auto case_path = scratch("case.toml");
  const std::string section = std::string(SEASTRIP_SOURCE_DIR) + "/examples/sections/semicircle.csv";
  std::ofstream(case_path) << "[section]\nfile = \"" << section << "\"\nsymmetric = true\n"
                           << "[frequencies]\nomega = \"0.5:1.5:3\"\n[numerics]\npanels = 16\n"
                           << "[output]\nfiles = [\"" << scratch("from_case.csv").string() << "\"]\n";
  ASSERT_EQ(run("hydro2d --quiet --case " + case_path.string()).status, 0);
  ASSERT_EQ(run("hydro2d --quiet --section " + section + " --symmetric --omega 0.5:1.5:3 --panels 16 --out " +
                scratch("from_flags.csv").string())
                .status,
            0);
  EXPECT_EQ(read_csv(scratch("from_case.csv")), read_csv(scratch("from_flags.csv")));
  // A flag overrides the case file.
  ASSERT_EQ(run("hydro2d --quiet --case " + case_path.string() + " --omega 0.5:0.5:1 --out " +
                scratch("override.csv").string())
                .status,
            0);
  const auto text = read_csv(scratch("override.csv"));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

TEST(Hydro2dCli, BadInputGivesOneLineErrorsAndNonZeroExit) {
  const auto bad = scratch("bad.csv");
  std::ofstream(bad) << "y,z\n1.0,0.0\n1.0,abc\n0.0,-0.5\n";
  auto r = run("hydro2d --section " + bad.string() + " --symmetric --omega 0.5:1:3 --out " + scratch("x.csv").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find(bad.string() + ":3: field 'z' = 'abc': not a number"), std::string::npos) << r.output;

  r = run("hydro2d --section /does/not/exist.csv --omega 0.5:1:3");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("/does/not/exist.csv"), std::string::npos);

  r = run("hydro2d --omega 0:1:3 --quiet");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--omega: field 'START' = '0': frequencies must be > 0 rad/s"), std::string::npos) << r.output;

  r = run("hydro2d --omega 0.5:1:0 --quiet");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("COUNT must be >= 1"), std::string::npos) << r.output;

  const auto above = scratch("above.csv");
  std::ofstream(above) << "1.0,0.0\n1.0,0.3\n0.0,-0.5\n";
  r = run("hydro2d --section " + above.string() + " --symmetric --quiet");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find(above.string() + ":2:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("below the waterline"), std::string::npos);
}

}  // namespace
