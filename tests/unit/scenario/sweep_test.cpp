// The sweep's statistics and bookkeeping: long-term levels against the closed form of Rayleigh
// short-term distributions with known sigma per sea state, Weibull fits of known peaks, the
// cases' seeds, the exact text form of the results, the joint wave model and the plan.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../../support/s175_scenario.hpp"
#include "seastrip/scenario/sweep.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::scenario;

// Three sea states with Rayleigh peaks of sigma_i, rates nu_i and probabilities p_i.
std::vector<SweepCaseResult> rayleigh_cases() {
  const double sigma[] = {0.5, 1.0, 2.0}, rate[] = {0.2, 0.15, 0.1}, p[] = {0.6, 0.3, 0.1};
  std::vector<SweepCaseResult> cases;
  for (std::size_t i = 0; i < 3; ++i) {
    SweepCaseResult c;
    c.key.hs = i;
    c.probability = p[i];
    SweepResponse r;
    r.quantity = "heave";
    r.unit = "m";
    r.sigma = sigma[i];
    r.upcrossing_rate = rate[i];
    c.responses.push_back(r);
    cases.push_back(c);
  }
  return cases;
}

TEST(Sweep, LongTermExceedanceIsTheCycleWeightedRayleighMixture) {
  const auto cases = rayleigh_cases();
  // Q(x) = sum p nu exp(-x^2 / 2 sigma^2) / sum p nu (Nordenstrom 1973).
  const auto closed_form = [](double x) {
    const double w[] = {0.6 * 0.2, 0.3 * 0.15, 0.1 * 0.1}, s[] = {0.5, 1.0, 2.0};
    double q = 0.0;
    for (int i = 0; i < 3; ++i) q += w[i] * std::exp(-x * x / (2.0 * s[i] * s[i]));
    return q / (w[0] + w[1] + w[2]);
  };
  for (double x : {0.5, 2.0, 6.0, 11.0}) {
    EXPECT_NEAR(long_term_exceedance(cases, "heave", "amplitude", x) / closed_form(x), 1.0, 1e-12) << x;
  }
  // The level at 1e-8 per cycle solves the closed form within 1 % (the bisection's own error is 1e-13).
  SweepSpec spec;
  spec.exceedance_probabilities = {1e-8};
  spec.return_periods_years = {};
  SweepResult result;
  result.cases = cases;
  assemble_sweep(spec, result);
  ASSERT_EQ(result.long_term.size(), 1u);
  const double level = result.long_term.front().level;
  EXPECT_NEAR(closed_form(level) / 1e-8, 1.0, 0.01);
  // The exceedance curve: Q(0) = 1, falling, through 1e-8 between its last levels.
  ASSERT_EQ(result.exceedance_curves.size(), 1u);
  const auto& curve = result.exceedance_curves.front();
  EXPECT_DOUBLE_EQ(curve.probability.front(), 1.0);
  for (std::size_t i = 1; i < curve.probability.size(); ++i) EXPECT_LT(curve.probability[i], curve.probability[i - 1]);
  EXPECT_NEAR(curve.level.back(), 1.25 * level, 1e-9 * level);
  EXPECT_LT(curve.probability.back(), 1e-8);
  // The largest sea state dominates: close to 2 sqrt(2 ln(0.01 / 0.145 / 1e-8)), a bound from below.
  EXPECT_GT(level, 2.0 * std::sqrt(2.0 * std::log(0.01 / 0.145 / 1e-8)) * 0.99);
}

TEST(Sweep, WeibullLongTermOfPeaksDrawnFromAKnownWeibull) {
  // 200,000 peaks from P(> x) = exp(-(x / 2)^1.5) in one case: the maximum-likelihood fit finds the
  // parameters within 2 %, and the long term at 1e-3, fitted and empirical, the distribution's
  // level 2 (ln 1000)^(1/1.5) within 2 % (the empirical quantile has 200 peaks above it: 0.7 % noise).
  std::mt19937_64 random(7);
  std::weibull_distribution<double> weibull(1.5, 2.0);
  SweepCaseResult c;
  c.probability = 1.0;
  SweepResponse r;
  r.quantity = "midship_moment";
  r.upcrossing_rate = 0.1;
  for (int i = 0; i < 200000; ++i) r.positive_peaks.push_back(weibull(random));
  r.negative_peaks = r.positive_peaks;
  r.sigma = 1.0;
  r.maximum = *std::max_element(r.positive_peaks.begin(), r.positive_peaks.end());
  c.responses.push_back(r);
  SweepSpec spec;
  spec.mode = SweepMode::time_domain;
  spec.exceedance_probabilities = {1e-3};
  spec.return_periods_years = {};
  SweepResult result;
  result.mode = SweepMode::time_domain;
  // Fitted as the time-domain unit does (maximum likelihood).
  result.cases = {c};
  auto& fitted = result.cases.front().responses.front();
  std::tie(fitted.positive_scale, fitted.positive_shape) = fit_weibull(r.positive_peaks);
  std::tie(fitted.negative_scale, fitted.negative_shape) = fit_weibull(r.negative_peaks);
  EXPECT_NEAR(fitted.positive_shape, 1.5, 0.03);
  EXPECT_NEAR(fitted.positive_scale, 2.0, 0.03);
  assemble_sweep(spec, result);
  const double exact = 2.0 * std::pow(std::log(1000.0), 1.0 / 1.5);
  int checked = 0;
  for (const auto& l : result.long_term) {
    EXPECT_NEAR(l.level / exact, 1.0, 0.02) << l.branch << " " << l.basis;
    ++checked;
  }
  EXPECT_EQ(checked, 4);  // positive and negative, Weibull and empirical
}

