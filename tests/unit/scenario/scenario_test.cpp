// The scenario layer: validate() reports every problem of a scenario at once, under the case
// key it concerns; the analyses add nothing to the physics modules they call.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/scenario/section.hpp"
#include "seastrip/scenario/ship.hpp"

namespace {

using namespace seastrip;

// Every issue of a scenario's validate(analysis), one per line ("field: rule").
template <class Scenario, class Analysis>
std::string issues_of(const Scenario& s, Analysis analysis) {
  try {
    s.validate(analysis);
  } catch (const InputError& error) {
    std::string all;
    for (const auto& issue : error.issues()) all += issue.field + ": " + issue.rule + "\n";
    return all;
  }
  return {};
}

scenario::SectionScenario box_section() {
  scenario::SectionScenario s;
  s.section.points = {{1.0, 0.0}, {1.0, -0.5}, {0.0, -0.5}};
  s.section.symmetric_half = true;
  s.section.source = "box";
  return s;
}

TEST(SectionScenario, EveryProblemIsReportedAtOnceUnderItsKey) {
  auto s = box_section();
  s.omegas = {0.5, -1.0};
  s.numerics.panels = 3;
  s.environment.water_density = -1.0;
  s.body = scenario::SectionBody{};
  s.body->z_g = -0.1;
  s.body->kg = 0.4;                 // both: ambiguous
  s.body->roll_inertia = 2.0;
  s.roll_damping.model = scenario::SectionRollDampingModel::ikeda_quadratic;  // a time-domain fit
  s.roll_damping.linear = 1.0;      // only with linear-quadratic
  const std::string all = issues_of(s, scenario::SectionAnalysis::motions);
  for (const char* key : {"frequencies.omega", "numerics.panels", "environment.rho", "body.kg", "roll_damping.model",
                          "roll_damping.linear"}) {
    EXPECT_NE(all.find(std::string(key) + ":"), std::string::npos) << key << "\n" << all;
  }
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 6) << all;
  EXPECT_EQ(issues_of(box_section(), scenario::SectionAnalysis::hydrodynamics), "");
  EXPECT_NE(issues_of(box_section(), scenario::SectionAnalysis::motions).find("body:"), std::string::npos);
}

TEST(SectionScenario, ASimulationNeedsItsWavesAndCompatibleModels) {
  auto s = box_section();
  s.body = scenario::SectionBody{};
  s.body->z_g = -0.1;
  s.body->roll_radius_of_gyration = 0.3;
  s.waves.type = scenario::WaveKind::irregular;  // hs, tp missing; Ikeda's amplitude-dependent damping needs regular waves
  s.simulation.emplace().integrator = timedomain::Integrator::adaptive;  // needs the state-space engine
  const std::string all = issues_of(s, scenario::SectionAnalysis::simulation);
  for (const char* key : {"waves.hs", "waves.tp", "roll_damping.model", "simulation.integrator"}) {
    EXPECT_NE(all.find(std::string(key) + ":"), std::string::npos) << key << "\n" << all;
  }
}

TEST(SectionScenario, HydrodynamicsAreTheSolversOwnResults) {
  auto s = box_section();
  s.omegas = {0.8, 2.0};
  s.numerics.panels = 24;
  const auto result = scenario::hydrodynamics(s);
  bem2d::SolverOptions options;
  options.panelling.panel_count = 24;
  const bem2d::SectionSolver solver(geometry::Section(s.section), options);
  const auto direct = solver.solve_all({0.8, 2.0}, {90.0});
  ASSERT_EQ(result.results.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(result.results[i].added_mass, direct[i].added_mass);
    EXPECT_EQ(result.results[i].damping, direct[i].damping);
  }
  EXPECT_EQ(result.infinite_frequency_added_mass, solver.infinite_frequency_added_mass());
}

