#include "seastrip/io/strip_output.hpp"

#include "seastrip/io/dataset.hpp"
#include "seastrip/io/wamit.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <limits>

#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

double phase_deg(std::complex<double> value) { return std::arg(value) * 180.0 / pi; }

const char* spectrum_name(waves::SeaSpectrum::Kind kind) {
  switch (kind) {
    case waves::SeaSpectrum::Kind::jonswap: return "jonswap";
    case waves::SeaSpectrum::Kind::pierson_moskowitz: return "pierson-moskowitz";
    case waves::SeaSpectrum::Kind::bretschneider: return "bretschneider";
  }
  return "?";
}

}  // namespace

std::vector<std::string> rao_csv_columns(const std::vector<strip::MotionPoint>& points,
                                         const std::vector<strip::LoadCut>& load_cuts,
                                         const std::vector<strip::PressurePoint>& pressure_points) {
  std::vector<std::string> c{"froude", "speed", "heading_deg", "omega", "omega_e", "heave_amp", "heave_phase_deg",
                             "pitch_amp", "pitch_phase_deg", "sway_amp", "sway_phase_deg", "roll_amp", "roll_phase_deg",
                             "yaw_amp", "yaw_phase_deg", "surge_amp", "surge_phase_deg", "wave_number", "wave_length_ratio",
                             "roll_amplitude_deg", "B44_wave_zero_speed", "B44_wave_speed_correction", "B44_friction",
                             "B44_eddy", "B44_lift", "B44_bilge_keel_normal", "B44_bilge_keel_hull_pressure", "B44_user",
                             "roll_iterations"};
  for (const auto& p : points) {
    for (const char* suffix : {"_vertical_amp", "_vertical_phase_deg", "_acceleration_amp", "_relative_motion_amp",
                               "_relative_motion_phase_deg"}) {
      c.push_back(p.name + suffix);
    }
  }
  for (const auto& cut : load_cuts) {
    for (const char* suffix : {"_shear_amp", "_shear_phase_deg", "_moment_amp", "_moment_phase_deg"}) c.push_back(cut.name + suffix);
  }
  c.insert(c.end(), {"added_resistance", "sigma_aw", "added_resistance_reflection", "drift_force_y_reflection",
                     "drift_moment_z_reflection", "drift_force_y_beam_sea", "drift_moment_z_beam_sea"});
  for (const auto& p : pressure_points) {
    for (const char* suffix : {"_pressure_amp", "_pressure_phase_deg"}) c.push_back(p.name + suffix);
  }
  return c;
}

void write_rao_csv(const std::filesystem::path& path, const scenario::ShipRaoResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    const auto columns = rao_csv_columns(run.points, run.load_cuts, run.pressure_points);
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
    out << '\n';
    for (std::size_t index = 0; index < run.results.size(); ++index) {
      const auto& r = run.results[index];
      if (!r.valid) continue;
      const auto& x = r.motions_at_g;
      const double k = r.wave_number;
      const auto& d = r.roll_damping;
      std::vector<double> v{r.condition.speed / std::sqrt(run.gravity * run.length), r.condition.speed, r.condition.heading_deg,
                            r.condition.omega, r.encounter_frequency, std::abs(x(2)), phase_deg(x(2)), std::abs(x(4)) / k,
                            phase_deg(x(4)), std::abs(x(1)), phase_deg(x(1)), std::abs(x(3)) / k, phase_deg(x(3)),
                            std::abs(x(5)) / k, phase_deg(x(5)), std::abs(x(0)), phase_deg(x(0)), k,
                            2.0 * pi / k / run.length, r.roll_amplitude * 180.0 / pi, d.wave_zero_speed,
                            d.wave_speed_correction, d.friction, d.eddy, d.lift, d.bilge_keel_normal,
                            d.bilge_keel_hull_pressure, d.user_linear, static_cast<double>(r.roll_iterations)};
      for (std::size_t p = 0; p < run.points.size(); ++p) {
        v.push_back(std::abs(r.point_vertical_motion[p]));
        v.push_back(phase_deg(r.point_vertical_motion[p]));
        v.push_back(std::abs(r.point_vertical_acceleration[p]));
        v.push_back(std::abs(r.point_relative_motion[p]));
        v.push_back(phase_deg(r.point_relative_motion[p]));
      }
      for (std::size_t c = 0; c < run.load_cuts.size(); ++c) {
        const auto& l = run.loads[index];
        v.insert(v.end(), {std::abs(l.shear[c]), phase_deg(l.shear[c]), std::abs(l.moment[c]), phase_deg(l.moment[c])});
      }
      // Added resistance: strip theory only (empty cells for a database's RAOs).
      const bool resistance = index < run.added_resistance.size();
      v.push_back(resistance ? run.added_resistance[index] : std::numeric_limits<double>::quiet_NaN());
      v.push_back(resistance ? run.added_resistance_coefficient[index] : std::numeric_limits<double>::quiet_NaN());
      v.push_back(resistance ? run.added_resistance_reflection[index] : std::numeric_limits<double>::quiet_NaN());
      v.push_back(resistance ? run.drift_sway_reflection[index] : std::numeric_limits<double>::quiet_NaN());
      v.push_back(resistance ? run.drift_yaw_reflection[index] : std::numeric_limits<double>::quiet_NaN());
      v.push_back(resistance ? run.drift_sway_beam_sea[index] : std::numeric_limits<double>::quiet_NaN());
      v.push_back(resistance ? run.drift_yaw_beam_sea[index] : std::numeric_limits<double>::quiet_NaN());
      for (std::size_t i = 0; i < run.pressure_points.size(); ++i) {
        const auto p = run.pressures[index].points[i].total();
        v.insert(v.end(), {std::abs(p), phase_deg(p)});
      }
      for (std::size_t c = 0; c < v.size(); ++c) out << (c ? "," : "") << (std::isnan(v[c]) ? std::string() : fmt::format("{:.10g}", v[c]));
      out << '\n';
    }
  });
}