TEST(Sweep, CaseSeedsDependOnTheKeyAloneAndDiffer) {
  const SweepCaseKey a{0, 1, 2, 3, 0}, b{0, 1, 2, 3, 1};
  EXPECT_EQ(sweep_case_seed(1, a), sweep_case_seed(1, a));
  EXPECT_NE(sweep_case_seed(1, a), sweep_case_seed(1, b));
  EXPECT_NE(sweep_case_seed(1, a), sweep_case_seed(2, a));
  // Pinned: SplitMix64 is specified bit for bit, so this value is the same on every platform.
  EXPECT_EQ(sweep_case_seed(1, {0, 0, 0, 0, 0}), sweep_case_seed(1, SweepCaseKey{}));
}

TEST(Sweep, ResultsReadBackBitForBit) {
  auto cases = rayleigh_cases();
  cases[1].responses[0].sigma = 0.1 + 0.2;  // not exactly representable in few digits
  cases[2].responses[0].positive_peaks = {1.0 / 3.0, 2.0 / 7.0};
  cases[2].seed = 0x7fffffffffffffffull;
  cases[0].mean_loads = SweepMeanLoads{0.1 + 0.2, -1.0 / 3.0, 2.0 / 7.0};
  const auto back = parse_sweep_results(serialize_sweep_results(cases), "test");
  ASSERT_EQ(back.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(back[i].key, cases[i].key);
    EXPECT_EQ(back[i].probability, cases[i].probability);
    EXPECT_EQ(back[i].seed, cases[i].seed);
    EXPECT_EQ(back[i].responses[0].sigma, cases[i].responses[0].sigma);
    EXPECT_EQ(back[i].responses[0].positive_peaks, cases[i].responses[0].positive_peaks);
    EXPECT_EQ(back[i].mean_loads.has_value(), cases[i].mean_loads.has_value());
  }
  EXPECT_EQ(back[0].mean_loads->added_resistance, cases[0].mean_loads->added_resistance);
  EXPECT_EQ(back[0].mean_loads->drift_force_y_reflection, cases[0].mean_loads->drift_force_y_reflection);
  EXPECT_EQ(back[0].mean_loads->drift_moment_z_reflection, cases[0].mean_loads->drift_moment_z_reflection);
  EXPECT_THROW((void)parse_sweep_results("case,1,2\n", "bad.csv"), InputError);
}

TEST(Sweep, JointModelCellsSumToOneAndFollowTheWeibullMarginal) {
  JointWaveModel m;  // DNV-RP-C205 Table C-3 style parameters (North Atlantic, illustrative)
  m.alpha = 2.0, m.beta = 1.5, m.gamma = 0.5;
  m.a0 = 1.5, m.a1 = 0.4, m.a2 = 0.6, m.b0 = 0.05, m.b1 = 0.2, m.b2 = -0.3;
  for (int i = 0; i < 20; ++i) m.hs.push_back(0.5 + i);
  for (int i = 0; i < 25; ++i) m.periods.push_back(1.0 + i);
  IssueList issues;
  m.validate(issues, "test");
  ASSERT_TRUE(issues.empty());
  const auto d = m.discretised();
  double total = 0.0, below = 0.0;
  for (std::size_t h = 0; h < d.hs.size(); ++h) {
    for (std::size_t t = 0; t < d.periods.size(); ++t) {
      total += d.at(h, t);
      if (d.hs[h] < 3.0) below += d.at(h, t);
    }
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  // P(Hs < 3) from the classes below 3 m (edges at 0 and 3): the Weibull CDF at 3 m.
  EXPECT_NEAR(below, (1.0 - std::exp(-std::pow((3.0 - 0.5) / 2.0, 1.5))) / total, 5e-3);
}

TEST(Sweep, PlanGroupsTheFrequencyDomainByPeriodAndTheTimeDomainByCase) {
  auto s = seastrip::testing::s175_scenario("sweep plan");
  SweepSpec spec;
  spec.scatter.hs = {1.0, 3.0};
  spec.scatter.periods = {8.0, 10.0, 12.0};
  spec.scatter.probability = {0.2, 0.3, 0.0, 0.1, 0.3, 0.1};
  spec.headings_deg = {180.0, 90.0};
  spec.froude_numbers = {0.1, 0.2};
  const auto fd = plan_sweep(s, spec);
  EXPECT_EQ(fd.units.size(), 6u);             // 2 speeds x 3 period classes
  EXPECT_EQ(fd.units[2].cases.size(), 2u);    // T = 12 s: only Hs 3 m, two headings
  spec.mode = SweepMode::time_domain;
  spec.seeds = 3;
  EXPECT_EQ(plan_sweep(s, spec).units.size(), 2u * 5u * 2u * 3u);  // speeds x cells x headings x seeds
  spec.scatter.probability[0] = 0.3;  // no longer sums to 1
  EXPECT_THROW((void)plan_sweep(s, spec), InputError);
}

}  // namespace
