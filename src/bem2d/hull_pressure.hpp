#pragma once
// Richardson extrapolation of the hull pressures (internal to bem2d).
#include <vector>

#include "seastrip/bem2d/section_solver.hpp"

namespace seastrip::bem2d::detail {

/// Panels a then b continue one smooth run: their normals turn by at most 30 degrees (a larger
/// turn is a corner, where no stencil differences or interpolates across).
[[nodiscard]] bool smooth_between(const geometry::Panel& a, const geometry::Panel& b);

/// 2 p(N) - p(N/2) at the fine panels' midpoints for the radiation and diffraction pressures (the
/// incident pressure is exact there and kept): the coarse mesh's pressures (piecewise constant)
/// interpolated linearly in arc length to each fine midpoint from the coarse panel that holds it
/// (fine panels 2c and 2c + 1 refine coarse panel c) and its neighbour within the same smooth run
/// (a corner, normals turning by more than 30 degrees, ends a run; at a run's end the other
/// neighbour extrapolates). Its contour integral equals 2 F(N) - F(N/2) to second order in the
/// panel size, and pointwise it removes the leading error as for the forces. Built once per
/// Richardson pair; applying it allocates nothing once `fine` has its shape.
class HullPressureExtrapolation {
 public:
  /// The interpolation of every fine panel, when the fine mesh has twice the coarse mesh's panels.
  HullPressureExtrapolation(const std::vector<geometry::Panel>& fine_panels, const std::vector<geometry::Panel>& coarse_panels);
  /// `fine` becomes the extrapolated pressures. Throws NumericalError when the meshes do not
  /// nest, or the pressures do not have the panels and headings of this pair.
  void apply(const HullPressures& coarse, HullPressures& fine) const;

 private:
  /// value = (1 - weight) p_centre + weight p_neighbour (weight 0 without a neighbour).
  struct CoarseStencil {
    Eigen::Index centre = 0, neighbour = 0;
    double weight = 0.0;
  };
  void extrapolate(Eigen::Ref<const Eigen::VectorXcd> coarse, Eigen::Ref<Eigen::VectorXcd> fine) const;
  std::vector<CoarseStencil> stencils_;  ///< per fine panel (none when the meshes do not nest)
  Eigen::Index fine_count_ = 0, coarse_count_ = 0;
};

}  // namespace seastrip::bem2d::detail
