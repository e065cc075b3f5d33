#include "hull_pressure.hpp"

#include <fmt/format.h>

#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip::bem2d::detail {

using geometry::Panel;

bool smooth_between(const Panel& a, const Panel& b) { return a.normal.y * b.normal.y + a.normal.z * b.normal.z >= std::cos(pi / 6.0); }

HullPressureExtrapolation::HullPressureExtrapolation(const std::vector<Panel>& fine, const std::vector<Panel>& coarse)
    : fine_count_(static_cast<Eigen::Index>(fine.size())), coarse_count_(static_cast<Eigen::Index>(coarse.size())) {
  if (fine.size() != 2 * coarse.size()) return;  // apply() says so
  stencils_.resize(fine.size());
  const auto last = static_cast<Eigen::Index>(coarse.size()) - 1;
  for (std::size_t k = 0; k < fine.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k / 2);
    const Panel& p = coarse[static_cast<std::size_t>(c)];
    // Signed distance along the coarse panel from its midpoint to the fine midpoint.
    const Point2 direction = (1.0 / p.length) * (p.end - p.start);
    const Point2 offset = fine[k].midpoint - p.midpoint;
    const double d = offset.y * direction.y + offset.z * direction.z;
    const bool has_before = c > 0 && smooth_between(coarse[static_cast<std::size_t>(c - 1)], p);
    const bool has_after = c < last && smooth_between(p, coarse[static_cast<std::size_t>(c + 1)]);
    CoarseStencil s{c, c, 0.0};
    const bool use_before = has_before && (d < 0.0 || !has_after);
    if (use_before) {
      const double gap = 0.5 * (coarse[static_cast<std::size_t>(c - 1)].length + p.length);
      s = {c, c - 1, -d / gap};
    } else if (has_after) {
      const double gap = 0.5 * (p.length + coarse[static_cast<std::size_t>(c + 1)].length);
      s = {c, c + 1, d / gap};
    }
    stencils_[k] = s;
  }
}

void HullPressureExtrapolation::extrapolate(Eigen::Ref<const Eigen::VectorXcd> coarse, Eigen::Ref<Eigen::VectorXcd> fine) const {
  // In place: fine value k enters only its own result.
  for (Eigen::Index k = 0; k < fine.size(); ++k) {
    const auto& s = stencils_[static_cast<std::size_t>(k)];
    const auto interpolated = (1.0 - s.weight) * coarse(s.centre) + s.weight * coarse(s.neighbour);
    fine(k) = 2.0 * fine(k) - interpolated;
  }
}

void HullPressureExtrapolation::apply(const HullPressures& coarse, HullPressures& fine) const {
  if (fine_count_ != 2 * coarse_count_) {
    throw NumericalError(fmt::format("bem2d: the Richardson meshes of the hull pressures do not nest ({} fine, {} coarse panels)",
                                     fine_count_, coarse_count_));
  }
  if (fine.radiation.rows() != fine_count_ || coarse.radiation.rows() != coarse_count_ || fine.incident.size() != coarse.incident.size() ||
      fine.diffraction.size() != coarse.diffraction.size()) {
    throw NumericalError(fmt::format("bem2d: the hull pressures of the Richardson pair do not match its meshes ({} fine, {} coarse panels)",
                                     fine_count_, coarse_count_));
  }
  // The incident pressure is exact at the fine midpoints: nothing to extrapolate.
  for (int mode = 0; mode < 3; ++mode) extrapolate(coarse.radiation.col(mode), fine.radiation.col(mode));
  for (std::size_t h = 0; h < fine.diffraction.size(); ++h) extrapolate(coarse.diffraction[h], fine.diffraction[h]);
}

}  // namespace seastrip::bem2d::detail
