#pragma once
// Sections used by several tests.
#include "seastrip/geometry/section.hpp"

namespace seastrip::testing {

/// The seed thesis' triangular cylinder (tests/data/seed-thesis/README.md): a 45-degree V,
/// waterline beam 0.293 m, draught 0.1465 m, as a half-section.
inline geometry::Section thesis_triangle() {
  geometry::SectionInput input;
  input.symmetric_half = true;
  input.source = "thesis triangle";
  input.points = {{0.1465, 0.0}, {0.0, -0.1465}};
  return geometry::Section(input);
}

}  // namespace seastrip::testing