// environment.water_depth: positive, below the keel; every section analysis runs in it, and the
// scenario's solve is the solver's own in that depth.
TEST(SectionScenario, WaterDepthIsCheckedAgainstTheKeelAndTheAnalysis) {
  auto s = box_section();  // draught 0.5 m
  s.environment.water_depth = 0.4;
  EXPECT_NE(issues_of(s, scenario::SectionAnalysis::hydrodynamics).find("environment.water_depth: the water depth must exceed the section's draught T = 0.5 m"),
            std::string::npos);
  s.environment.water_depth = -1.0;
  EXPECT_NE(issues_of(s, scenario::SectionAnalysis::hydrodynamics).find("environment.water_depth: water depth must be > 0"), std::string::npos);
  s.environment.water_depth = 0.8;
  EXPECT_EQ(issues_of(s, scenario::SectionAnalysis::hydrodynamics), "");
  s.body = scenario::SectionBody{};
  s.body->z_g = -0.1;
  s.body->roll_radius_of_gyration = 0.3;
  s.simulation.emplace().nonlinear_froude_krylov = true;  // the cosh profile over the exact section
  s.simulation->engine = timedomain::RadiationEngine::state_space;  // fitted to 0.3 % in finite depth
  s.waves.amplitudes = {0.01};
  s.waves.omega = 3.0;
  EXPECT_EQ(issues_of(s, scenario::SectionAnalysis::simulation), "");
  s.simulation.reset();
  s.omegas = {1.5};
  const auto result = scenario::hydrodynamics(s);
  EXPECT_EQ(result.water_depth, 0.8);
  bem2d::SolverOptions options;
  options.water_depth = 0.8;
  const auto direct = bem2d::SectionSolver(geometry::Section(s.section), options).solve({1.5, {90.0}, {}, {}});
  EXPECT_EQ(result.results.front().added_mass, direct.added_mass);
  EXPECT_EQ(result.results.front().water_depth, 0.8);
}

scenario::ShipScenario wigley() {
  scenario::ShipScenario s;
  s.hull.offsets = geometry::Hull::wigley_model("III", 21).input();
  s.loading.draft = 0.1875;
  s.loading.kg = 0.12;
  s.environment.water_density = 1000.0;
  return s;
}

// In finite depth the ship's time domain runs at zero speed with any force model (the exact-
// surface Froude-Krylov pressure with its cosh profile) and either engine; speed is refused under
// its key.
TEST(ShipScenario, FiniteDepthSimulationRefusesWhatIsDeepWaterOnly) {
  auto s = wigley();
  s.environment.water_depth = 0.15;  // above the keel (0.1875 m)
  EXPECT_NE(issues_of(s, scenario::ShipAnalysis::raos).find("environment.water_depth:"), std::string::npos);
  s.environment.water_depth = 0.3;
  EXPECT_EQ(issues_of(s, scenario::ShipAnalysis::raos), "");
  auto& sim = s.simulation.emplace();
  sim.wave_length_ratio = 1.0;
  sim.duration = 10.0;
  sim.froude_number = 0.2;
  sim.engine = timedomain::RadiationEngine::state_space;  // the force model is the default, with exact-surface FK
  const std::string all = issues_of(s, scenario::ShipAnalysis::simulation);
  EXPECT_NE(all.find("simulation.froude_number:"), std::string::npos) << all;
  EXPECT_EQ(all.find("simulation.force_model"), std::string::npos) << all;  // the FK pressure has its cosh profile
  EXPECT_EQ(all.find("simulation.engine"), std::string::npos) << all;       // the fit, validated at Fn 0
  sim.froude_number = 0.0;
  EXPECT_EQ(issues_of(s, scenario::ShipAnalysis::simulation), "");
  sim.engine = timedomain::RadiationEngine::convolution;
  sim.force_model = timedomain::ShipForceModel::nonlinear_hydrostatics;
  EXPECT_EQ(issues_of(s, scenario::ShipAnalysis::simulation), "");
}

// The adaptive integrator leaves the step grid the convolutions' histories live on: refused with
// the convolution engine and with [loads] before the sections' memory is built, accepted with the
// state-space engine alone.
TEST(ShipScenario, TheAdaptiveIntegratorNeedsTheStateSpaceMemoryAndNoLoads) {
  auto s = wigley();
  auto& sim = s.simulation.emplace();
  sim.wave_length_ratio = 1.0;
  sim.duration = 10.0;
  sim.integrator = timedomain::Integrator::adaptive;
  EXPECT_NE(issues_of(s, scenario::ShipAnalysis::simulation).find("simulation.integrator:"), std::string::npos);
  sim.engine = timedomain::RadiationEngine::state_space;
  EXPECT_EQ(issues_of(s, scenario::ShipAnalysis::simulation), "");
  s.loads.emplace().cuts = {{"midship", 0.0}};
  const std::string with_loads = issues_of(s, scenario::ShipAnalysis::simulation);
  EXPECT_NE(with_loads.find("simulation.integrator:"), std::string::npos) << with_loads;
  EXPECT_NE(with_loads.find("[loads]"), std::string::npos) << with_loads;
}

