#include "seastrip/timedomain/ship_wetted_hull.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/quadrature.hpp"
#include "dot_products.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::timedomain {
namespace {

// A number no earlier wave tables or side elevations had, for the per-thread caches of forces().
std::uint64_t next_generation() {
  static std::atomic<std::uint64_t> generation{0};
  return ++generation;
}

// Product without std::complex's inf/NaN recovery (a library call per product otherwise).
std::complex<double> complex_product(std::complex<double> a, std::complex<double> b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// c_n = sum_j D[n][j] r_j for a station's decay coefficients D (row-major): four rows at a time
// against r (independent accumulators: a single running sum is latency-bound).
void profile_coefficients(const double* decay, const double* amplitude, std::size_t nodes, std::size_t count, double* out) {
  constexpr std::size_t most_nodes = 64;  // the tables have 16 to 64 nodes (prepare_waves)
  const double* rows[most_nodes];
  for (std::size_t start = 0; start < nodes; start += most_nodes) {
    const std::size_t block = std::min(most_nodes, nodes - start);
    for (std::size_t n = 0; n < block; ++n) rows[n] = decay + (start + n) * count;
    detail::dots(rows, block, amplitude, count, out + start);
  }
}

}  // namespace

ShipWettedHull::ShipWettedHull(const strip::ShipModel& ship, int panels_per_station)
    : weight_force_(ship.mass().mass * ship.options().gravity),
      centre_of_gravity_(ship.mass().centre_of_gravity),
      water_density_(ship.options().water_density),
      gravity_(ship.options().gravity),
      water_depth_(ship.options().water_depth) {
  const auto& hull = ship.hull();
  std::vector<double> x;
  for (const auto& s : hull.stations()) x.push_back(s.x);
  const auto weights = longitudinal_weights(x);
  hull_station_count_ = x.size();
  for (std::size_t i = 0; i < hull.stations().size(); ++i) {
    const double height = ship.loading().waterline_height(x[i], hull.length());
    std::vector<Point2> outline = hull.closed_contour(i);
    double half_width = 0.0;
    for (auto& p : outline) {
      p.z -= height;  // section coordinates: z = 0 on the still water surface at this station
      half_width = std::max(half_width, std::abs(p.y));
    }
    if (!(half_width > 0.0)) continue;  // a station on the centreline only (a stem) holds no water
    // Rotation centre: the ship's x axis through O, at the midship waterline height.
    const Point2 axis{0.0, ship.loading().draft - height};
    stations_.push_back({i, x[i] - hull.midship_x(), weights[i], half_width, height - ship.loading().draft,
                         WettedSection(outline, axis, panels_per_station)});
  }
}

void ShipWettedHull::set_side_diffraction(const std::vector<std::vector<std::array<std::complex<double>, 2>>>& per_component) {
  side_components_ = per_component.size();
  tables_.generation = next_generation();  // the kept free-surface levels include these elevations
  side_diffraction_.assign(side_components_ * stations_.size() * 2, 0.0);
  for (std::size_t j = 0; j < side_components_; ++j) {
    for (std::size_t si = 0; si < stations_.size(); ++si) {
      const std::size_t h = stations_[si].hull_index;
      if (h >= per_component[j].size()) continue;
      for (int side = 0; side < 2; ++side) side_diffraction_[(j * stations_.size() + si) * 2 + side] = per_component[j][h][side];
    }
  }
}

bool ShipWettedHull::WaveTables::matches(const std::vector<IncidentComponent>& components) const {
  if (levels[0].nodes == 0 || components.size() != wave_numbers.size()) return false;
  for (std::size_t j = 0; j < components.size(); ++j) {
    if (components[j].wave_number != wave_numbers[j] || components[j].cos_heading != cos_heading[j] ||
        components[j].sin_heading != 0.0) {
      return false;
    }
  }
  return true;
}

void ShipWettedHull::prepare_waves(const std::vector<IncidentComponent>& components) {
  tables_ = {};
  if (components.empty()) return;
  double k_max = 0.0;
  for (const auto& w : components) {
    if (w.sin_heading != 0.0) return;  // oblique components: exact evaluation only
    k_max = std::max(k_max, w.wave_number);
  }
  const std::size_t count = components.size();
  tables_.k_max = k_max;
  tables_.generation = next_generation();
  for (const auto& w : components) {
    tables_.wave_numbers.push_back(w.wave_number);
    tables_.cos_heading.push_back(w.cos_heading);
  }
  tables_.station_factor.resize(stations_.size() * count);
  for (std::size_t s = 0; s < stations_.size(); ++s) {
    for (std::size_t j = 0; j < count; ++j) {
      const auto& w = components[j];
      tables_.station_factor[s * count + j] = std::polar(1.0, -w.wave_number * stations_[s].x * w.cos_heading);
    }
  }
  // Two ranges per station, keel to deck (section coordinates, z = 0 at the still water line)
  // widened for the motions: a narrow one (half the height below the keel, 1/4 above the deck:
  // no wet point lies above the deck or the free surface) for nearly every call, and a wide one
  // (twice the height below, once above) for stations moved beyond it; beyond that the exact
  // evaluation. The range sets the node count through e^{k z_high} and its width, so the
  // narrow one is kept no wider than the usual motions need.
  constexpr double below[2] = {0.5, 2.0}, above[2] = {0.25, 1.0};
  for (int l = 0; l < 2; ++l) {
    auto& level = tables_.levels[l];
    for (const auto& st : stations_) {
      double low = 1e300, high = -1e300;
      for (const auto& p : st.section.contour()) {
        low = std::min(low, p.z);
        high = std::max(high, p.z);
      }
      const double height = high - low;
      level.z_low.push_back(low - below[l] * height);
      level.z_high.push_back(high + above[l] * height);
    }
    // Nodes: the smallest M with the Chebyshev interpolation bound of e^{k z} on the widest
    // range, 2 (k H / 2)^M / M! e^{k z_high} (H the range's height), below 1e-8 (relative to
    // rho g a of the shortest component). In finite depth the profile cosh k(z + h) / cosh k h is
    // w_+ e^{k z} + w_- e^{-k z} with w_+ <= 1, w_- <= e^{-2 k h}: the bound is the sum of the
    // two terms' bounds, e^{k z_high} + e^{-k (z_low + 2 h)}.
    double half_height = 0.0, top = 0.0, bottom = 0.0;
    for (std::size_t s = 0; s < stations_.size(); ++s) {
      half_height = std::max(half_height, 0.5 * (level.z_high[s] - level.z_low[s]));
      top = std::max(top, level.z_high[s]);
      bottom = std::min(bottom, level.z_low[s]);
    }
    const double log_size = water_depth_ < waves::deep_water
                                ? std::log(std::exp(k_max * top) + std::exp(-k_max * (bottom + 2.0 * water_depth_)))
                                : k_max * top;
    std::size_t nodes = 16;
    const double x = 0.5 * k_max * half_height;
    for (; nodes < 64; ++nodes) {
      double log_bound = std::log(2.0) + static_cast<double>(nodes) * std::log(std::max(x, 1e-300)) -
                         std::lgamma(static_cast<double>(nodes) + 1.0) + log_size;
      if (log_bound < std::log(1e-8)) break;
    }
    level.nodes = nodes;
    std::vector<double> to_coefficients(nodes * nodes);  // node values -> Chebyshev c_n
    for (std::size_t n = 0; n < nodes; ++n) {
      for (std::size_t m = 0; m < nodes; ++m) {
        const double theta = pi * (static_cast<double>(m) + 0.5) / static_cast<double>(nodes);
        to_coefficients[n * nodes + m] = (n == 0 ? 1.0 : 2.0) / static_cast<double>(nodes) * std::cos(static_cast<double>(n) * theta);
      }
    }
    level.node_decay.assign(stations_.size() * nodes * count, 0.0);
    std::vector<double> decay(nodes);
    for (std::size_t s = 0; s < stations_.size(); ++s) {
      const double middle = 0.5 * (level.z_low[s] + level.z_high[s]);
      const double half = 0.5 * (level.z_high[s] - level.z_low[s]);
      for (std::size_t j = 0; j < count; ++j) {
        for (std::size_t m = 0; m < nodes; ++m) {
          const double z = middle + half * std::cos(pi * (static_cast<double>(m) + 0.5) / static_cast<double>(nodes));
          decay[m] = waves::depth_profile(components[j].wave_number, z, water_depth_);
        }
        // Chebyshev coefficients of the depth profile Z_j(z) (e^{k_j z} in deep water) on the
        // station's range, so that the profile's
        // coefficients are one weighted sum over the components.
        for (std::size_t n = 0; n < nodes; ++n) {
          double c = 0.0;
          for (std::size_t m = 0; m < nodes; ++m) c += to_coefficients[n * nodes + m] * decay[m];
          level.node_decay[(s * nodes + n) * count + j] = c;
        }
      }
    }
  }
}

namespace {

// The per-thread state of the tabulated path between calls: the phasors rho g a e^{i phase}
// e^{-i k cos(beta) surge} of the last call, and the stations' levels and profile series that
// stay valid while the waves (time, amplitudes, surge: all in time_factor) are the same, bit for bit.
struct TabulatedPhasors {
  std::uint64_t generation = 0;
  std::vector<double> phases;
  std::vector<std::complex<double>> phase_factors, surge_factors;
  double surge = 0.0;
  int chained = 0;  // Taylor updates since the last exact evaluation
};

}  // namespace

// The parts of forces() below are forced inline into it: as separate calls they made the main
// example's step 3 % slower (bench_ship_timedomain BM_MainExample/0/0: 62.6 against 60.8 us).
struct ShipWettedHull::TabulatedState {
  std::uint64_t generation = 0;
  std::vector<std::complex<double>> time_factor;  ///< rho g a e^{i phase} at O moved by the surge, per component
  std::vector<char> level_valid, series_valid;    ///< [station], [station][table]
  std::vector<double> side;                       ///< [station][side]: free-surface heights [m]
  std::vector<double> series;                     ///< [station][table]: c, Q, R (stride profile_stride)
  std::vector<double> station_amplitude;          ///< per component, of station amplitude_station
  std::size_t amplitude_station = 0;
  std::size_t profile_stride = 0;
};

[[gnu::always_inline]] inline void ShipWettedHull::update_time_factors(const strip::Vector6& eta, const std::vector<IncidentComponent>& components,
                                         std::vector<std::complex<double>>& time_factor) const {
  // rho g a e^{i phase} e^{-i k cos(beta) surge} from per-thread phasors of the last call: the
  // phase factors only where a phase changed (a predictor and its corrector share the time),
  // the surge factors by the Taylor series of the change when that is small.
  thread_local TabulatedPhasors cache;
  const std::size_t count = components.size();
  if (cache.generation != tables_.generation || cache.phases.size() != count) {
    cache.generation = tables_.generation;
    cache.phases.assign(count, std::numeric_limits<double>::quiet_NaN());
    cache.phase_factors.assign(count, 0.0);
    cache.surge_factors.assign(count, 1.0);
    cache.surge = 0.0;
    cache.chained = 0;
  }
  for (std::size_t j = 0; j < count; ++j) {
    if (components[j].unit_phasor != std::complex<double>(0.0, 0.0)) {
      cache.phases[j] = std::numeric_limits<double>::quiet_NaN();
      cache.phase_factors[j] = components[j].unit_phasor;
    } else if (!(components[j].phase_at_origin == cache.phases[j])) {
      cache.phases[j] = components[j].phase_at_origin;
      cache.phase_factors[j] = std::polar(1.0, components[j].phase_at_origin);
    }
  }
  const double surge_change = eta(0) - cache.surge;
  if (surge_change != 0.0) {
    if (std::abs(surge_change) * tables_.k_max <= 0.05 && cache.chained < 32) {
      // e^{-i theta}, |theta| <= 0.05, to theta^9: truncation < 3e-20 (a step's surge change,
      // u h, keeps k |Delta x| within this; 32 updates at most between exact evaluations).
      for (std::size_t j = 0; j < count; ++j) {
        const double theta = components[j].wave_number * components[j].cos_heading * surge_change;
        const double t2 = theta * theta;
        const double cosine =
            1.0 - t2 * (1.0 / 2.0) * (1.0 - t2 * (1.0 / 12.0) * (1.0 - t2 * (1.0 / 30.0) * (1.0 - t2 * (1.0 / 56.0))));
        const double sine =
            theta * (1.0 - t2 * (1.0 / 6.0) * (1.0 - t2 * (1.0 / 20.0) * (1.0 - t2 * (1.0 / 42.0) * (1.0 - t2 * (1.0 / 72.0)))));
        cache.surge_factors[j] = complex_product(cache.surge_factors[j], {cosine, -sine});
      }
      ++cache.chained;
    } else {
      for (std::size_t j = 0; j < count; ++j) {
        cache.surge_factors[j] = std::polar(1.0, -components[j].wave_number * components[j].cos_heading * eta(0));
      }
      cache.chained = 0;
    }
    cache.surge = eta(0);
  }
  const double rho_g = water_density_ * gravity_;
  time_factor.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    time_factor[j] = rho_g * components[j].amplitude * complex_product(cache.phase_factors[j], cache.surge_factors[j]);
  }
}

