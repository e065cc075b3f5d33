#pragma once
// The 2D section tests' water (sea water, rho 1025 kg/m^3, g 9.81 m/s^2) and solver options.
#include "seastrip/bem2d/section_solver.hpp"

namespace seastrip::testing {

constexpr double sea_water_density = 1025.0;
constexpr double test_gravity = 9.81;

/// Default numerics in sea water; `panels` = 0 keeps the default panel count.
inline bem2d::SolverOptions sea_water_solver_options(int panels = 0) {
  bem2d::SolverOptions options;
  options.water_density = sea_water_density;
  options.gravity = test_gravity;
  options.panelling.panel_count = panels;
  return options;
}

}  // namespace seastrip::testing
