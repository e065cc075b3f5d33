#include "seastrip/io/motions2d_output.hpp"

#include <fmt/format.h>
#include <netcdf.h>

#include <cmath>
#include <stdexcept>

#include "seastrip/core/constants.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

double phase_deg(std::complex<double> value) { return std::arg(value) * 180.0 / pi; }

Eigen::Vector3cd motion_of_g(const Motions2dRun& run, const motions2d::MotionResult& r) {
  return motions2d::motion_of_point(r.rao, run.reference_point, run.body.centre_of_gravity);
}

std::vector<double> row_values(const Motions2dRun& run, double amplitude, const motions2d::MotionResult& r) {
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

struct NetcdfFile {
  int id = -1;
  ~NetcdfFile() {
    if (id >= 0) nc_close(id);
  }
};

void check(int status, const std::filesystem::path& path, const char* what) {
  if (status != NC_NOERR) {
    throw std::runtime_error(fmt::format("{}: netCDF error while {}: {}", path.string(), what, nc_strerror(status)));
  }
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

void write_motions2d_csv(const std::filesystem::path& path, const Motions2dRun& run) {
  write_text_file_atomically(path, [&](std::ostream& out) {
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

void write_motions2d_netcdf(const std::filesystem::path& path, const Motions2dRun& run) {
  AtomicPath atomic(path);
  {
    NetcdfFile file;
    check(nc_create(atomic.temporary().c_str(), NC_CLOBBER | NC_NETCDF4 | NC_CLASSIC_MODEL, &file.id), path,
          "creating the file");
    const int id = file.id;
    const std::size_t n_amplitude = run.wave_amplitudes.size();
    const std::size_t n_omega = run.omegas.size();
    int dim_amplitude = 0;
    int dim_omega = 0;
    check(nc_def_dim(id, "wave_amplitude", n_amplitude, &dim_amplitude), path, "defining dimensions");
    check(nc_def_dim(id, "omega", n_omega, &dim_omega), path, "defining dimensions");
    const auto text_attribute = [&](int var, const char* name, const std::string& value) {
      check(nc_put_att_text(id, var, name, value.size(), value.c_str()), path, "writing attributes");
    };
    const auto number_attribute = [&](const char* name, double value) {
      check(nc_put_att_double(id, NC_GLOBAL, name, NC_DOUBLE, 1, &value), path, "writing attributes");
    };
    const auto define = [&](const char* name, std::vector<int> dims, const std::string& units,
                            const std::string& description) {
      int var = 0;
      check(nc_def_var(id, name, NC_DOUBLE, static_cast<int>(dims.size()), dims.data(), &var), path, name);
      text_attribute(var, "units", units);
      text_attribute(var, "long_name", description);
      return var;
    };
    text_attribute(NC_GLOBAL, "title", "seastrip motions2d: sway, heave and roll of a 2D section in regular waves");
    text_attribute(NC_GLOBAL, "case", run.case_source);
    text_attribute(NC_GLOBAL, "section", run.section_source);
    text_attribute(NC_GLOBAL, "conventions",
                   "SI; time factor exp(+i omega t); phases relative to the incident wave crest at the origin; y to "
                   "port, z up; sway and heave of the centre of gravity, roll about it (positive starboard down); "
                   "roll damping per metre of section about G");
    text_attribute(NC_GLOBAL, "roll_damping_model", run.roll_damping_model);
    number_attribute("water_density", run.water_density);
    number_attribute("gravity", run.gravity);
    number_attribute("heading_deg", run.heading_deg);
    number_attribute("mass_per_length", run.body.mass);
    number_attribute("z_g", run.body.centre_of_gravity.z);
    number_attribute("roll_inertia_about_g_per_length", run.body.roll_inertia_about_g);
    number_attribute("metacentric_height", run.metacentric_height);
    number_attribute("heave_natural_frequency", run.natural.heave);
    number_attribute("roll_natural_frequency", run.natural.roll);

    const int v_amplitude = define("wave_amplitude", {dim_amplitude}, "m", "incident wave amplitude");
    const int v_omega = define("omega", {dim_omega}, "rad/s", "wave frequency");
    const int v_k = define("wave_number", {dim_omega}, "rad/m", "deep-water wave number");
    const std::vector<int> grid{dim_amplitude, dim_omega};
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
    for (auto& f : fields) f.var = define(f.name, grid, f.units, f.description);
    check(nc_enddef(id), path, "finishing the header");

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
    check(nc_put_var_double(id, v_amplitude, run.wave_amplitudes.data()), path, "writing wave_amplitude");
    check(nc_put_var_double(id, v_omega, run.omegas.data()), path, "writing omega");
    check(nc_put_var_double(id, v_k, k.data()), path, "writing wave_number");
    for (std::size_t v = 0; v < std::size(fields); ++v) {
      check(nc_put_var_double(id, fields[v].var, data[v].data()), path, fields[v].name);
    }
    check(nc_close(id), path, "closing the file");
    file.id = -1;
  }
  atomic.commit();
}

}  // namespace seastrip::io
