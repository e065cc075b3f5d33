#pragma once
// Private to the time domain: the warning of a run in which the exact wetted hull found the deck
// edge under water (the ship simulator and the wetted-hull force model give the same).
#include <fmt/format.h>

#include <string>

namespace seastrip::timedomain::detail {

inline std::string deck_wet_warning(double first_time, long evaluations) {
  return fmt::format("the deck edge went under water (green water) first at t = {:.4g} s, in {} evaluations; the forces take "
                     "the hull up to its deck only (give hull.deck_height if the offsets stop below the deck, or smaller waves)",
                     first_time, evaluations);
}

}  // namespace seastrip::timedomain::detail
