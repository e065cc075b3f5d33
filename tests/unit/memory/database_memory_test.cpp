// The radiation memory of a hydrodynamic database against a Kramers-Kronig pair known in closed
// form: K33(t) = c e^{-alpha t} (1 - alpha t) = c d/dt (t e^{-alpha t}), whose transform
// c i omega / (alpha + i omega)^2 gives B33(omega) = 2 c alpha omega^2 / (alpha^2 + omega^2)^2 (zero
// at omega = 0, as a floating body's, and ~omega^-2 at high frequency) and
// A33(omega) = A(inf) + c (alpha^2 - omega^2) / (alpha^2 + omega^2)^2. The memory must rebuild both from B and A(inf),
// recover A(inf) by Ogilvie's relation when the file has none, and name a damping entry that
// still grows at the database's last frequency.
#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/memory/database_memory.hpp"

namespace {

using namespace seastrip;

constexpr double c = 4.0e5, alpha = 0.6, a_inf = 2.0e5;

// The transform of K0(t) = c e^{-alpha t} (1 - alpha t) at w: int K0 cos(w t) dt, int K0 sin(w t) dt.
double cosine_part(double w) { return 2.0 * c * alpha * w * w / std::pow(alpha * alpha + w * w, 2); }
double sine_part(double w) { return -c * w * (alpha * alpha - w * w) / std::pow(alpha * alpha + w * w, 2); }

// Heave only, at `count` frequencies from 0.05 to omega_max; K33 = K0(t) cos(beta t) (beta = 0:
// K0 itself), whose B peaks near beta.
hydrodb::HydrodynamicDatabase heave_database(double omega_max, int count, double beta = 0.0) {
  hydrodb::HydrodynamicDatabase d;
  d.source = "closed-form heave database";
  hydrodb::Matrix6 infinite = hydrodb::Matrix6::Zero();
  infinite(2, 2) = a_inf;
  d.infinite_frequency_added_mass = infinite;
  for (int i = 0; i < count; ++i) {
    const double omega = 0.05 + (omega_max - 0.05) * i / (count - 1.0);
    d.omegas.push_back(omega);
    hydrodb::Matrix6 a = hydrodb::Matrix6::Zero(), b = hydrodb::Matrix6::Zero();
    // cos(beta t) cos(omega t) = (cos((omega - beta) t) + cos((omega + beta) t)) / 2, and so for sin.
    b(2, 2) = 0.5 * (cosine_part(omega - beta) + cosine_part(omega + beta));
    a(2, 2) = a_inf - 0.5 * (sine_part(omega - beta) + sine_part(omega + beta)) / omega;  // A - A(inf) = -(1/omega) int K sin
    d.added_mass.push_back(a);
    d.damping.push_back(b);
  }
  return d;
}

memory::DatabaseMemoryOptions options() {
  memory::DatabaseMemoryOptions o;
  o.time_step = 0.02;
  o.length = 10.0;
  return o;
}

TEST(DatabaseMemory, RebuildsTheClosedFormAddedMassAndDampingFromBAndTheFilesAInf) {
  const auto m = memory::database_memory(heave_database(12.0, 400), options());
  EXPECT_TRUE(m.infinite_from_database);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  EXPECT_NEAR(m.kernels.velocity.front()(2, 2), c, 2e-3 * c);  // K(0)
  for (double omega : {0.2, 0.6, 1.5, 4.0}) {
    const double b = cosine_part(omega), a = a_inf - sine_part(omega) / omega;
    EXPECT_NEAR(m.kernels.model_damping(omega)(2, 2), b, 2e-3 * b) << omega;
    // B linear between frequencies 0.03 rad/s apart: A 0.32 % off at 0.2 rad/s, below 0.2 % on a
    // grid four times finer.
    EXPECT_NEAR(m.kernels.model_added_mass(omega)(2, 2), a, 5e-3 * std::abs(a)) << omega;
  }
}

TEST(DatabaseMemory, OgilviesRelationRecoversAInfWhenTheFileHasNone) {
  auto d = heave_database(12.0, 400);
  d.infinite_frequency_added_mass.reset();
  const auto m = memory::database_memory(d, options());
  EXPECT_FALSE(m.infinite_from_database);
  EXPECT_NEAR(m.kernels.infinite.added_mass(2, 2), a_inf, 2e-3 * a_inf);
  // The spread of the per-frequency estimates (largest at the lowest frequency, where the cut
  // of K(t) weighs 1/omega) stays well below the 5 % at which the memory warns.
  EXPECT_LT(m.ogilvie_residual, 0.01);
}

TEST(DatabaseMemory, NamesADampingEntryThatStillGrowsAtTheLastFrequency) {
  // K33 = K0(t) cos(3 t): B33 peaks at 3 rad/s. A database that ends at 2.5 rad/s stops
  // on the rise and is warned of; one to 12 rad/s is not.
  const auto cut = memory::database_memory(heave_database(2.5, 120, 3.0), options());
  ASSERT_EQ(cut.warnings.size(), 1u);
  EXPECT_NE(cut.warnings.front().find("B33 still grow"), std::string::npos) << cut.warnings.front();
  EXPECT_NE(cut.warnings.front().find("2.5 rad/s"), std::string::npos) << cut.warnings.front();
  EXPECT_TRUE(memory::database_memory(heave_database(12.0, 400, 3.0), options()).warnings.empty());
}

}  // namespace
