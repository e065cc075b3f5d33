// Frequency-domain motions with the equivalent-linear roll damping: the transform of the BEM
// damping to the roll axis, the fixed point of the linearisation, and clear errors.
#include "seastrip/motions2d/beam_sea_motions.hpp"

#include <gtest/gtest.h>

#include "../../support/thesis_sections.hpp"

#include <cmath>

#include "seastrip/core/error.hpp"

namespace {

using namespace seastrip;

constexpr double rho = 1000.0;
constexpr double g = 9.81;

geometry::Section triangle() { return seastrip::testing::thesis_triangle(); }

TEST(BeamSeaMotions, RollDampingAboutAnotherAxis) {
  // b44 about G from the matrix about O equals the BEM's own b44 when it is solved about G.
  const auto section = triangle();
  const Point2 g_point{0.0, -0.04};
  bem2d::SolverOptions about_o;
  about_o.water_density = rho;
  bem2d::SolverOptions about_g = about_o;
  about_g.reference_point = g_point;
  const auto o = bem2d::SectionSolver(section, about_o).solve({6.0, {90.0}, {}, {}});
  const auto at_g = bem2d::SectionSolver(section, about_g).solve({6.0, {90.0}, {}, {}});
  EXPECT_NEAR(motions2d::roll_damping_about(o.damping, {0.0, 0.0}, g_point), at_g.damping(2, 2),
              1e-9 * std::abs(at_g.damping(2, 2)));
}

TEST(BeamSeaMotions, EquivalentLinearAmplitudeIsAFixedPoint) {
  // A sharp-cornered box (Ikeda's model A) near its roll resonance, where eddies matter.
  const auto section = geometry::Section::rectangle(0.28, 0.112);
  bem2d::SolverOptions options;
  options.water_density = rho;
  const bem2d::SectionSolver solver(section, options);
  const auto body = motions2d::SectionBody::freely_floating(solver.section_properties(), rho, -0.03, 0.1);
  const auto model = motions2d::SectionMotionModel::build(section, body, rho, g, {0.0, 0.0});
  motions2d::MotionOptions motion;
  motion.wave_amplitude = 0.01;
  const auto hydro = solver.solve({motions2d::natural_frequencies(solver, model).roll, {90.0}, {}, {}});
  const auto result = motions2d::solve_motions(hydro, 0, model, motion);
  ASSERT_GT(result.roll_amplitude, 0.0);
  EXPECT_GT(result.roll_damping.eddy, 0.0);
  EXPECT_GT(result.roll_damping.friction, 0.0);
  // Re-solving with the damping frozen at phi_a gives phi_a back.
  motions2d::MotionOptions frozen = motion;
  frozen.roll_damping.kind = roll::RollDampingModel::Kind::linear_quadratic;
  frozen.roll_damping.linear = result.roll_damping.viscous();
  const auto check = motions2d::solve_motions(hydro, 0, model, frozen);
  EXPECT_NEAR(check.roll_amplitude, result.roll_amplitude, 1e-7 * result.roll_amplitude);
  EXPECT_LT(result.iterations, motion.max_iterations);
  // Too few iterations is a clear error naming the frequency, not a silently wrong amplitude.
  motions2d::MotionOptions starved = motion;
  starved.max_iterations = 2;
  try {
    (void)motions2d::solve_motions(hydro, 0, model, starved);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find("did not converge at omega = "), std::string::npos) << error.what();
  }
}

TEST(BeamSeaMotions, InvalidOptionsAreReportedTogether) {
  motions2d::MotionOptions motion;
  motion.wave_amplitude = 0.0;
  motion.max_iterations = 0;
  motion.roll_damping.quadratic = -1.0;
  try {
    motion.validate("case.toml");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.issues().size(), 3u);
  }
}

}  // namespace
