#include "seastrip/timedomain/physics_checks.hpp"

#include <fmt/format.h>

namespace seastrip::timedomain {

std::string Warning::line() const {
  const std::string counted = count > 1 ? fmt::format("{} ({} times)", what, count) : what;
  const std::string body = hint.empty() ? counted : fmt::format("{}; {}", counted, hint);
  return std::isnan(time) ? body : fmt::format("t = {:.4g} s: {}", time, body);
}

std::vector<std::string> Diagnostics::lines() const {
  std::vector<std::string> out;
  for (const auto& w : warnings) out.push_back(w.line());
  return out;
}

void check_components_in_grid(const std::vector<double>& component_omegas, double grid_low, double grid_high,
                              Diagnostics& diagnostics) {
  for (double omega : component_omegas) {
    if (omega <= 1.05 * grid_high && omega >= 0.95 * grid_low) continue;
    diagnostics.warn(std::numeric_limits<double>::quiet_NaN(),
                     fmt::format("wave component at {:.4g} rad/s is outside the BEM grid [{:.4g}, {:.4g}] rad/s", omega, grid_low,
                                 grid_high),
                     "its force is taken from the nearest end; widen the frequency grid");
  }
}

void check_memory_kramers_kronig(double worst_damping_error, Diagnostics& diagnostics) {
  if (!(worst_damping_error > 0.02)) return;
  diagnostics.warn(std::numeric_limits<double>::quiet_NaN(),
                   fmt::format("the radiation memory rebuilds the damping b(omega) only to {:.2f} % (Kramers-Kronig)",
                               100.0 * worst_damping_error),
                   "raise the memory's frequencies or its window (the time domain misses that part of the damping)");
}

void report_deck_immersion(double first_time, long evaluations, bool ship, Diagnostics& diagnostics) {
  if (evaluations == 0) return;
  diagnostics.warn(first_time, ship ? "the deck edge went under water (green water)" : "the deck is immersed (green water)",
                   ship ? "the forces take the hull up to its deck only (give hull.deck_height if the offsets stop below "
                          "the deck, or smaller waves)"
                        : "the forces take the section up to its deck only (raise simulation.freeboard, or smaller waves)",
                   evaluations);
}

void report_exact_station_fallbacks(double first_time, long station_evaluations, Diagnostics& diagnostics) {
  if (station_evaluations == 0) return;
  diagnostics.warn(first_time,
                   "the tabulated incident-wave profiles did not reach the wetted points of some stations, which were "
                   "evaluated exactly",
                   "the results are exact, only slower; large motions or steep waves cause it", station_evaluations);
}

}  // namespace seastrip::timedomain
