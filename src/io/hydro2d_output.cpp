#include "seastrip/io/hydro2d_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "seastrip/core/constants.hpp"
#include "netcdf_writer.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

using bem2d::heave;
using bem2d::roll;
using bem2d::sway;

double phase_deg(std::complex<double> value) { return std::arg(value) * 180.0 / pi; }

const char* mode_digit(int mode) {
  static const char* digits[] = {"2", "3", "4"};
  return digits[mode];
}

std::vector<double> row_values(const bem2d::FrequencyResult& r) {
  const auto& a = r.added_mass;
  const auto& b = r.damping;
  const auto& f = r.excitation.front();
  std::vector<double> v{r.omega,         a(sway, sway),  a(sway, roll),  a(roll, sway),
                        a(heave, heave), a(roll, roll),  a(sway, heave), a(heave, roll),
                        b(sway, sway),   b(sway, roll),  b(roll, sway),  b(heave, heave),
                        b(roll, roll),   b(sway, heave), b(heave, roll), std::abs(f.total(sway)),
                        std::abs(f.total(heave)), std::abs(f.total(roll))};
  v.insert(v.end(), {a(heave, sway), a(roll, heave), b(heave, sway), b(roll, heave)});
  for (int m = 0; m < 3; ++m) v.push_back(phase_deg(f.total(m)));
  for (const auto* part : {&f.froude_krylov, &f.diffraction}) {
    for (int m = 0; m < 3; ++m) {
      v.push_back((*part)(m).real());
      v.push_back((*part)(m).imag());
    }
  }
  for (int m = 0; m < 3; ++m) v.push_back(std::abs(f.total_haskind(m)));
  for (int m = 0; m < 3; ++m) v.push_back(std::abs(r.far_field_port(m)));
  for (int m = 0; m < 3; ++m) v.push_back(std::abs(r.far_field_starboard(m)));
  v.push_back(r.wave_number);
  return v;
}


}  // namespace

std::vector<std::string> hydro2d_csv_columns() {
  std::vector<std::string> columns{"omega", "a22", "a24", "a42", "a33", "a44", "a23", "a34", "b22",
                                   "b24",   "b42", "b33", "b44", "b23", "b34", "absF2", "absF3",
                                   "absF4", "a32", "a43", "b32", "b43"};
  for (int m = 0; m < 3; ++m) columns.push_back(fmt::format("phaseF{}_deg", mode_digit(m)));
  for (const char* part : {"fk", "diff"}) {
    for (int m = 0; m < 3; ++m) {
      columns.push_back(fmt::format("F{}_{}_re", mode_digit(m), part));
      columns.push_back(fmt::format("F{}_{}_im", mode_digit(m), part));
    }
  }
  for (int m = 0; m < 3; ++m) columns.push_back(fmt::format("absF{}_haskind", mode_digit(m)));
  for (int m = 0; m < 3; ++m) columns.push_back(fmt::format("Abar{}_port", mode_digit(m)));
  for (int m = 0; m < 3; ++m) columns.push_back(fmt::format("Abar{}_starboard", mode_digit(m)));
  columns.push_back("wave_number");
  return columns;
}

void write_hydro2d_csv(const std::filesystem::path& path, const scenario::SectionHydrodynamicsResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    const auto columns = hydro2d_csv_columns();
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
    out << '\n';
    for (const auto& result : run.results) {
      const auto values = row_values(result);
      if (values.size() != columns.size()) {
        throw std::logic_error(fmt::format("hydro2d CSV: {} values for {} columns", values.size(), columns.size()));
      }
      for (std::size_t c = 0; c < values.size(); ++c) out << (c ? "," : "") << fmt::format("{:.10g}", values[c]);
      out << '\n';
    }
  });
}

std::filesystem::path infinite_frequency_csv_path(const std::filesystem::path& result) {
  std::filesystem::path path = result;
  path.replace_filename(result.stem().string() + "_inf.csv");
  return path;
}

void write_hydro2d_infinite_csv(const std::filesystem::path& path, const scenario::SectionHydrodynamicsResult& run) {
  const auto& a = run.infinite_frequency_added_mass;
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "a22,a24,a42,a33,a44,a23,a34,a32,a43\n";
    out << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                       a(sway, sway), a(sway, roll), a(roll, sway), a(heave, heave), a(roll, roll),
                       a(sway, heave), a(heave, roll), a(heave, sway), a(roll, heave));
  });
}

std::filesystem::path elevation_csv_path(const std::filesystem::path& result) {
  std::filesystem::path path = result;
  path.replace_filename(result.stem().string() + "_elevation.csv");
  return path;
}

void write_hydro2d_elevation_csv(const std::filesystem::path& path, const scenario::SectionHydrodynamicsResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "omega,y,eta2_re,eta2_im,eta3_re,eta3_im,eta4_re,eta4_im,etaD_re,etaD_im\n";
    for (const auto& r : run.results) {
      for (std::size_t q = 0; q < run.elevation_points_y.size(); ++q) {
        out << fmt::format("{:.10g},{:.10g}", r.omega, run.elevation_points_y[q]);
        for (int m = 0; m < 3; ++m) {
          const auto eta = r.radiated_elevation(static_cast<Eigen::Index>(q), m);
          out << fmt::format(",{:.10g},{:.10g}", eta.real(), eta.imag());
        }
        const auto diffracted = r.excitation.front().diffracted_elevation[q];
        out << fmt::format(",{:.10g},{:.10g}\n", diffracted.real(), diffracted.imag());
      }
    }
  });
}

