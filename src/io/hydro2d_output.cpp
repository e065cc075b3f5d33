#include "seastrip/io/hydro2d_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "seastrip/bem2d/drift.hpp"
#include "seastrip/core/constants.hpp"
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

std::vector<double> row_values(const bem2d::FrequencyResult& r, double rho, double g) {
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
  v.push_back(r.propagating_wave_number);  // k of the waves: omega^2 / g in deep water, k tanh kh = omega^2 / g in depth h
  // Beam seas: the fixed section's far-field waves and mean drift force (empty cells otherwise).
  if (bem2d::is_beam_sea_heading(f.heading_deg)) {
    const auto waves = bem2d::fixed_section_waves(r, 0);
    v.insert(v.end(), {std::abs(waves.reflected), std::abs(waves.transmitted), waves.direction * bem2d::far_field_drift_force(waves, rho, g),
                       f.mean_drift_fixed(0), f.mean_drift_fixed(1)});
  } else {
    v.insert(v.end(), 5, std::numeric_limits<double>::quiet_NaN());
  }
  return v;
}

// A value, or an empty cell for a quantity the case does not define (NaN marks it).
std::string cell(double value) { return std::isnan(value) ? std::string() : fmt::format("{:.10g}", value); }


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
  columns.insert(columns.end(), {"reflection", "transmission", "drift_far_field", "drift_near_field", "drift_near_field_z"});
  return columns;
}

void write_hydro2d_csv(const std::filesystem::path& path, const scenario::SectionHydrodynamicsResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    const auto columns = hydro2d_csv_columns();
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
    out << '\n';
    for (const auto& result : run.results) {
      const auto values = row_values(result, run.water_density, run.gravity);
      if (values.size() != columns.size()) {
        throw std::logic_error(fmt::format("hydro2d CSV: {} values for {} columns", values.size(), columns.size()));
      }
      for (std::size_t c = 0; c < values.size(); ++c) out << (c ? "," : "") << cell(values[c]);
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

}  // namespace seastrip::io
