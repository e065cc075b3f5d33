// WAMIT numeric output files of a `rao` result (io/wamit.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "seastrip/io/atomic_file.hpp"
#include "seastrip/io/wamit.hpp"

namespace seastrip::io {
namespace {

struct RadiationRow {
  double period = 0.0;  ///< -1 zero frequency, 0 infinite frequency
  strip::Matrix6 added_mass = strip::Matrix6::Zero();
  std::optional<strip::Matrix6> damping;
  double omega = 0.0;
};
struct ForceRow {
  double period = 0.0;
  double heading_deg = 0.0;
  strip::Vector6c force = strip::Vector6c::Zero();
};
struct SpeedTables {
  std::vector<RadiationRow> radiation;
  double lowest_omega = 0.0;  ///< the frequency whose A the PER = -1 rows repeat
  std::size_t left_out = 0;   ///< conditions rejected or with omega_e <= 0
  std::vector<ForceRow> excitation, froude_krylov, scattering;
};

// Powers of ulen: 0-based modes 3..5 are rotations.
int rotations(int i, int j) { return static_cast<int>(i >= 3) + static_cast<int>(j >= 3); }

// The valid conditions of speed s with omega_e > 0, by ascending omega_e, heading.
std::vector<std::size_t> exportable(const scenario::ShipRaoResult& run, std::size_t s, SpeedTables& out) {
  std::vector<std::size_t> kept;
  std::size_t left_out = 0;
  for (std::size_t h = 0; h < run.headings_deg.size(); ++h) {
    for (std::size_t w = 0; w < run.omegas.size(); ++w) {
      const std::size_t c = run.index(s, h, w);
      const auto& r = run.results[c];
      if (r.valid && r.encounter_frequency > 0.0) {
        kept.push_back(c);
      } else {
        ++left_out;
      }
    }
  }
  out.left_out = left_out;
  std::stable_sort(kept.begin(), kept.end(), [&](std::size_t a, std::size_t b) {
    return run.results[a].encounter_frequency < run.results[b].encounter_frequency;
  });
  return kept;
}

SpeedTables tables_at_speed(const scenario::ShipRaoResult& run, std::size_t s) {
  SpeedTables t;
  const auto kept = exportable(run, s, t);
  for (std::size_t c : kept) {
    const auto& r = run.results[c];
    const double omega = r.encounter_frequency;
    const double period = 2.0 * pi / omega;
    // One .1 row per distinct omega_e (at zero speed the headings share every frequency).
    if (t.radiation.empty() || omega > t.radiation.back().omega * (1.0 + 1e-9)) {
      t.radiation.push_back({period, r.added_mass, r.damping, omega});
    }
    t.excitation.push_back({period, r.condition.heading_deg, r.excitation});
    t.froude_krylov.push_back({period, r.condition.heading_deg, r.froude_krylov});
    t.scattering.push_back({period, r.condition.heading_deg, strip::Vector6c(r.excitation - r.froude_krylov)});
  }
  // WAMIT's order: periods in the order of the run, headings within a period.
  const auto by_period = [](const ForceRow& a, const ForceRow& b) {
    return a.period != b.period ? a.period > b.period : a.heading_deg < b.heading_deg;
  };
  for (auto* rows : {&t.excitation, &t.froude_krylov, &t.scattering}) std::stable_sort(rows->begin(), rows->end(), by_period);
  if (!t.radiation.empty()) {
    std::vector<RadiationRow> limits;
    limits.push_back({-1.0, t.radiation.front().added_mass, std::nullopt, 0.0});
    t.lowest_omega = t.radiation.front().omega;
    if (run.infinite_added_mass) limits.push_back({0.0, *run.infinite_added_mass, std::nullopt, 0.0});
    t.radiation.insert(t.radiation.begin(), limits.begin(), limits.end());
  }
  return t;
}

std::string format_radiation(const std::vector<RadiationRow>& rows, double rho, double ulen) {
  std::string out;
  for (const auto& row : rows) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const double scale = rho * std::pow(ulen, 3 + rotations(i, j));
        const double a = row.added_mass(i, j) / scale;
        if (row.damping) {
          const double b = (*row.damping)(i, j) / (scale * 2.0 * pi / row.period);
          fmt::format_to(std::back_inserter(out), "{:17.9E} {:5d} {:5d} {:17.9E} {:17.9E}\n", row.period, i + 1, j + 1, a, b);
        } else {
          fmt::format_to(std::back_inserter(out), "{:17.9E} {:5d} {:5d} {:17.9E}\n", row.period, i + 1, j + 1, a);
        }
      }
    }
  }
  return out;
}