void write_sea_csv(const std::filesystem::path& path, const std::vector<strip::SeaStateResult>& results) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "sea,spectrum,hs,tp,heading_deg,spreading,speed,quantity,unit,significant_amplitude,zero_crossing_period,"
           "most_probable_maximum,duration_h,m0,m2,m4,roll_velocity_std,mean_added_resistance,mean_drift_force_y_reflection,"
           "mean_drift_moment_z_reflection,mean_drift_force_y_beam_sea,mean_drift_moment_z_beam_sea\n";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& r : results) {
      const auto& s = r.sea.spectrum;
      for (const auto& q : r.responses) {
        out << fmt::format("{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                           r.sea.name, spectrum_name(s.kind), s.significant_height, s.peak_period, s.mean_direction_deg,
                           s.spreading_exponent, r.sea.speed, q.quantity, q.unit, q.significant_amplitude(),
                           q.zero_crossing_period(), q.most_probable_maximum(r.sea.duration), r.sea.duration / 3600.0, q.m0,
                           q.m2, q.m4, r.roll_velocity_std, r.mean_added_resistance, r.mean_drift_sway_reflection,
                           r.mean_drift_yaw_reflection, r.mean_drift_sway_beam_sea.value_or(nan), r.mean_drift_yaw_beam_sea.value_or(nan));
      }
    }
  });
}

void write_sea_spectra_csv(const std::filesystem::path& path, const std::vector<strip::SeaStateResult>& results) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "sea,omega,omega_e,wave_spectrum";
    if (!results.empty()) {
      for (const auto& q : results.front().responses) out << ',' << q.quantity;
    }
    out << '\n';
    for (const auto& r : results) {
      for (std::size_t i = 0; i < r.omegas.size(); ++i) {
        out << fmt::format("{},{:.10g},{:.10g},{:.10g}", r.sea.name, r.omegas[i], r.encounter_frequencies[i], r.wave_spectrum[i]);
        for (const auto& spectrum : r.response_spectra) out << fmt::format(",{:.10g}", spectrum[i]);
        out << '\n';
      }
    }
  });
}

std::filesystem::path sea_spectra_csv_path(const std::filesystem::path& statistics) {
  auto spectra = statistics;
  spectra.replace_filename(statistics.stem().string() + "_spectra.csv");
  return spectra;
}

void write_righting_arm_csv(const std::filesystem::path& path, const std::vector<geometry::RightingArm>& curve) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "heel_deg,gz,sinkage,trim_deg,deck_immersed\n";
    for (const auto& p : curve) {
      out << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{}\n", p.heel_deg, p.gz, p.sinkage, p.trim_deg, p.deck_immersed ? 1 : 0);
    }
  });
}

RaoFiles write_rao_files(const std::vector<std::filesystem::path>& paths, const scenario::ShipRaoResult& run, double wamit_ulen) {
  RaoFiles out;
  for (const auto& path : paths) {
    if (wamit_file_kind(path)) {
      auto written = write_wamit(path, run, wamit_ulen);
      out.files.insert(out.files.end(), written.files.begin(), written.files.end());
      out.notes.insert(out.notes.end(), written.notes.begin(), written.notes.end());
      continue;
    }
    if (path.extension() == ".nc") {
      write_netcdf(path, rao_dataset(run));
    } else {
      write_rao_csv(path, run);
    }
    out.files.push_back(path);
  }
  return out;
}

}  // namespace seastrip::io
