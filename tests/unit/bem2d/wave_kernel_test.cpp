// The panel kernel's paired node terms (src/bem2d/wave_kernel.hpp, entire_part_table.hpp,
// private): the assembly evaluates E1's table polynomials for two nodes side by side. Each pair's
// terms must be the one-at-a-time node_wave_terms to the bit, over the table's cells, at its
// edges and where one of the two falls off the table (near w = 0, beyond |w| = 40, Re w > 0),
// so that a section's results do not depend on which nodes happened to be paired.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>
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

TEST(NodeWaveTermsPair, GivesEachNodesTermsToTheBit) {
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> horizontal(-30.0, 30.0), depth(-25.0, 0.0), unit(0.0, 1.0);
  int paired_in_table = 0, fallbacks = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double k = std::pow(10.0, -3.0 + 4.0 * unit(generator));  // |w| from ~0 to beyond 40
    const Point2 field{horizontal(generator), depth(generator)};
    Point2 first{horizontal(generator), depth(generator)}, second{horizontal(generator), depth(generator)};
    if (trial % 7 == 0) second.y = field.y;    // the node straight below or above: Im w_hat = -0
    if (trial % 11 == 0) first.z = 0.0, second.z = 0.0;  // on the free surface
    if (trial % 13 == 0) first = field, first.z = 0.0, second.z = -field.z;  // w_hat = 0 possible
    for (bool need_derivative : {true, false}) {
      const auto a = inputs(field, first, k), b = inputs(field, second, k);
      NodeWaveTerms pair_first, pair_second;
      detail::node_wave_terms_pair(field, first, second, k, a.exp_w_hat, b.exp_w_hat, a.log_w_hat, b.log_w_hat, need_derivative, pair_first,
                                   pair_second);
      const auto alone_first = detail::node_wave_terms(field, first, k, a.exp_w_hat, a.log_w_hat, need_derivative);
      const auto alone_second = detail::node_wave_terms(field, second, k, b.exp_w_hat, b.log_w_hat, need_derivative);
      ASSERT_TRUE(same_terms(pair_first, alone_first)) << "trial " << trial << ", K " << k;
      ASSERT_TRUE(same_terms(pair_second, alone_second)) << "trial " << trial << ", K " << k;
      const bool both = detail::in_table(detail::node_w_hat(field, first, k)) && detail::in_table(detail::node_w_hat(field, second, k));
      (both ? paired_in_table : fallbacks) += 1;
    }
  }
  // Both paths were exercised, the paired polynomials most.
  EXPECT_GT(paired_in_table, 2000);
  EXPECT_GT(fallbacks, 200);
}

}  // namespace
