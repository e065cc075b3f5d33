// The panel kernel's grouped node terms (src/bem2d/wave_kernel.hpp, entire_part_table.hpp,
// private): the assembly evaluates E1's table polynomials for two or four nodes side by side.
// Each group's terms must be the one-at-a-time node_wave_terms to the bit, over the table's
// cells, near w = 0 (e^w - 1 by its series) and where a node falls off the table (w = 0, beyond
// |w| = 40); so must two panels'
// wave integrals formed side by side. A section's results then do not depend on which nodes
// or panels happened to be grouped.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>
#include <array>
#include <cstdio>
#include <random>

#include "bem2d/wave_kernel.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::bem2d;
using complex = std::complex<double>;

bool same_bits(complex a, complex b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_terms(const NodeWaveTerms& a, const NodeWaveTerms& b) {
  return same_bits(a.antiderivative, b.antiderivative) && same_bits(a.scaled_e1, b.scaled_e1) && same_bits(a.exp_w, b.exp_w) &&
         a.side == b.side;
}

// The node terms as the assembly forms them: e^{w_hat} and Log(w_hat) from the geometry.
struct NodeInputs {
  complex exp_w_hat, log_w_hat;
};
NodeInputs inputs(Point2 field, Point2 node, double k) {
  const double dy = field.y - node.y;
  const complex log_geometry = node_log_geometry(field, node);
  return {std::polar(std::exp(k * (field.z + node.z)), dy == 0.0 ? -0.0 : -k * dy), {std::log(k) + log_geometry.real(), log_geometry.imag()}};
}

// Count nodes, each with even odds of a special place, against one field point.
template <int Count>
void check_group(int trials, std::mt19937& generator, int& grouped_in_table, int& grouped_near_zero, int& fallbacks) {
  std::uniform_real_distribution<double> horizontal(-30.0, 30.0), depth(-25.0, 0.0), unit(0.0, 1.0);
  for (int trial = 0; trial < trials; ++trial) {
    const double k = std::pow(10.0, -3.0 + 4.0 * unit(generator));  // |w| from ~0 to beyond 40
    const Point2 field{horizontal(generator), depth(generator)};
    std::array<Point2, Count> nodes;
    for (auto& node : nodes) {
      node = {horizontal(generator), depth(generator)};
      const double special = unit(generator);
      if (special < 0.1) node.y = field.y;                          // straight below or above: Im w_hat = -0
      else if (special < 0.2) node.z = 0.0;                         // on the free surface
      else if (special < 0.25) node = {field.y, -field.z};          // w_hat = 0
      else if (special < 0.3) node = {field.y + 1e-3 / k, field.z};  // |w_hat| < 0.05 if the field point is shallow
    }
    for (bool need_derivative : {true, false}) {
      std::array<NodeInputs, Count> in;
      std::array<complex, Count> exps, logs;
      std::array<NodeWaveTerms, Count> together;
      std::array<NodeWaveTerms*, Count> out;
      bool all_in_table = true, any_near_zero = false;
      for (int i = 0; i < Count; ++i) {
        in[i] = inputs(field, nodes[i], k);
        exps[i] = in[i].exp_w_hat, logs[i] = in[i].log_w_hat, out[i] = &together[i];
        const complex w = detail::node_w_hat(field, nodes[i], k);
        all_in_table = all_in_table && detail::table_covers(w);
        any_near_zero = any_near_zero || std::norm(w) < detail::near_zero_modulus_squared;
      }
      detail::node_wave_terms_group<Count>(field, nodes, k, exps, logs, need_derivative, out);
      for (int i = 0; i < Count; ++i) {
        const auto alone = detail::node_wave_terms(field, nodes[i], k, exps[i], logs[i], need_derivative);
        ASSERT_TRUE(same_terms(together[i], alone)) << Count << " nodes, trial " << trial << ", node " << i << ", K " << k;
      }
      (all_in_table ? grouped_in_table : fallbacks) += 1;
      if (all_in_table && any_near_zero) ++grouped_near_zero;
    }
  }
}

TEST(NodeWaveTermsGroup, GivesEachNodesTermsToTheBit) {
  std::mt19937 generator(11);
  for (int count : {2, 4}) {
    int grouped_in_table = 0, grouped_near_zero = 0, fallbacks = 0;
    if (count == 2) check_group<2>(3000, generator, grouped_in_table, grouped_near_zero, fallbacks);
    if (count == 4) check_group<4>(3000, generator, grouped_in_table, grouped_near_zero, fallbacks);
    // Both paths were exercised, the side-by-side polynomials most, with nodes near w = 0 among them.
    EXPECT_GT(grouped_in_table, 1000) << count << " nodes";
    EXPECT_GT(grouped_near_zero, 50) << count << " nodes";
    EXPECT_GT(fallbacks, 500) << count << " nodes";
  }
}

// e^w - 1 near w = 0 by its Taylor polynomial against the series summed to convergence in long
// double, over |w| < 0.05 in every direction: within a few units of the last place of |w|.
TEST(Expm1NearZero, EqualsTheLongDoubleSeries) {
  using long_complex = std::complex<long double>;
  double worst = 0.0;
  for (double modulus : {1e-300, 1e-12, 1e-6, 1e-3, 0.01, 0.03, 0.0499}) {
    for (int a = 0; a < 64; ++a) {
      const complex w = std::polar(modulus, 2.0 * 3.141592653589793 * a / 64.0);
      const long_complex z(w.real(), w.imag());
      long_complex term = z, sum = z;
      for (int n = 2; n < 30; ++n) sum += (term *= z / static_cast<long double>(n));
      const complex reference(static_cast<double>(sum.real()), static_cast<double>(sum.imag()));
      worst = std::max(worst, std::abs(detail::expm1_near_zero(w) - reference) / std::abs(reference));
    }
  }
  std::printf("  e^w - 1 near 0: within %.2g relative\n", worst);
  EXPECT_LT(worst, 6e-16);
}

bool same_integrals(const PanelWaveIntegrals& a, const PanelWaveIntegrals& b) {
  const auto same_real = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return same_real(a.real_e1, b.real_e1) && same_real(a.real_e1_normal_derivative, b.real_e1_normal_derivative) &&
         same_bits(a.radiating, b.radiating) && same_bits(a.radiating_normal_derivative, b.radiating_normal_derivative);
}

// Two panels' wave integrals side by side against one by one: short and long panels at low and
// high K (both closed forms, both Taylor series, one of each), panels passing below the field
// point (the jump: one by one).
TEST(WavePanelIntegralsPair, GivesEachPanelsIntegralsToTheBit) {
  std::mt19937 generator(5);
  std::uniform_real_distribution<double> horizontal(-20.0, 20.0), depth(-15.0, 0.0), unit(0.0, 1.0);
  int side_by_side = 0, one_by_one = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double k = std::pow(10.0, -3.0 + 3.5 * unit(generator));
    const Point2 field{horizontal(generator), depth(generator)};
    const Point2 normal{std::cos(6.3 * unit(generator)), std::sin(6.3 * unit(generator))};
    std::array<Point2, 4> ends;
    for (int e = 0; e < 4; e += 2) {
      ends[e] = {horizontal(generator), depth(generator)};
      const double length = std::pow(10.0, -2.5 + 3.0 * unit(generator)), angle = 6.3 * unit(generator);
      ends[e + 1] = {ends[e].y + length * std::cos(angle), std::min(0.0, ends[e].z + length * std::sin(angle))};
    }
    std::array<NodeWaveTerms, 4> terms;
    for (int e = 0; e < 4; ++e) {
      const auto in = inputs(field, ends[e], k);
      terms[e] = detail::node_wave_terms(field, ends[e], k, in.exp_w_hat, in.log_w_hat, true);
    }
    PanelWaveIntegrals first, second;
    const auto chord_first = detail::panel_chord(ends[0], ends[1], k), chord_second = detail::panel_chord(ends[2], ends[3], k);
    detail::wave_panel_integrals_pair(field, normal, ends[0], ends[1], chord_first, terms[0], terms[1], ends[2], ends[3], chord_second, terms[2],
                                      terms[3], k, first, second);
    const auto alone_first = detail::wave_panel_integrals(field, normal, ends[0], ends[1], terms[0], terms[1], k);
    const auto alone_second = detail::wave_panel_integrals(field, normal, ends[2], ends[3], terms[2], terms[3], k);
    ASSERT_TRUE(same_integrals(first, alone_first)) << "trial " << trial;
    ASSERT_TRUE(same_integrals(second, alone_second)) << "trial " << trial;
    const auto delta = [&](int e) { return k * norm(ends[e + 1] - ends[e]); };
    const bool same_side = terms[0].side == terms[1].side && terms[2].side == terms[3].side;
    const bool same_form = (delta(0) >= 1.0 / 64.0) == (delta(2) >= 1.0 / 64.0);
    (same_side && same_form ? side_by_side : one_by_one) += 1;
  }
  EXPECT_GT(side_by_side, 10000);
  EXPECT_GT(one_by_one, 1000);
}

}  // namespace