std::string format_forces(const std::vector<ForceRow>& rows, double rho, double g, double ulen) {
  std::string out;
  for (const auto& row : rows) {
    for (int i = 0; i < 6; ++i) {
      const std::complex<double> x = row.force(i) / (rho * g * std::pow(ulen, i < 3 ? 2 : 3));
      fmt::format_to(std::back_inserter(out), "{:17.9E} {:17.9E} {:5d} {:17.9E} {:17.9E} {:17.9E} {:17.9E}\n", row.period,
                     row.heading_deg, i + 1, std::abs(x), std::arg(x) * 180.0 / pi, x.real(), x.imag());
    }
  }
  return out;
}

std::string format_hydrostatics(const strip::Matrix6& c, double rho, double g, double ulen) {
  std::string out;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      fmt::format_to(std::back_inserter(out), "{:5d} {:5d} {:17.9E}\n", i + 1, j + 1, c(i, j) / (rho * g * std::pow(ulen, 2 + rotations(i, j))));
    }
  }
  return out;
}

}  // namespace

std::optional<WamitFileKind> wamit_file_kind(const std::filesystem::path& path) {
  return parse_enum<WamitFileKind>(path.extension().string());
}

std::filesystem::path wamit_path_at_speed(const std::filesystem::path& path, double speed) {
  std::string label = fmt::format("{:.2f}", speed);
  std::replace(label.begin(), label.end(), '.', 'p');
  auto name = path.stem().string() + "_U" + label + path.extension().string();
  return path.parent_path() / name;
}

WamitExport write_wamit(const std::filesystem::path& path, const scenario::ShipRaoResult& run, double ulen) {
  const auto kind = wamit_file_kind(path);
  if (!kind) throw InputError({{"--out", 0, "output file", path.string(), "WAMIT files end in .1, .3, .3fk, .3sc or .hst"}});
  if (!(ulen > 0.0) || !std::isfinite(ulen)) throw InputError({{"output", 0, "wamit_ulen", fmt::format("{}", ulen), "must be > 0 m"}});
  WamitExport out;
  const bool one_zero_speed = run.speeds.size() == 1 && run.speeds.front() == 0.0;
  const double rho = run.water_density, g = run.gravity;
  for (std::size_t s = 0; s < run.speeds.size(); ++s) {
    const auto target = one_zero_speed ? path : wamit_path_at_speed(path, run.speeds[s]);
    std::string text;
    if (*kind == WamitFileKind::hydrostatics) {
      text = format_hydrostatics(run.restoring, rho, g, ulen);
    } else {
      const auto tables = tables_at_speed(run, s);
      if (tables.left_out > 0) {
        out.notes.push_back(fmt::format("{}: {} conditions left out (rejected, or omega_e <= 0: following waves overtaking the ship)",
                                        target.string(), tables.left_out));
      }
      switch (*kind) {
        case WamitFileKind::radiation: text = format_radiation(tables.radiation, rho, ulen); break;
        case WamitFileKind::excitation: text = format_forces(tables.excitation, rho, g, ulen); break;
        case WamitFileKind::froude_krylov: text = format_forces(tables.froude_krylov, rho, g, ulen); break;
        default: text = format_forces(tables.scattering, rho, g, ulen); break;
      }
      if (*kind == WamitFileKind::radiation && tables.lowest_omega > 0.0) {
        out.notes.push_back(fmt::format("{}: the PER = -1 (zero frequency) rows repeat A at the lowest frequency, "
                                        "omega_e = {:.4g} rad/s (strip theory has no finite A(0))",
                                        target.string(), tables.lowest_omega));
      }
    }
    write_text_file_atomically(target, [&](std::ostream& o) { o << text; });
    out.files.push_back(target);
  }
  return out;
}

}  // namespace seastrip::io