TEST(ShipScenario, EveryProblemIsReportedAtOnceUnderItsKey) {
  auto s = wigley();
  s.loading.draft = 0.4;                       // above the deck (depth 1.5 T)
  s.loading.gm = 0.02;                         // as well as kg
  s.conditions.froude_numbers = {0.2};
  s.conditions.speeds = {0.5};                 // both
  s.conditions.wave_length_ratios = {1.0, -2.0};
  s.numerics.panels = 2;
  s.points = {{"bow", {1.5, 0.0, 0.0}}, {"bow", {1.0, 0.0, 0.0}}};  // duplicate name
  scenario::ShipSeaState sea;
  sea.name = "storm";
  sea.hs = -1.0;                               // and no period
  s.sea_states = {sea};
  auto& sim = s.simulation.emplace();
  sim.wave = scenario::WaveKind::irregular;
  sim.sea_state = "calm";                      // names no sea state
  sim.duration = 0.0;
  const std::string all = issues_of(s, scenario::ShipAnalysis::simulation);
  for (const char* key : {"loading.draft", "loading.gm", "conditions.speeds", "conditions.wave_length_ratio",
                          "numerics.panels", "points[2].name", "sea_states[1].hs", "sea_states[1].tp",
                          "simulation.sea_state", "simulation.duration"}) {
    EXPECT_NE(all.find(std::string(key) + ":"), std::string::npos) << key << "\n" << all;
  }
  EXPECT_EQ(issues_of(wigley(), scenario::ShipAnalysis::raos), "");
  EXPECT_NE(issues_of(wigley(), scenario::ShipAnalysis::sea_statistics).find("sea_states:"), std::string::npos);
}

TEST(ShipScenario, DefaultsAreTheDocumentedOnes) {
  const auto s = wigley();
  EXPECT_EQ(s.speeds(), (std::vector<double>{0.0}));
  EXPECT_EQ(s.headings_deg(), (std::vector<double>{180.0}));
  const auto omegas = s.wave_frequencies();  // 40 wave lengths from 0.3 L to 3 L (deep water: omega^2 = 2 pi g / lambda)
  ASSERT_EQ(omegas.size(), 40u);
  EXPECT_NEAR(omegas.front(), std::sqrt(2.0 * pi * 9.81 / (3.0 * 3.0)), 1e-12);
  EXPECT_NEAR(omegas.back(), std::sqrt(2.0 * pi * 9.81 / (0.3 * 3.0)), 1e-12);
  EXPECT_TRUE(std::is_sorted(omegas.begin(), omegas.end()));
  scenario::ShipSeaState by_tz;
  by_tz.name = "tz";
  by_tz.spectrum = waves::SeaSpectrum::Kind::pierson_moskowitz;
  by_tz.hs = 2.0;
  by_tz.tz = 7.0;
  auto with_sea = s;
  with_sea.sea_states = {by_tz};
  // Pierson-Moskowitz: Tp = (1.25 pi)^(1/4) Tz from the spectrum's moments.
  EXPECT_NEAR(with_sea.strip_sea_states().front().spectrum.peak_period, 7.0 * std::pow(1.25 * pi, 0.25), 1e-12);
}

}  // namespace

namespace {

std::string file_text(const std::string& relative) {
  std::ifstream file(std::string(SEASTRIP_SOURCE_DIR) + "/" + relative);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// docs/user-guide.md shows the C++ examples that CI compiles and runs, not a copy that can drift.
TEST(UserGuide, ShowsTheCompiledLibraryExamplesVerbatim) {
  const std::string guide = file_text("docs/user-guide.md");
  for (const char* example : {"hydro2d.cpp", "motions2d.cpp", "simulate2d.cpp", "hydrostatics.cpp", "rao.cpp", "sea.cpp",
                              "simulate.cpp", "s175_loading.hpp"}) {
    const std::string code = file_text(std::string("examples/library/") + example);
    ASSERT_FALSE(code.empty()) << example;
    EXPECT_NE(guide.find("```cpp\n" + code + "```\n"), std::string::npos) << example << " is not in docs/user-guide.md as it is";
  }
}

}  // namespace