[[gnu::always_inline]] inline ShipWettedHull::TabulatedState& ShipWettedHull::tabulated_state(const strip::Vector6& eta,
                                                                const std::vector<IncidentComponent>& components) const {
  thread_local TabulatedState state;
  thread_local std::vector<std::complex<double>> time_factor;
  update_time_factors(eta, components, time_factor);
  const std::size_t nodes = std::max(tables_.levels[0].nodes, tables_.levels[1].nodes);
  state.profile_stride = 3 * nodes + 3;
  state.station_amplitude.resize(components.size());
  state.amplitude_station = stations_.size();  // none yet
  if (state.generation != tables_.generation || state.time_factor != time_factor) {
    state.generation = tables_.generation;
    state.time_factor = time_factor;
    state.level_valid.assign(stations_.size(), 0);
    state.series_valid.assign(2 * stations_.size(), 0);
    state.side.resize(2 * stations_.size());
    state.series.resize(2 * stations_.size() * state.profile_stride);
  }
  return state;
}

[[gnu::always_inline]] inline double ShipWettedHull::station_amplitudes(std::size_t si, TabulatedState& state) const {
  // Pressure of every component at the station: rho g a cos(phase - k x cos(beta)) e^{k z}; their
  // sum is rho g times the incident elevation there.
  const std::size_t count = state.time_factor.size();
  const std::complex<double>* factor = &tables_.station_factor[si * count];
  double level = 0.0;
  for (std::size_t j = 0; j < count; ++j) {
    state.station_amplitude[j] = state.time_factor[j].real() * factor[j].real() - state.time_factor[j].imag() * factor[j].imag();
    level += state.station_amplitude[j];
  }
  state.amplitude_station = si;
  return level;
}

