// The hydrodynamic database: interpolation exact at its nodes and linear between them, headings
// taken modulo 360, points outside refused, inconsistent databases reported at once.
#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/core/error.hpp"
#include "seastrip/hydrodb/database.hpp"

namespace {

using namespace seastrip;
using hydrodb::Matrix6;
using hydrodb::Vector6c;

// A(omega) = omega * I, B = 2 omega * I, X(omega, beta) = (omega + i beta/100) in every mode:
// linear in both, so linear interpolation must reproduce it anywhere inside.
hydrodb::HydrodynamicDatabase linear_database() {
  hydrodb::HydrodynamicDatabase d;
  d.source = "test database";
  d.omegas = {0.5, 1.0, 2.0};
  d.headings_deg = {0.0, 90.0, 180.0};
  for (double w : d.omegas) {
    d.added_mass.push_back(w * Matrix6::Identity());
    d.damping.push_back(2.0 * w * Matrix6::Identity());
    for (double h : d.headings_deg) d.excitation.push_back(Vector6c::Constant({w, h / 100.0}));
  }
  return d;
}

TEST(HydrodynamicDatabase, InterpolationIsExactAtNodesAndLinearBetween) {
  const auto d = linear_database();
  d.validate();
  for (double w : {0.5, 0.7, 1.0, 1.6, 2.0}) {
    for (double h : {0.0, 45.0, 90.0, 135.0, 180.0}) {
      const auto c = hydrodb::interpolate(d, w, h);
      EXPECT_NEAR(c.added_mass(2, 2), w, 1e-14);
      EXPECT_NEAR(c.damping(4, 4), 2.0 * w, 1e-14);
      EXPECT_NEAR(c.added_mass(2, 3), 0.0, 1e-14);
      EXPECT_NEAR(c.excitation(3).real(), w, 1e-14);
      EXPECT_NEAR(c.excitation(3).imag(), h / 100.0, 1e-14);
    }
  }
}

TEST(HydrodynamicDatabase, HeadingsAreTakenModulo360) {
  const auto d = linear_database();
  EXPECT_NEAR(hydrodb::interpolate(d, 1.0, -180.0).excitation(0).imag(), 1.8, 1e-12);
  EXPECT_NEAR(hydrodb::interpolate(d, 1.0, 450.0).excitation(0).imag(), 0.9, 1e-12);
  EXPECT_TRUE(hydrodb::covers(d, 1.0, 360.0));
  EXPECT_FALSE(hydrodb::covers(d, 1.0, 270.0));
}

TEST(HydrodynamicDatabase, PointsOutsideAreRefusedNotExtrapolated) {
  const auto d = linear_database();
  EXPECT_FALSE(hydrodb::covers(d, 0.4, 90.0));
  EXPECT_FALSE(hydrodb::covers(d, 2.1, 90.0));
  EXPECT_TRUE(hydrodb::covers(d, 2.0 * (1.0 + 1e-12), 90.0));  // round-off at the last frequency
  try {
    (void)hydrodb::interpolate(d, 3.0, 90.0);
    FAIL() << "no error outside the frequencies";
  } catch (const InputError& e) {
    EXPECT_NE(e.issues().front().to_string().find("0.5 to 2 rad/s"), std::string::npos) << e.issues().front().to_string();
  }
  EXPECT_THROW((void)hydrodb::interpolate(d, 1.0, 200.0), InputError);
}

TEST(HydrodynamicDatabase, ValidateReportsEveryInconsistencyAtOnce) {
  auto d = linear_database();
  d.omegas = {1.0, 0.5, 2.0};             // not ascending
  d.damping[1](2, 2) = -1.0;              // negative radiation damping
  d.excitation.pop_back();                // one force short
  d.froude_krylov = d.excitation;         // a part without the other
  d.water_density = 0.0;
  try {
    d.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    std::string all;
    for (const auto& issue : e.issues()) all += issue.to_string() + "\n";
    for (const char* what : {"rho", "ascending", "cannot be negative", "frequencies x headings", "or neither"}) {
      EXPECT_NE(all.find(what), std::string::npos) << what << "\n" << all;
    }
  }
}

}  // namespace
