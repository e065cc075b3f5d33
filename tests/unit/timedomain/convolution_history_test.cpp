// The memory convolution's grouped dot products (src/timedomain/convolution_history.hpp, private):
// several kernels against one mode's history formed side by side must give each kernel's
// one-at-a-time history_dot to the bit, whatever the group's size, the history's length against
// the kernel's, and which runs lack a velocity or a displacement part. The time-domain records
// (the main example's, the validation cases') rest on these sums; a change of summation order
// would change their last digits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "timedomain/convolution_history.hpp"

namespace {

using namespace seastrip::timedomain::detail;

KernelRun random_run(int row, int column, std::size_t length, bool velocity, bool displacement, std::mt19937& generator) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  KernelRun run{row, column, {}, {}};
  for (std::size_t i = 0; i < length; ++i) {
    if (velocity) run.velocity.push_back(value(generator));
    if (displacement) run.displacement.push_back(value(generator));
  }
  return run;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The sum of one run alone, as the convolution formed it before runs were grouped: a single
// dot for its velocity part, one for its displacement part.
double history_dot(const KernelRun& run, std::size_t q0, const std::vector<double>& velocity, const std::vector<double>& position,
                   std::size_t n, double h) {
  const auto overlap = history_overlap(std::max(run.velocity.size(), run.displacement.size()), q0, n);
  if (overlap.count == 0) return 0.0;
  double sum = 0.0;
  if (!run.velocity.empty()) sum += dot(run.velocity.data() + overlap.first, velocity.data() + overlap.oldest, overlap.count);
  if (!run.displacement.empty()) sum += dot(run.displacement.data() + overlap.first, position.data() + overlap.oldest, overlap.count);
  return h * sum;
}

TEST(HistoryDots, EqualOneRunAtATimeToTheBit) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const double h = 0.0653;
  HistoryDots grouped;
  for (std::size_t group_size : {1u, 2u, 3u, 4u, 5u, 6u, 9u}) {
    for (std::size_t kernel_length : {1u, 5u, 37u, 811u}) {
      std::vector<KernelRun> runs;
      for (std::size_t r = 0; r < group_size; ++r) {
        // Every third run without displacement kernel, every fourth without velocity kernel.
        runs.push_back(random_run(static_cast<int>(r), 2, kernel_length, r % 4 != 3, r % 3 != 2 || r % 4 == 3, generator));
      }
      std::vector<const KernelRun*> pointers;
      for (const auto& run : runs) pointers.push_back(&run);
      for (std::size_t n : {0u, 1u, 2u, 3u, 40u, 900u, 2000u}) {
        std::vector<double> velocity(n + 1), position(n + 1);
        for (std::size_t m = 0; m <= n; ++m) velocity[m] = value(generator), position[m] = value(generator);
        for (std::size_t q0 : {0u, 1u}) {
          std::vector<double> together(group_size, -1.0);
          grouped.compute(pointers, q0, velocity, position, n, h, together.data());
          for (std::size_t r = 0; r < group_size; ++r) {
            const double alone = history_dot(runs[r], q0, velocity, position, n, h);
            EXPECT_TRUE(same_bits(together[r], alone)) << "group of " << group_size << ", kernel length " << kernel_length
                                                        << ", n " << n << ", q0 " << q0 << ", run " << r << ": " << together[r]
                                                        << " against " << alone;
          }
        }
      }
    }
  }
}

TEST(HistoryDots, GroupRunsByModeAndLengthInTheirOrder) {
  std::mt19937 generator(3);
  std::vector<KernelRun> runs;
  runs.push_back(random_run(0, 2, 10, true, true, generator));
  runs.push_back(random_run(0, 4, 10, true, true, generator));
  runs.push_back(random_run(1, 2, 10, true, false, generator));
  runs.push_back(random_run(1, 2, 12, true, true, generator));  // another length: its own group
  runs.push_back(random_run(2, 4, 10, false, true, generator));
  std::vector<const KernelRun*> pointers;
  for (const auto& run : runs) pointers.push_back(&run);
  const auto groups = group_by_history(pointers);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].column, 2);
  EXPECT_EQ(groups[0].indices, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(groups[1].column, 4);
  EXPECT_EQ(groups[1].indices, (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(groups[2].indices, (std::vector<std::size_t>{3}));
  for (const auto& group : groups) {
    for (std::size_t i = 0; i < group.runs.size(); ++i) EXPECT_EQ(group.runs[i], pointers[group.indices[i]]);
  }
}

}  // namespace
