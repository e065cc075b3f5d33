#include "seastrip/io/strip_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <limits>

#include "netcdf_writer.hpp"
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
                                         const std::vector<strip::LoadCut>& load_cuts) {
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
  return c;
}

void write_rao_csv(const std::filesystem::path& path, const scenario::ShipRaoResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    const auto columns = rao_csv_columns(run.points, run.load_cuts);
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
      for (std::size_t c = 0; c < v.size(); ++c) out << (c ? "," : "") << fmt::format("{:.10g}", v[c]);
      out << '\n';
    }
  });
}

void write_rao_netcdf(const std::filesystem::path& path, const scenario::ShipRaoResult& run) {
  AtomicPath atomic(path);
  detail::NetcdfWriter nc(atomic.temporary(), path);
  const std::size_t ns = run.speeds.size(), nh = run.headings_deg.size(), nw = run.omegas.size();
  const int ds = nc.dimension("speed", ns);
  const int dh = nc.dimension("heading", nh);
  const int dw = nc.dimension("omega", nw);
  const int dm = nc.dimension("mode", 6);
  const int dj = nc.dimension("motion_mode", 6);
  nc.global_text("title", "seastrip rao: strip-theory (Salvesen-Tuck-Faltinsen) coefficients, exciting forces and RAOs");
  nc.provenance("rao of " + run.case_source);
  nc.global_text("case", run.case_source);
  nc.global_text("hull", run.hull_title);
  nc.global_text("conventions",
                 "SI; x forward, y to port, z up, origin on the waterline at midship; modes 1..6 surge, sway, heave, "
                 "roll, pitch (bow down +), yaw (bow to port +); time factor exp(+i omega_e t) with the signed "
                 "encounter frequency; phases relative to the incident crest at the origin; heading 180 deg = head "
                 "seas. A, B and forces about the origin; RAOs are motions of G per unit wave amplitude (rad/m for "
                 "rotations). Rejected conditions (valid = 0) hold NaN.");
  nc.global_text("options", run.options_summary);
  nc.global_numbers("length_between_perpendiculars", {run.length});
  nc.global_numbers("water_density", {run.water_density});
  nc.global_numbers("gravity", {run.gravity});
  nc.global_numbers("mass", {run.mass.mass});
  nc.global_numbers("centre_of_gravity", {run.mass.centre_of_gravity.x(), run.mass.centre_of_gravity.y(), run.mass.centre_of_gravity.z()});
  nc.global_numbers("gm_transverse", {run.ship.hydrostatics.gm_transverse});
  const int v_speed = nc.variable("speed", {ds}, "m/s", "ship speed");
  const int v_heading = nc.variable("heading", {dh}, "degree", "wave heading (180 = head seas)");
  const int v_omega = nc.variable("omega", {dw}, "rad/s", "wave frequency");
  const int v_mode = nc.variable("mode", {dm}, "1", "force mode 1..6");
  const int v_jmode = nc.variable("motion_mode", {dj}, "1", "motion mode 1..6");
  const int v_we = nc.variable("omega_e", {ds, dh, dw}, "rad/s", "encounter frequency (signed)");
  const int v_valid = nc.variable("valid", {ds, dh, dw}, "1", "1 computed, 0 rejected (|omega_e| too small)");
  const int v_a = nc.variable("added_mass", {ds, dh, dw, dm, dj}, "SI", "A_kj(omega_e; U) about the origin");
  const int v_b = nc.variable("damping", {ds, dh, dw, dm, dj}, "SI", "B_kj(omega_e; U) about the origin (potential)");
  const std::vector<std::pair<std::string, std::function<strip::Vector6c(const strip::ConditionResult&)>>> complex_vars{
      {"excitation", [](const strip::ConditionResult& r) { return r.excitation; }},
      {"froude_krylov", [](const strip::ConditionResult& r) { return r.froude_krylov; }},
      {"diffraction", [](const strip::ConditionResult& r) { return r.diffraction; }},
      {"diffraction_haskind", [](const strip::ConditionResult& r) { return r.diffraction_haskind; }},
      {"rao", [](const strip::ConditionResult& r) { return r.motions_at_g; }}};
  std::vector<std::pair<int, int>> complex_ids;
  for (const auto& [name, get] : complex_vars) {
    const std::string units = name == "rao" ? "m/m or rad/m" : "N/m or N m/m";
    const std::string description = name == "rao" ? "motions of G per unit wave amplitude" : name + " force per unit wave amplitude";
    complex_ids.emplace_back(nc.variable((name + "_re").c_str(), {ds, dh, dw, dm}, units, description + " (real part)"),
                             nc.variable((name + "_im").c_str(), {ds, dh, dw, dm}, units, description + " (imaginary part)"));
  }
  nc.end_definitions();
  nc.put(v_speed, run.speeds.data(), "speed");
  nc.put(v_heading, run.headings_deg.data(), "heading");
  nc.put(v_omega, run.omegas.data(), "omega");
  const std::vector<double> modes{1, 2, 3, 4, 5, 6};
  nc.put(v_mode, modes.data(), "mode");
  nc.put(v_jmode, modes.data(), "motion_mode");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> we, valid, a, b;
  for (const auto& r : run.results) {
    we.push_back(r.encounter_frequency);
    valid.push_back(r.valid ? 1.0 : 0.0);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        a.push_back(r.valid ? r.added_mass(i, j) : nan);
        b.push_back(r.valid ? r.damping(i, j) : nan);
      }
    }
  }
  nc.put(v_we, we.data(), "omega_e");
  nc.put(v_valid, valid.data(), "valid");
  nc.put(v_a, a.data(), "added_mass");
  nc.put(v_b, b.data(), "damping");
  for (std::size_t q = 0; q < complex_vars.size(); ++q) {
    std::vector<double> re, im;
    for (const auto& r : run.results) {
      const strip::Vector6c v = complex_vars[q].second(r);
      for (int i = 0; i < 6; ++i) {
        re.push_back(r.valid ? v(i).real() : nan);
        im.push_back(r.valid ? v(i).imag() : nan);
      }
    }
    nc.put(complex_ids[q].first, re.data(), complex_vars[q].first.c_str());
    nc.put(complex_ids[q].second, im.data(), complex_vars[q].first.c_str());
  }
  nc.close();
  atomic.commit();
}

void write_sea_csv(const std::filesystem::path& path, const std::vector<strip::SeaStateResult>& results) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "sea,spectrum,hs,tp,heading_deg,spreading,speed,quantity,unit,significant_amplitude,zero_crossing_period,"
           "most_probable_maximum,duration_h,m0,m2,m4,roll_velocity_std\n";
    for (const auto& r : results) {
      const auto& s = r.sea.spectrum;
      for (const auto& q : r.responses) {
        out << fmt::format("{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                           r.sea.name, spectrum_name(s.kind), s.significant_height, s.peak_period, s.mean_direction_deg,
                           s.spreading_exponent, r.sea.speed, q.quantity, q.unit, q.significant_amplitude(),
                           q.zero_crossing_period(), q.most_probable_maximum(r.sea.duration), r.sea.duration / 3600.0, q.m0,
                           q.m2, q.m4, r.roll_velocity_std);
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

}  // namespace seastrip::io