[[gnu::always_inline]] inline bool ShipWettedHull::tabulated_station(std::size_t si, const Eigen::Vector3d& motion, TabulatedState& state,
                                       SectionForces& f) const {
  // The station's free-surface level (the sum of the pressures at z = 0, plus the diffracted
  // elevation at the sides) and the profile series of the narrow and, if a point lies outside
  // that, the wide table; kept for a next call with the same waves and surge.
  const std::size_t count = state.time_factor.size();
  if (!state.level_valid[si]) {
    const double level = station_amplitudes(si, state);
    double side0 = 0.0, side1 = 0.0;  // diffracted elevation at the two sides (rho g times)
    if (side_components_ == count) {
      for (std::size_t j = 0; j < count; ++j) {
        const std::complex<double>* d = &side_diffraction_[(j * stations_.size() + si) * 2];
        side0 += (d[0] * state.time_factor[j]).real();
        side1 += (d[1] * state.time_factor[j]).real();
      }
    }
    const double inverse_rho_g = 1.0 / (water_density_ * gravity_);
    state.side[2 * si] = (level + side0) * inverse_rho_g;
    state.side[2 * si + 1] = (level + side1) * inverse_rho_g;
    state.level_valid[si] = 1;
  }
  const auto& st = stations_[si];
  const FreeSurfaceLine surface{-1.2 * st.half_width, state.side[2 * si], 1.2 * st.half_width, state.side[2 * si + 1]};
  for (std::size_t l = 0; l < tables_.levels.size(); ++l) {
    const auto& table = tables_.levels[l];
    double* series = &state.series[(si * 2 + l) * state.profile_stride];
    double* first = series + table.nodes;
    double* second = first + table.nodes + 1;
    if (!state.series_valid[si * 2 + l]) {
      if (state.amplitude_station != si) (void)station_amplitudes(si, state);  // the level was kept, the amplitudes not
      // c = D_s r: one matrix-vector product; then the two antiderivatives.
      profile_coefficients(&table.node_decay[si * table.nodes * count], state.station_amplitude.data(), table.nodes, count, series);
      chebyshev_antiderivative(series, table.nodes, first);
      chebyshev_antiderivative(first, table.nodes + 1, second);
      state.series_valid[si * 2 + l] = 1;
    }
    f = st.section.forces(motion, surface, water_density_, gravity_,
                          PressureProfile{table.z_low[si], table.z_high[si], series, table.nodes, first, second});
    if (!f.outside_profile) return true;
  }
  return false;
}

