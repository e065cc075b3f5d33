// The terminal reports of the ship commands (io/reports.hpp).
#include <cmath>

#include "report_format.hpp"
#include "seastrip/io/reports.hpp"

namespace seastrip::io {
namespace {

using detail::put;

// The condition of one speed and heading where the roll per wave slope is largest.
const strip::ConditionResult* roll_peak(const scenario::ShipRaoResult& run, std::size_t s, std::size_t h) {
  const strip::ConditionResult* peak = nullptr;
  for (std::size_t w = 0; w < run.omegas.size(); ++w) {
    const auto& r = run.results[run.index(s, h, w)];
    if (r.valid && std::abs(r.motions_at_g(3)) > 1e-12 &&
        (peak == nullptr || std::abs(r.motions_at_g(3)) / r.wave_number > std::abs(peak->motions_at_g(3)) / peak->wave_number)) {
      peak = &r;
    }
  }
  return peak;
}

void put_roll_damping_at_peak(std::string& out, const strip::ConditionResult& peak) {
  const auto& d = peak.roll_damping;
  put(out,
      "roll damping at the roll peak (omega_e {:.4f} rad/s, roll amplitude {:.3g} deg) [N m s/rad, about G]:\n"
      "  wave (U = 0) {:.4g}, wave speed correction {:.4g}, friction {:.4g}, eddy {:.4g}, lift {:.4g}, "
      "bilge keels {:.4g} + {:.4g}, user {:.4g}; viscous total {:.4g}\n",
      peak.encounter_frequency, peak.roll_amplitude * 180.0 / pi, d.wave_zero_speed, d.wave_speed_correction, d.friction,
      d.eddy, d.lift, d.bilge_keel_normal, d.bilge_keel_hull_pressure, d.user_linear, d.added());
  if (d.sections_without_eddy > 0) {
    put(out, "  ({} stations are outside the range of Ikeda's eddy formula (bulbous, sigma > 1, or no Lewis form): no eddy part there)\n",
        d.sections_without_eddy);
  }
}

}  // namespace

std::string ship_report(const scenario::ShipScenario& scenario, const scenario::PreparedShip& ship) {
  std::string out;
  const auto& hull = scenario.hull.offsets;
  put(out, "case        {}\n", scenario.source);
  if (!scenario.has_hull()) {
    put(out, "hull        none: a body given by its hydrodynamic database and [body]\n");
    return out;
  }
  put(out, "hull        {} ({} stations, Lpp {:g} m)\n", hull.title.empty() ? hull.source : hull.title, hull.stations.size(),
      hull.length_between_perpendiculars);
  put(out, "loading     draft {:g} m at midship, trim {:g} m (by the stern +), KG {:.4g} m\n\nhydrostatics\n{}",
      scenario.loading.draft, scenario.loading.trim, ship.kg, geometry::format_hydrostatics(ship.hydrostatics));
  if (ship.model) {
    const auto& m = ship.model->mass();
    if (scenario.hydrodynamics) {
      put(out, "mass        {:.6g} kg, G = ({:.4g}, {:.4g}, {:.4g}) m from the midship waterline, radii of gyration "
               "roll {:.4g} m, pitch {:.4g} m, yaw {:.4g} m\nhydrodynamics from the database {}\n",
          m.mass, m.centre_of_gravity.x(), m.centre_of_gravity.y(), m.centre_of_gravity.z(), m.roll_gyradius, m.pitch_gyradius,
          m.yaw_gyradius, scenario.hydrodynamics->database);
      return out;
    }
    put(out, "mass        {:.6g} kg, G = ({:.4g}, {:.4g}, {:.4g}) m from the midship waterline, radii of gyration "
             "roll {:.4g} m, pitch {:.4g} m, yaw {:.4g} m\n",
        m.mass, m.centre_of_gravity.x(), m.centre_of_gravity.y(), m.centre_of_gravity.z(), m.roll_gyradius, m.pitch_gyradius,
        m.yaw_gyradius);
    const auto& n = scenario.numerics;
    put(out, "strip       {} immersed stations, {} panels per half-section, exciting forces by {}, transom terms {}, surge {}; {}\n",
        ship.model->stations().size(), n.panels, to_string(n.excitation), n.transom_terms ? "on" : "off",
        n.surge ? "included" : "excluded", detail::water_depth_text(scenario.environment.water_depth));
  }
  return out;
}

std::string righting_arm_report(const std::vector<geometry::RightingArm>& curve) {
  std::string out;
  put(out, "\nrighting arm (free trim and sinkage, constant displacement; deck watertight)\n");
  put(out, "{:>9} {:>10} {:>10} {:>10} {:>6}\n", "heel_deg", "GZ_m", "sinkage_m", "trim_deg", "deck");
  for (const auto& p : curve) {
    put(out, "{:9.2f} {:10.5f} {:10.5f} {:10.5f} {:>6}\n", p.heel_deg, p.gz, p.sinkage, p.trim_deg, p.deck_immersed ? "wet" : "dry");
  }
  return out;
}

std::string rao_report(const scenario::ShipScenario& scenario, const scenario::ShipRaoResult& run) {
  std::string out;
  const double length = run.length;
  if (scenario.hydrodynamics && !scenario.has_hull()) {
    put(out, "hydrodynamics {}\n", run.hydrodynamics_source);
    const auto& m = run.mass;
    put(out, "mass        {:.6g} kg, G = ({:.4g}, {:.4g}, {:.4g}) m from the origin, radii of gyration roll {:.4g} m, "
             "pitch {:.4g} m, yaw {:.4g} m; reference length {:g} m\n",
        m.mass, m.centre_of_gravity.x(), m.centre_of_gravity.y(), m.centre_of_gravity.z(), m.roll_gyradius, m.pitch_gyradius,
        m.yaw_gyradius, length);
  }
  for (std::size_t s = 0; s < run.speeds.size(); ++s) {
    for (std::size_t h = 0; h < run.headings_deg.size(); ++h) {
      put(out, "\nFn {:.3f} (U {:.3g} m/s), heading {:g} deg: motions of G; pitch, roll, yaw per wave slope k zeta\n",
          run.speeds[s] / std::sqrt(run.gravity * length), run.speeds[s], run.headings_deg[h]);
      put(out, "{:>8} {:>8} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8}\n", "omega", "omega_e", "lam/L", "heave", "pitch/kz",
          "sway", "roll/kz", "yaw/kz", "surge");
      for (std::size_t w = 0; w < run.omegas.size(); ++w) {
        const auto& r = run.results[run.index(s, h, w)];
        if (!r.valid) continue;
        const auto& x = r.motions_at_g;
        const double k = r.wave_number;
        put(out, "{:8.4f} {:8.4f} {:7.3f} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:8.4f}\n", r.condition.omega,
            r.encounter_frequency, 2.0 * pi / k / length, std::abs(x(2)), std::abs(x(4)) / k, std::abs(x(1)),
            std::abs(x(3)) / k, std::abs(x(5)) / k, std::abs(x(0)));
      }
      const auto* peak = roll_peak(run, s, h);
      if (peak != nullptr && scenario.roll_damping.model == strip::ShipRollDampingModel::Kind::ikeda && run.ship.model) {
        put_roll_damping_at_peak(out, *peak);
      }
    }
  }
  return out;
}

std::string sea_report(const scenario::SeaStatisticsResult& result) {
  std::string out;
  for (const auto& r : result.results) {
    const auto& s = r.sea.spectrum;
    put(out, "\nsea state '{}': Hs {:g} m, Tp {:.4g} s, heading {:g} deg, spreading s = {:g}, U {:.3g} m/s "
             "(discretised Hs {:.4g} m); roll damping linearised at roll-rate sigma {:.4g} rad/s ({} solves)\n",
        r.sea.name, s.significant_height, s.peak_period, s.mean_direction_deg, s.spreading_exponent, r.sea.speed,
        r.wave_significant_height, r.roll_velocity_std, r.roll_iterations);
    put(out, "{:<30} {:>8} {:>14} {:>10} {:>14}\n", "response (of G)", "unit", "significant", "Tz_s",
        fmt::format("MPM {:g} h", r.sea.duration / 3600.0));
    for (const auto& q : r.responses) {
      put(out, "{:<30} {:>8} {:14.5g} {:10.4g} {:14.5g}\n", q.quantity, q.unit, q.significant_amplitude(),
          q.zero_crossing_period(), q.most_probable_maximum(r.sea.duration));
    }
    put(out, "mean added resistance (Gerritsma-Beukelman) {:.5g} N\n", r.mean_added_resistance);
  }
  return out;
}

std::string simulation_setup_report(const scenario::PreparedShipSimulation& prepared) {
  return fmt::format("\nsimulate    {}\n            {}\n", prepared.description, prepared.memory_quality);
}

std::string simulation_report(const scenario::ShipSimulationResult& run) {
  std::string out;
  const bool regular = run.wave == scenario::WaveKind::regular;
  put(out, "\nafter t = {:.4g} s, about the mean: positive / negative amplitudes (for loads: hogging / sagging){}\n",
      run.statistics_from, regular ? "" : fmt::format("; extremes: most probable largest in {:g} h", run.exposure / 3600.0));
  put(out, "{:<22} {:>5} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>6}\n", "quantity", "unit", "mean", "pos_mean",
      "neg_mean", "pos_max", "neg_max", regular ? "" : "pos_ext", regular ? "" : "neg_ext", "cycles");
  for (const auto& row : run.summary) {
    const auto& p = row.statistics;
    put(out, "{:<22} {:>5} {:11.4g} {:11.4g} {:11.4g} {:11.4g} {:11.4g} {:>11} {:>11} {:6d}\n", row.quantity, row.unit, p.mean,
        p.positive_mean, p.negative_mean, p.positive_max, p.negative_max, regular ? "" : fmt::format("{:.4g}", p.positive_extreme),
        regular ? "" : fmt::format("{:.4g}", p.negative_extreme), p.cycles);
  }
  return out;
}

}  // namespace seastrip::io
