// The labelled layout of results (io/dataset.hpp): Capytaine's index order and time convention,
// and a netCDF file that holds exactly the dataset.
#include "seastrip/io/dataset.hpp"
#include "seastrip/io/section_case.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <filesystem>

#include "cli_support.hpp"

namespace {

using namespace seastrip;

scenario::SectionHydrodynamicsResult box_coefficients() {
  scenario::SectionScenario s;
  s.section.points = {{1.0, 0.0}, {1.0, -0.5}, {0.0, -0.5}};
  s.section.symmetric_half = true;
  s.reference_point = {0.0, -0.3};  // off the waterline: the sway-roll couplings are not zero
  s.omegas = {1.5, 3.0};
  s.numerics.panels = 24;
  return scenario::hydrodynamics(s);
}

TEST(Dataset, RadiatingDofFirstAndCapytainesTimeConvention) {
  const auto run = box_coefficients();
  const auto d = io::hydrodynamics_dataset(run);
  d.check();
  const auto& a = d.variable("added_mass");
  ASSERT_EQ(a.dimensions, (std::vector<std::string>{"omega", "radiating_dof", "influenced_dof"}));
  // added_mass[f][radiating j][influenced k] = a_kj (force k due to motion j); roll (2) due to sway (0):
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_EQ(a.real[f * 9 + 0 * 3 + 2], run.results[f].added_mass(2, 0));
    EXPECT_EQ(a.real[f * 9 + 2 * 3 + 0], run.results[f].added_mass(0, 2));
  }
  const auto& f = d.variable("excitation_force");
  ASSERT_TRUE(f.is_complex());
  for (std::size_t i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k) {  // exp(-i omega t): the conjugate of seastrip's exp(+i omega t)
      const auto ours = run.results[i].excitation.front().total(k);
      EXPECT_EQ(f.real[i * 3 + k], ours.real());
      EXPECT_EQ(f.imaginary[i * 3 + k], -ours.imag());
    }
  }
  EXPECT_TRUE(d.variable("rho").scalar_coordinate);
}

// Beam seas: the fixed section's far-field waves and mean drift force are in the dataset, and they
// keep the identities of docs/validation/bem2d.md (energy |R|^2 + |T|^2 = 1 within 0.5 %, far
// field = near field within 2 %) on a box at K T = 0.32 and 0.82, with twice the default panels
// as the validation test gives sharp corners (tests/validation/bem2d_drift_test.cpp).
TEST(Dataset, BeamSeasCarryTheFixedSectionsWavesAndDriftForce) {
  scenario::SectionScenario s;
  s.section.points = {{1.0, 0.0}, {1.0, -0.5}, {0.0, -0.5}};
  s.section.symmetric_half = true;
  s.omegas = {2.5, 4.0};
  s.numerics.panels = 120;
  const auto d = io::hydrodynamics_dataset(scenario::hydrodynamics(s));
  d.check();
  const auto& r = d.variable("reflection_coefficient");
  const auto& t = d.variable("transmission_coefficient");
  const auto& far = d.variable("drift_force_far_field");
  const auto& near = d.variable("drift_force_near_field");
  ASSERT_EQ(far.dimensions, std::vector<std::string>{"omega"});
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_NEAR(r.real[f] * r.real[f] + t.real[f] * t.real[f], 1.0, 5e-3) << f;
    EXPECT_GT(far.real[f], 0.0) << "the waves push the section towards +y";
    EXPECT_NEAR(near.real[f], far.real[f], 0.02 * far.real[f]) << f;
  }
}

// The floating section in beam seas (the triangle cylinder of examples/triangle-cylinder, with
// Ikeda's viscous roll damping): its mean drift force is in the motions2d dataset, between 0 and
// the wall's rho g / 2, and the damping can only lose wave energy, |R|^2 + |T|^2 <= 1.
TEST(Dataset, TheFloatingSectionsDriftForceIsInTheMotionsDataset) {
  auto input = io::read_motions2d_case(SEASTRIP_SOURCE_DIR "/examples/triangle-cylinder/triangle.toml");
  input.scenario.omegas = {4.0, 6.0, 8.0};
  const auto run = scenario::motions(input.scenario);
  const auto d = io::section_motions_dataset(run);
  d.check();
  const auto& drift = d.variable("mean_drift_force");
  const auto& r = d.variable("reflection_coefficient");
  const auto& t = d.variable("transmission_coefficient");
  ASSERT_EQ(drift.dimensions, (std::vector<std::string>{"wave_amplitude", "omega"}));
  const double wall = 0.5 * run.water_density * run.gravity;
  for (std::size_t i = 0; i < drift.real.size(); ++i) {
    EXPECT_GE(drift.real[i], 0.0) << i;
    EXPECT_LE(drift.real[i], wall) << i;
    EXPECT_LE(r.real[i] * r.real[i] + t.real[i] * t.real[i], 1.0 + 1e-9) << i;
  }
}

TEST(Dataset, TheNetcdfFileHoldsTheDataset) {
  const auto d = io::hydrodynamics_dataset(box_coefficients());
  const auto path = seastrip::testing::scratch("dataset.nc");
  io::write_netcdf(path, d);
  int id = 0, var = 0, ndims = 0;
  ASSERT_EQ(nc_open(path.c_str(), NC_NOWRITE, &id), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(id, "excitation_force", &var), NC_NOERR);
  ASSERT_EQ(nc_inq_varndims(id, var, &ndims), NC_NOERR);
  EXPECT_EQ(ndims, 4);  // complex, omega, wave_direction, influenced_dof
  std::vector<double> stored(2 * 2 * 3);
  ASSERT_EQ(nc_get_var_double(id, var, stored.data()), NC_NOERR);
  const auto& f = d.variable("excitation_force");
  for (std::size_t i = 0; i < f.real.size(); ++i) {
    EXPECT_EQ(stored[i], f.real[i]);
    EXPECT_EQ(stored[f.real.size() + i], f.imaginary[i]);
  }
  char* labels[3] = {};
  ASSERT_EQ(nc_inq_varid(id, "radiating_dof", &var), NC_NOERR);
  ASSERT_EQ(nc_get_var_string(id, var, labels), NC_NOERR);
  EXPECT_STREQ(labels[2], "Roll");
  nc_free_string(3, labels);
  nc_close(id);
}

TEST(Dataset, ALayoutWithAMissingOrMisSizedDimensionIsRefused) {
  io::Dataset d;
  d.coordinates.push_back({"omega", {1.0, 2.0}, {}, {}});
  d.variables.push_back({"a", {"omega"}, {1.0}, {}, {}, false});
  EXPECT_THROW(d.check(), std::logic_error);
  d.variables.front() = {"a", {"frequency"}, {1.0, 2.0}, {}, {}, false};
  EXPECT_THROW(d.check(), std::logic_error);
}

}  // namespace