[[gnu::always_inline]] inline SectionForces ShipWettedHull::exact_station(std::size_t si, const Eigen::Vector3d& motion, const strip::Vector6& eta,
                                            const std::vector<IncidentComponent>& components, bool froude_krylov) const {
  // Free surface across the station through the incident (and diffracted) elevations just
  // outside its sides; every component's pressure at every wet vertex.
  thread_local std::vector<PressureComponent> pressure;  // per thread: no allocation once grown
  static const std::vector<PressureComponent> still_water;
  const auto& st = stations_[si];
  const double x = st.x + eta(0);
  const double y0 = -1.2 * st.half_width, y1 = 1.2 * st.half_width;
  double z0 = 0.0, z1 = 0.0;
  pressure.clear();
  for (const auto& w : components) {
    const double phase = w.phase_at_origin - w.wave_number * x * w.cos_heading;
    if (w.sin_heading == 0.0) {  // long-crested head or following waves: level across the station
      const double level = w.amplitude * std::cos(phase);
      z0 += level;
      z1 += level;
    } else {
      z0 += w.amplitude * std::cos(phase - w.wave_number * y0 * w.sin_heading);
      z1 += w.amplitude * std::cos(phase - w.wave_number * y1 * w.sin_heading);
    }
    append_incident_pressure(pressure, w.amplitude, w.wave_number, phase, w.sin_heading, water_depth_);
  }
  if (side_components_ == components.size()) {
    for (std::size_t c = 0; c < components.size(); ++c) {
      const auto& w = components[c];
      const std::complex<double> incident = std::polar(w.amplitude, w.phase_at_origin - w.wave_number * eta(0) * w.cos_heading);
      const std::complex<double>* d = &side_diffraction_[(c * stations_.size() + si) * 2];
      z0 += (d[0] * incident).real();
      z1 += (d[1] * incident).real();
    }
  }
  return st.section.forces(motion, FreeSurfaceLine{y0, z0, y1, z1}, water_density_, gravity_, froude_krylov ? pressure : still_water);
}