void write_hydro2d_netcdf(const std::filesystem::path& path, const scenario::SectionHydrodynamicsResult& run) {
  AtomicPath atomic(path);
  detail::NetcdfWriter nc(atomic.temporary(), path);
  const auto n_freq = run.results.size();
  const int dim_omega = nc.dimension("omega", n_freq);
  const int dim_mode = nc.dimension("mode", 3);
  const int dim_motion = nc.dimension("motion_mode", 3);
  nc.global_text("title", "seastrip hydro2d: 2D section hydrodynamics (Frank close-fit)");
  nc.provenance("hydro2d of " + run.section_source);
  nc.global_text("section", run.section_source);
  nc.global_text("conventions",
                 "per unit length, SI; time factor exp(+i omega t); phases relative to the incident "
                 "wave crest at the origin; y to port, z up; modes 2 sway, 3 heave, 4 roll (about "
                 "reference_point, positive starboard down); matrices [omega, force mode, motion mode]");
  nc.global_text("irregular_frequency_lid", run.lid_panels > 0 ? "on" : "off");
  nc.global_numbers("water_density", {run.water_density});
  nc.global_numbers("gravity", {run.gravity});
  nc.global_numbers("heading_deg", {run.heading_deg});
  nc.global_numbers("reference_point_yz", {run.reference_point.y, run.reference_point.z});
  nc.global_integers("hull_panels", {run.hull_panels});
  nc.global_integers("lid_panels", {run.lid_panels});
  if (!run.irregular_frequencies.empty()) nc.global_numbers("estimated_irregular_frequencies", run.irregular_frequencies);

  const int v_omega = nc.variable("omega", {dim_omega}, "rad/s", "wave frequency");
  const int v_mode = nc.variable("mode", {dim_mode}, "1", "mode number (2 sway, 3 heave, 4 roll)");
  const int v_a = nc.variable("added_mass", {dim_omega, dim_mode, dim_motion}, "SI per unit length", "added mass a_kj");
  const int v_b = nc.variable("damping", {dim_omega, dim_mode, dim_motion}, "SI per unit length", "damping b_kj");
  const int v_ainf = nc.variable("added_mass_infinite_frequency", {dim_mode, dim_motion}, "SI per unit length",
                                 "infinite-frequency added mass");
  struct ComplexVariable {
    const char* name;
    int re = 0;
    int im = 0;
  };
  ComplexVariable complex_vars[] = {{"excitation"}, {"excitation_froude_krylov"}, {"excitation_diffraction"},
                                    {"excitation_haskind"}, {"far_field_port"}, {"far_field_starboard"}};
  for (auto& v : complex_vars) {
    const bool far = std::string(v.name).rfind("far_field", 0) == 0;
    const std::string units = far ? "m per unit motion amplitude" : "N/m (N m/m) per m wave amplitude";
    v.re = nc.variable((std::string(v.name) + "_re").c_str(), {dim_omega, dim_mode}, units,
                       std::string(v.name) + ", real part");
    v.im = nc.variable((std::string(v.name) + "_im").c_str(), {dim_omega, dim_mode}, units,
                       std::string(v.name) + ", imaginary part");
  }
  nc.end_definitions();

  std::vector<double> omega(n_freq);
  std::vector<double> a(n_freq * 9), b(n_freq * 9);
  std::vector<std::vector<double>> re(6, std::vector<double>(n_freq * 3)), im(6, std::vector<double>(n_freq * 3));
  for (std::size_t f = 0; f < n_freq; ++f) {
    const auto& r = run.results[f];
    omega[f] = r.omega;
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < 3; ++j) {
        a[f * 9 + k * 3 + j] = r.added_mass(k, j);
        b[f * 9 + k * 3 + j] = r.damping(k, j);
      }
      const auto& e = r.excitation.front();
      const std::complex<double> values[] = {e.total(k), e.froude_krylov(k), e.diffraction(k),
                                             e.total_haskind(k), r.far_field_port(k), r.far_field_starboard(k)};
      for (int v = 0; v < 6; ++v) {
        re[v][f * 3 + k] = values[v].real();
        im[v][f * 3 + k] = values[v].imag();
      }
    }
  }
  const double modes[] = {2.0, 3.0, 4.0};
  double ainf[9];
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 3; ++j) ainf[k * 3 + j] = run.infinite_frequency_added_mass(k, j);
  }
  nc.put(v_omega, omega.data(), "writing omega");
  nc.put(v_mode, modes, "writing mode");
  nc.put(v_a, a.data(), "writing added_mass");
  nc.put(v_b, b.data(), "writing damping");
  nc.put(v_ainf, ainf, "writing added_mass_infinite_frequency");
  for (int v = 0; v < 6; ++v) {
    nc.put(complex_vars[v].re, re[v].data(), complex_vars[v].name);
    nc.put(complex_vars[v].im, im[v].data(), complex_vars[v].name);
  }
  nc.close();
  atomic.commit();
}

}  // namespace seastrip::io
