#include "seastrip/io/motions2d_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "seastrip/core/constants.hpp"
#include "netcdf_writer.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

double phase_deg(std::complex<double> value) { return std::arg(value) * 180.0 / pi; }

Eigen::Vector3cd motion_of_g(const scenario::SectionMotionsResult& run, const motions2d::MotionResult& r) {
  return motions2d::motion_of_point(r.rao, run.reference_point, run.body.centre_of_gravity);
}

std::vector<double> row_values(const scenario::SectionMotionsResult& run, double amplitude, const motions2d::MotionResult& r) {
  const Eigen::Vector3cd x = motion_of_g(run, r);
  const auto& d = r.roll_damping;
  return {r.omega,
          std::abs(x(0)), phase_deg(x(0)), std::abs(x(1)), phase_deg(x(1)), std::abs(x(2)), phase_deg(x(2)),
          d.total(),
          amplitude, r.wave_number, std::abs(x(2)) / r.wave_number, r.roll_amplitude * 180.0 / pi,
          d.wave, d.friction, d.eddy, d.bilge_keel_normal + d.bilge_keel_hull_pressure, d.user,
          static_cast<double>(r.iterations),
          x(0).real(), x(0).imag(), x(1).real(), x(1).imag(), x(2).real(), x(2).imag()};
}

}  // namespace

std::vector<std::string> motions2d_csv_columns() {
  return {"omega",          "sway_amp",          "sway_phase_deg",        "heave_amp",
          "heave_phase_deg", "roll_amp",          "roll_phase_deg",        "roll_damping_total",
          "wave_amplitude",  "wave_number",       "roll_per_wave_slope",   "roll_amplitude_deg",
          "roll_damping_wave", "roll_damping_friction", "roll_damping_eddy", "roll_damping_bilge_keels",
          "roll_damping_user", "iterations",      "sway_re",               "sway_im",
          "heave_re",        "heave_im",          "roll_re",               "roll_im"};
}

void write_motions2d_csv(const std::filesystem::path& path, const scenario::SectionMotionsResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    const auto columns = motions2d_csv_columns();
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
    out << '\n';
    for (std::size_t a = 0; a < run.results.size(); ++a) {
      for (const auto& r : run.results[a]) {
        const auto values = row_values(run, run.wave_amplitudes[a], r);
        for (std::size_t c = 0; c < values.size(); ++c) out << (c ? "," : "") << fmt::format("{:.10g}", values[c]);
        out << '\n';
      }
    }
  });
}

void write_motions2d_netcdf(const std::filesystem::path& path, const scenario::SectionMotionsResult& run) {
  AtomicPath atomic(path);
  detail::NetcdfWriter nc(atomic.temporary(), path);
  const std::size_t n_amplitude = run.wave_amplitudes.size();
  const std::size_t n_omega = run.omegas.size();
  const int dim_amplitude = nc.dimension("wave_amplitude", n_amplitude);
  const int dim_omega = nc.dimension("omega", n_omega);
  nc.global_text("title", "seastrip motions2d: sway, heave and roll of a 2D section in regular waves");
  nc.provenance("motions2d of " + run.case_source);
  nc.global_text("case", run.case_source);
  nc.global_text("section", run.section_source);
  nc.global_text("conventions",
                 "SI; time factor exp(+i omega t); phases relative to the incident wave crest at the origin; y to "
                 "port, z up; sway and heave of the centre of gravity, roll about it (positive starboard down); "
                 "roll damping per metre of section about G");
  nc.global_text("roll_damping_model", to_string(run.roll_damping_model));
  nc.global_numbers("water_density", {run.water_density});
  nc.global_numbers("gravity", {run.gravity});
  nc.global_numbers("heading_deg", {run.heading_deg});
  nc.global_numbers("mass_per_length", {run.body.mass});
  nc.global_numbers("z_g", {run.body.centre_of_gravity.z});
  nc.global_numbers("roll_inertia_about_g_per_length", {run.body.roll_inertia_about_g});
  nc.global_numbers("metacentric_height", {run.metacentric_height});
  nc.global_numbers("heave_natural_frequency", {run.natural.heave});
  nc.global_numbers("roll_natural_frequency", {run.natural.roll});

  const int v_amplitude = nc.variable("wave_amplitude", {dim_amplitude}, "m", "incident wave amplitude");
  const int v_omega = nc.variable("omega", {dim_omega}, "rad/s", "wave frequency");
  const int v_k = nc.variable("wave_number", {dim_omega}, "rad/m", "deep-water wave number");
  struct Field {
    const char* name;
    const char* units;
    const char* description;
    int var = 0;
  };
  Field fields[] = {
      {"sway_re", "m/m", "sway of G per unit wave amplitude, real part"},
      {"sway_im", "m/m", "sway of G per unit wave amplitude, imaginary part"},
      {"heave_re", "m/m", "heave of G per unit wave amplitude, real part"},
      {"heave_im", "m/m", "heave of G per unit wave amplitude, imaginary part"},
      {"roll_re", "rad/m", "roll per unit wave amplitude, real part"},
      {"roll_im", "rad/m", "roll per unit wave amplitude, imaginary part"},
      {"roll_amplitude", "rad", "roll amplitude at the wave amplitude"},
      {"roll_damping_wave", "N m s/rad/m", "wave (BEM) roll damping about G"},
      {"roll_damping_friction", "N m s/rad/m", "Kato skin-friction roll damping"},
      {"roll_damping_eddy", "N m s/rad/m", "Ikeda eddy-making roll damping"},
      {"roll_damping_bilge_keels", "N m s/rad/m", "bilge-keel roll damping (normal force + hull pressure)"},
      {"roll_damping_user", "N m s/rad/m", "user linear + quadratic roll damping, equivalent linear"},
      {"roll_damping_total", "N m s/rad/m", "total equivalent linear roll damping about G"},
      {"iterations", "1", "solutions of the equations in the equivalent linearisation"},
  };
  for (auto& f : fields) f.var = nc.variable(f.name, {dim_amplitude, dim_omega}, f.units, f.description);
  nc.end_definitions();

  std::vector<double> k(n_omega);
  for (std::size_t f = 0; f < n_omega && !run.results.empty(); ++f) k[f] = run.results[0][f].wave_number;
  std::vector<std::vector<double>> data(std::size(fields), std::vector<double>(n_amplitude * n_omega));
  for (std::size_t a = 0; a < n_amplitude; ++a) {
    for (std::size_t f = 0; f < n_omega; ++f) {
      const auto& r = run.results[a][f];
      const Eigen::Vector3cd x = motion_of_g(run, r);
      const auto& d = r.roll_damping;
      const double values[] = {x(0).real(), x(0).imag(), x(1).real(), x(1).imag(), x(2).real(), x(2).imag(),
                               r.roll_amplitude, d.wave, d.friction, d.eddy,
                               d.bilge_keel_normal + d.bilge_keel_hull_pressure, d.user, d.total(),
                               static_cast<double>(r.iterations)};
      for (std::size_t v = 0; v < std::size(fields); ++v) data[v][a * n_omega + f] = values[v];
    }
  }
  nc.put(v_amplitude, run.wave_amplitudes.data(), "writing wave_amplitude");
  nc.put(v_omega, run.omegas.data(), "writing omega");
  nc.put(v_k, k.data(), "writing wave_number");
  for (std::size_t v = 0; v < std::size(fields); ++v) nc.put(fields[v].var, data[v].data(), fields[v].name);
  nc.close();
  atomic.commit();
}

}  // namespace seastrip::io