WettedHullForces ShipWettedHull::forces(const strip::Vector6& eta, const std::vector<IncidentComponent>& components,
                                        bool froude_krylov, std::vector<double>* station_vertical_force) const {
  WettedHullForces out;
  if (station_vertical_force) station_vertical_force->assign(hull_station_count_, 0.0);
  const double roll = eta(3), pitch = eta(4), yaw = eta(5);
  const double sin_pitch = std::sin(pitch), sin_yaw = std::sin(yaw);
  // Tabulated path (prepare_waves): rho g a e^{i phase} at O, moved by the surge, once per call.
  const bool tabulated = froude_krylov && tables_.matches(components);
  TabulatedState* state = tabulated ? &tabulated_state(eta, components) : nullptr;
  for (std::size_t si = 0; si < stations_.size(); ++si) {
    const auto& st = stations_[si];
    const Eigen::Vector3d motion{eta(1) + st.x * sin_yaw, eta(2) - st.x * sin_pitch, roll};
    SectionForces f;
    if (!tabulated || !tabulated_station(si, motion, *state, f)) {
      if (froude_krylov && !components.empty()) ++out.exact_stations;
      if (tabulated) ++out.profile_fallbacks;
      f = exact_station(si, motion, eta, components, froude_krylov);
    }
    out.deck_wet |= f.deck_wet;
    if (station_vertical_force) {
      (*station_vertical_force)[st.hull_index] = f.hydrostatic(1) + (froude_krylov ? f.froude_krylov(1) : 0.0);
    }
    const auto add = [&](strip::Vector6& target, const Eigen::Vector3d& section) {
      target(1) += st.weight * section(0);
      target(2) += st.weight * section(1);
      target(3) += st.weight * section(2);
      target(4) -= st.weight * st.x * section(1);
      target(5) += st.weight * st.x * section(0);
    };
    add(out.hydrostatic, f.hydrostatic);
    // A pitched hull's buoyancy moves aft (bow down) by its height times sin(pitch).
    out.hydrostatic(4) -= st.weight * f.hydrostatic(1) * (f.wetted_centroid.z + st.height_above_origin - eta(2)) * sin_pitch;
    if (froude_krylov) add(out.froude_krylov, f.froude_krylov);
  }
  // Weight at G (rolled, then pitched, about O): F3 = -m g, F4 = m g z_G sin(roll) (lateral shift of
  // G), F5 = m g (x_G cos(pitch) + z_G sin(pitch)) (bow-down moment of a weight forward of O).
  const auto& g = centre_of_gravity_;
  out.hydrostatic(2) -= weight_force_;
  out.hydrostatic(3) += weight_force_ * (g.z() * std::sin(roll) - g.y() * std::cos(roll));
  out.hydrostatic(4) += weight_force_ * (g.x() * std::cos(pitch) + g.z() * std::sin(pitch));
  return out;
}

}  // namespace seastrip::timedomain
