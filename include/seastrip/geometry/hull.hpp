#pragma once
/// \file
/// Ship hulls as stations of half-breadth offsets, cut at the waterline of a loading condition.
///
/// Hull-definition frame (as in offset tables): x [m] forward from the aft perpendicular (AP),
/// y [m] half-breadth (>= 0, port side; the hull is port/starboard symmetric), z [m] height above
/// the baseline. The ship frame of seastrip (docs/conventions.md) has its origin on the still
/// waterline, on the centreline, at midship x_AP + Lpp/2: x_ship = x - Lpp/2, z_ship = z - T_mid.
///
/// Each station's offsets run from the keel upwards to the deck (its highest point). The part of
/// a station below the local waterline (from the keel to the first crossing of the waterline) is
/// its immersed section; stations that are dry or immersed by less than a millimetre-scale
/// tolerance contribute nothing.

#include <optional>
#include <string>
#include <vector>

#include "seastrip/core/point2.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip::geometry {

/// One station: x position and its half-breadth offsets (y >= 0, z above base), keel to deck.
struct HullStation {
  double x = 0.0;                  ///< [m] forward from the aft perpendicular
  std::vector<Point2> offsets;     ///< (y half-breadth, z above base), from the keel up
  int source_line = 0;             ///< line of the station in its file (0 if generated)
  std::string label;               ///< station name for messages ("station 10", "-0.19")
};

/// A hull as read from a file or generated, before validation.
struct HullInput {
  std::string source;              ///< file name or generator description
  std::string title;
  double length_between_perpendiculars = 0.0;  ///< Lpp [m]
  std::vector<HullStation> stations;           ///< aft to forward
};

/// Extends every station whose highest offset is below `deck_height` [m above base] vertically
/// (wall-sided, with the half-breadth of its highest offset) up to that height; for offsets that
/// stop short of the deck (the S-175 SEAWAY file stops at 11 m, its depth is 15.4 m), which
/// matter once the non-linear forces immerse the top of the offsets.
void extend_to_deck(HullInput& hull, double deck_height);

/// Loading condition: where the waterline is on the hull.
struct LoadingCondition {
  double draft = 0.0;  ///< T at midship (x = Lpp/2) [m] above the baseline
  double trim = 0.0;   ///< draft aft minus draft forward over Lpp [m]; > 0 trimmed by the stern

  /// Waterline height above the baseline at x [m from AP] for a hull of length `lpp`.
  [[nodiscard]] double waterline_height(double x, double lpp) const {
    return draft + trim * (0.5 - x / lpp);
  }
};

/// A validated hull.
class Hull {
 public:
  /// Validates the input; throws InputError listing every problem (stations out of order, too
  /// few points, negative half-breadths, heights going down, non-finite numbers, Lpp <= 0).
  explicit Hull(HullInput input);

  /// Wigley hull (Journee 1992): y = (B/2) [(1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2)
  ///   + alpha zeta^2 (1 - zeta^8)(1 - xi^2)^4], xi = 2 x / L (from midship), zeta = z / d
  /// (from the waterline, z <= 0), with vertical sides above the design waterline up to `depth`
  /// above base. alpha = 0: models III, IV (Cm 0.667); alpha = 1: I, II (Cm 0.909). Stations
  /// are cosine-spaced (denser at the ends); each section has `points` offsets below the
  /// waterline, cosine-spaced towards the keel.
  static Hull wigley(double length, double beam, double draft, double alpha, double depth, int stations = 41,
                     int points = 41);
  /// Journee's Wigley models I-IV ("I", "II", "III", "IV", model scale L = 3 m), depth 1.5 d.
  static Hull wigley_model(const std::string& model, int stations = 41, int points = 41);
  /// Rectangular barge L x B x depth with bilge radius R (0 = sharp), evenly spaced stations.
  static Hull box_barge(double length, double beam, double depth, double bilge_radius = 0.0, int stations = 21);

  [[nodiscard]] const std::vector<HullStation>& stations() const noexcept { return stations_; }
  [[nodiscard]] double length() const noexcept { return length_; }  ///< Lpp [m]
  [[nodiscard]] double midship_x() const noexcept { return 0.5 * length_; }
  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::string& title() const noexcept { return title_; }
  /// The hull as offsets again (for a generated hull: to extend, edit or give to a scenario).
  [[nodiscard]] HullInput input() const { return {source_, title_, length_, stations_}; }
  /// Height of the highest offset of station i (its deck) [m above base].
  [[nodiscard]] double deck_height(std::size_t i) const;
  /// Largest half-breadth below height z over all stations [m].
  [[nodiscard]] double max_half_breadth_below(double z) const;

  /// Immersed half-section of station i below a waterline at `waterline_height` [m above base],
  /// in section coordinates (y, z - waterline_height), as a symmetric half-section; empty when the
  /// station is dry or its immersed part is thinner than `min_depth` [m] or has no waterline beam.
  [[nodiscard]] std::optional<Section> immersed_section(std::size_t i, double waterline_height,
                                                        double min_depth) const;

  /// Closed full contour of station i in (y, z above base), counter-clockwise: deck at
  /// starboard, down to the keel, up to the deck at port, closed along the deck. For clipping by
  /// an inclined waterline (large heel); the deck is taken as watertight.
  [[nodiscard]] std::vector<Point2> closed_contour(std::size_t i) const;

  /// Throws InputError if the loading puts the waterline at or above the deck of any station,
  /// below the keel everywhere, or is not finite (`source` names where it came from).
  void check_loading(const LoadingCondition& loading, const std::string& source) const;
  /// The largest local draught [m]: the loading's waterline above each station's lowest point (a
  /// water depth must exceed it).
  [[nodiscard]] double deepest_draught(const LoadingCondition& loading) const;

 private:
  std::vector<HullStation> stations_;
  double length_ = 0.0;
  std::string source_;
  std::string title_;
};

/// Area and first moments of the part of a closed polygon (y, z) where
/// a y + b z + c < 0 (the half-plane below a waterline), by clipping it on the fly.
struct ClippedMoments {
  double area = 0.0;
  double first_moment_y = 0.0;  ///< integral of y dA
  double first_moment_z = 0.0;  ///< integral of z dA
};
[[nodiscard]] ClippedMoments clipped_polygon_moments(const std::vector<Point2>& polygon, double a, double b,
                                                     double c);

}  // namespace seastrip::geometry
