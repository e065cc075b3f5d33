#pragma once
/// \file
/// Ship cross-sections: validated offsets, properties and panelling.
///
/// Frame (docs/conventions.md): y horizontal, positive to port; z vertical, positive up; z = 0 is
/// the still waterline. A section is given either as
///  - a symmetric half-section: starboard waterline point down to the keel on the centreline
///    (y = 0). Offsets may be written with y >= 0 (the usual table of half-breadths); they are
///    mirrored to the starboard side (y <= 0) on input; or
///  - a full, possibly asymmetric, contour: starboard waterline (y < 0, z = 0) -> keel ->
///    port waterline (y > 0, z = 0).
/// Chines, bulbs (non-convex), flat bottoms and vertical sides are allowed.

#include <string>
#include <vector>

#include "seastrip/core/point2.hpp"

namespace seastrip::geometry {

/// Offsets as read from a file, with where each point came from (for error messages).
struct SectionInput {
  std::vector<Point2> points;
  std::vector<int> source_lines;  ///< 1-based line of each point in `source`; may be empty
  std::string source;             ///< file name or description ("semicircle R=1")
  bool symmetric_half = false;    ///< true: half-section (WL -> keel on centreline)
};

/// Geometric properties of the immersed section (full section, both sides).
struct SectionProperties {
  double area = 0.0;              ///< immersed area [m^2]
  double centroid_y = 0.0;        ///< centre of buoyancy, y [m]
  double centroid_z = 0.0;        ///< centre of buoyancy, z [m] (negative)
  double waterline_beam = 0.0;    ///< distance between the two waterline points [m]
  double starboard_waterline_y = 0.0;  ///< y of the starboard waterline point [m]
  double port_waterline_y = 0.0;  ///< y of the port waterline point [m]
  double draft = 0.0;             ///< depth of the lowest point below the waterline [m]
  double area_coefficient = 0.0;  ///< area / (beam * draft) [-]
};

/// A straight boundary panel. `normal` is the unit normal pointing out of the body into the
/// fluid; panels run in contour order (starboard waterline towards keel / port waterline).
struct Panel {
  Point2 start;
  Point2 end;
  Point2 midpoint;
  Point2 normal;
  double length = 0.0;
};

/// Options for re-discretising a section into panels.
struct PanellingOptions {
  /// Number of panels on the stored contour (half contour for symmetric sections); 0 = default.
  int panel_count = 0;
  /// Vertices where the contour turns by more than this angle [deg] are kept as panel nodes and
  /// the panels are refined towards them.
  double corner_angle_deg = 25.0;
  /// Strength of the refinement towards the waterline and corners, in [0, 0.9]: the panels at
  /// the ends of each smooth piece are (1 - refinement) times the mean size of that piece.
  double refinement = 0.6;
  /// Panels are allocated to the smooth pieces for panel_count / allocation_multiple panels and
  /// then multiplied, so that a mesh of N panels is an exact refinement (same allocation and
  /// grading) of the mesh of N / 2; used by Richardson extrapolation.
  int allocation_multiple = 1;
};

/// Default panel counts: 60 on a half-section, 120 on a full contour. The flat-panel source
/// method converges as 1/N; with the solver's default Richardson extrapolation (N and N/2) the
/// semicircle added mass is then within 0.1 %.
inline constexpr int default_half_section_panels = 60;
inline constexpr int default_full_contour_panels = 120;

class Section {
 public:
  /// Validates the offsets; throws seastrip::InputError listing every problem found.
  explicit Section(const SectionInput& input);

  /// Semicircle of radius R (half-section), sampled with `points` points.
  static Section semicircle(double radius, int points = 721);
  /// Lewis form with given waterline beam, draft and area coefficient (half-section);
  /// throws InputError if no Lewis form exists for these ratios.
  static Section lewis(double beam, double draft, double area_coefficient, int points = 721);
  /// Lewis form from mapping coefficients: y = M[(1+a1) sin t - a3 sin 3t],
  /// z = -M[(1-a1) cos t + a3 cos 3t], M = beam / (2 (1 + a1 + a3)).
  static Section lewis_coefficients(double beam, double a1, double a3, int points = 721);
  /// Rectangle (half-section) of given beam and draft: vertical side, flat bottom.
  static Section rectangle(double beam, double draft);
  /// Rectangle with quarter-circle bilges of radius R (a barge or box-like midship section),
  /// each bilge sampled with `arc_points` segments; R = 0 gives the sharp rectangle.
  static Section rounded_rectangle(double beam, double draft, double bilge_radius, int arc_points = 24);

  /// True for a symmetric half-section.
  [[nodiscard]] bool symmetric() const noexcept { return symmetric_; }
  /// Stored offsets: the starboard half (WL -> keel, y <= 0) or the full contour.
  [[nodiscard]] const std::vector<Point2>& offsets() const noexcept { return points_; }
  /// Full contour, starboard waterline -> keel -> port waterline (mirrors half-sections).
  [[nodiscard]] std::vector<Point2> full_contour() const;
  [[nodiscard]] SectionProperties properties() const;
  /// Panels of the stored contour (starboard half for symmetric sections).
  [[nodiscard]] std::vector<Panel> panels(const PanellingOptions& options = {}) const;
  /// Where the section came from, for messages.
  [[nodiscard]] const std::string& source() const noexcept { return source_; }

 private:
  std::vector<Point2> points_;
  bool symmetric_ = false;
  std::string source_;
};

/// Lewis coefficients (a1, a3) for a section with half-beam-to-draft ratio H = B/(2T) and area
/// coefficient sigma (Lewis 1929; Journee & Adegeest 2003, eq. 3.12). Returns false if the
/// combination has no valid (non-re-entrant) Lewis form.
bool lewis_coefficients_from_ratios(double beam_over_twice_draft, double area_coefficient,
                                    double& a1, double& a3);

/// Makes a panel from its end points (normal into the fluid for contour order).
[[nodiscard]] Panel make_panel(Point2 start, Point2 end);

}  // namespace seastrip::geometry
