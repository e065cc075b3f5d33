// WAMIT numeric output files read as a hydrodynamic database (io/wamit.hpp), strictly: every
// problem with its file and line.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "input_file.hpp"
#include "seastrip/core/limits.hpp"
#include "seastrip/io/wamit.hpp"

namespace seastrip::io {
namespace {

using hydrodb::Matrix6;
using hydrodb::Vector6c;

// An IssueList that keeps the first `limit` problems and counts the rest (a broken file of
// 10,000 rows should not print 10,000 lines).
class Problems {
 public:
  void add(const std::string& source, int line, const std::string& field, const std::string& value, const std::string& rule) {
    if (count_++ < limit) issues_.add({source, line, field, value, rule});
  }
  void throw_if_any() {
    if (count_ > limit) issues_.add({"", 0, "", "", fmt::format("and {} more problems like these", count_ - limit)});
    issues_.throw_if_any();
  }

 private:
  static constexpr std::size_t limit = 30;
  IssueList issues_;
  std::size_t count_ = 0;
};

struct Row {
  int line = 0;
  std::vector<double> fields;
  std::string text;
};

// A number as WAMIT writes it (Fortran 'D' exponents too).
std::optional<double> to_number(std::string token) {
  std::replace(token.begin(), token.end(), 'D', 'E');
  std::replace(token.begin(), token.end(), 'd', 'e');
  double value = 0.0;
  const char* first = token.data();
  if (!token.empty() && token.front() == '+') ++first;
  const auto [end, error] = std::from_chars(first, token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// The non-blank lines of a file as rows of numbers with `min_fields` to `max_fields` fields.
std::vector<Row> numeric_rows(const WamitText& file, std::size_t min_fields, std::size_t max_fields, const char* layout,
                              Problems& problems) {
  std::vector<Row> rows;
  std::istringstream lines(file.text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream tokens(line);
    std::vector<std::string> fields;
    for (std::string t; tokens >> t;) fields.push_back(t);
    if (fields.empty()) continue;
    Row row{number, {}, line};
    if (fields.size() < min_fields || fields.size() > max_fields) {
      problems.add(file.source, number, layout, line, fmt::format("expected {} numbers, found {}", layout, fields.size()));
      continue;
    }
    bool ok = true;
    for (const auto& f : fields) {
      const auto v = to_number(f);
      if (!v) {
        problems.add(file.source, number, layout, f, "not a finite number");
        ok = false;
        break;
      }
      row.fields.push_back(*v);
    }
    if (ok) rows.push_back(std::move(row));
  }
  return rows;
}

// A mode index I or J: an integer 1..6 (0-based on return), or an error.
std::optional<int> mode_index(const WamitText& file, const Row& row, double value, const char* name, Problems& problems) {
  if (value != std::round(value) || value < 1.0) {
    problems.add(file.source, row.line, name, fmt::format("{:g}", value), "must be a mode number 1..6");
    return std::nullopt;
  }
  if (value > 6.0) {
    problems.add(file.source, row.line, name, fmt::format("{:g}", value),
                 "modes beyond 6 (several bodies, or generalised modes) are not supported: give one rigid body");
    return std::nullopt;
  }
  return static_cast<int>(value) - 1;
}

int rotations(int i, int j) { return static_cast<int>(i >= 3) + static_cast<int>(j >= 3); }

// The rows of each period in order of appearance; each period's rows together, periods monotonic.
class PeriodOrder {
 public:
  PeriodOrder(const WamitText& file, Problems& problems) : file_(file), problems_(problems) {}
  /// The block index of `period` on `row`, or none when the order is broken.
  std::optional<std::size_t> block(double period, const Row& row) {
    if (!periods_.empty() && period == periods_.back()) return periods_.size() - 1;
    const auto seen = std::find(periods_.begin(), periods_.end(), period);
    if (seen != periods_.end()) {
      problems_.add(file_.source, row.line, "PER", fmt::format("{:g}", period),
                    fmt::format("the rows of this period are not together (it also appears from line {})",
                                first_lines_[static_cast<std::size_t>(seen - periods_.begin())]));
      return std::nullopt;
    }
    if (periods_.size() >= 2 && (period > periods_.back()) != (periods_.back() > periods_[periods_.size() - 2])) {
      problems_.add(file_.source, row.line, "PER", fmt::format("{:g} after {:g}", period, periods_.back()),
                    "the periods must be monotonic (all increasing or all decreasing)");
      return std::nullopt;
    }
    periods_.push_back(period);
    first_lines_.push_back(row.line);
    return periods_.size() - 1;
  }
  [[nodiscard]] const std::vector<double>& periods() const { return periods_; }
  [[nodiscard]] int first_line(std::size_t block) const { return first_lines_[block]; }

 private:
  const WamitText& file_;
  Problems& problems_;
  std::vector<double> periods_;
  std::vector<int> first_lines_;
};

struct RadiationBlock {
  Matrix6 added_mass = Matrix6::Zero(), damping = Matrix6::Zero();
  std::array<int, 36> line{};  ///< line of each entry (0: absent)
  int first_line = 0;
};

struct RadiationTable {
  std::vector<double> periods;  ///< positive, in file order
  std::vector<RadiationBlock> blocks;
  std::optional<RadiationBlock> zero, infinite;
};

// One .1 row into its block (A and B made dimensional).
void add_radiation_row(const WamitText& file, const Row& row, RadiationBlock& block, double omega, double rho, double ulen,
                       Problems& problems) {
  const auto i = mode_index(file, row, row.fields[1], "I", problems);
  const auto j = mode_index(file, row, row.fields[2], "J", problems);
  if (!i || !j) return;
  const auto entry = static_cast<std::size_t>(*i * 6 + *j);
  if (block.line[entry] != 0) {
    problems.add(file.source, row.line, "I J", fmt::format("{} {}", *i + 1, *j + 1),
                 fmt::format("duplicate entry for PER {:g} (first on line {})", row.fields[0], block.line[entry]));
    return;
  }
  block.line[entry] = row.line;
  if (block.first_line == 0) block.first_line = row.line;
  const double scale = rho * std::pow(ulen, 3 + rotations(*i, *j));
  block.added_mass(*i, *j) = row.fields[3] * scale;
  if (omega > 0.0) block.damping(*i, *j) = row.fields[4] * scale * omega;
}

void check_diagonals(const WamitText& file, const RadiationBlock& block, const std::string& what, Problems& problems) {
  for (int k = 0; k < 6; ++k) {
    if (block.line[static_cast<std::size_t>(k * 7)] == 0) {
      problems.add(file.source, block.first_line, "I J", fmt::format("{} {}", k + 1, k + 1),
                   fmt::format("{} has no diagonal entry for mode {}: the database must cover the six rigid-body modes", what, k + 1));
    }
  }
}

RadiationTable parse_radiation(const WamitText& file, double rho, double ulen, Problems& problems) {
  RadiationTable table;
  PeriodOrder order(file, problems);
  for (const auto& row : numeric_rows(file, 4, 5, "PER I J Abar [Bbar]", problems)) {
    const double period = row.fields[0];
    if (period == -1.0 || period == 0.0) {
      auto& limit = period == 0.0 ? table.infinite : table.zero;
      if (!limit) limit.emplace();
      add_radiation_row(file, row, *limit, 0.0, rho, ulen, problems);
      continue;
    }
    if (!(period > 0.0)) {
      problems.add(file.source, row.line, "PER", fmt::format("{:g}", period), "must be > 0, or -1 (zero frequency) or 0 (infinite frequency)");
      continue;
    }
    if (row.fields.size() != 5) {
      problems.add(file.source, row.line, "Bbar", row.text, "a row of a period > 0 needs PER I J Abar Bbar");
      continue;
    }
    const auto b = order.block(period, row);
    if (!b) continue;
    if (*b == table.blocks.size()) table.blocks.emplace_back();
    add_radiation_row(file, row, table.blocks[*b], 2.0 * pi / period, rho, ulen, problems);
  }
  table.periods = order.periods();
  for (std::size_t b = 0; b < table.blocks.size(); ++b) {
    check_diagonals(file, table.blocks[b], fmt::format("period {:g} s", table.periods[b]), problems);
  }
  if (table.infinite) check_diagonals(file, *table.infinite, "PER = 0 (infinite frequency)", problems);
  if (table.zero) check_diagonals(file, *table.zero, "PER = -1 (zero frequency)", problems);
  if (table.blocks.empty()) problems.add(file.source, 0, "PER", "", "no rows with a period > 0");
  return table;
}

struct ForceTable {
  std::vector<double> periods;                    ///< file order
  std::vector<double> headings;                   ///< ascending
  std::map<std::pair<std::size_t, double>, Vector6c> values;  ///< (period block, heading)
  std::map<std::pair<std::size_t, double>, std::array<int, 6>> lines;
  const WamitText* file = nullptr;
};

// |Xbar| and the phase must describe the same number as Re, Im (a shifted column fails this).
bool consistent(const Row& row) {
  const double modulus = row.fields[3], phase = row.fields[4] * pi / 180.0;
  const std::complex<double> z(row.fields[5], row.fields[6]);
  return std::abs(std::polar(modulus, phase) - z) <= 1e-4 * std::max(modulus, std::abs(z)) + 1e-300;
}

ForceTable parse_forces(const WamitText& file, double rho, double g, double ulen, Problems& problems) {
  ForceTable table;
  table.file = &file;
  PeriodOrder order(file, problems);
  for (const auto& row : numeric_rows(file, 7, 7, "PER BETA I |Xbar| phase Re Im", problems)) {
    const double period = row.fields[0];
    if (period == -1.0 || period == 0.0) continue;  // the zero- and infinite-frequency limits: not needed
    if (!(period > 0.0)) {
      problems.add(file.source, row.line, "PER", fmt::format("{:g}", period), "must be > 0 (or -1, 0: ignored)");
      continue;
    }
    const auto i = mode_index(file, row, row.fields[2], "I", problems);
    if (!i) continue;
    if (!consistent(row)) {
      problems.add(file.source, row.line, "|Xbar| phase Re Im", row.text, "the modulus and phase do not match Re and Im");
      continue;
    }
    const auto b = order.block(period, row);
    if (!b) continue;
    const double heading = row.fields[1];
    const std::pair<std::size_t, double> key{*b, heading};
    auto& lines = table.lines[key];
    if (lines[static_cast<std::size_t>(*i)] != 0) {
      problems.add(file.source, row.line, "I", fmt::format("{}", *i + 1),
                   fmt::format("duplicate entry for PER {:g}, BETA {:g} (first on line {})", period, heading, lines[static_cast<std::size_t>(*i)]));
      continue;
    }
    lines[static_cast<std::size_t>(*i)] = row.line;
    auto& x = table.values.try_emplace(key, Vector6c::Zero()).first->second;
    x(*i) = std::complex<double>(row.fields[5], row.fields[6]) * rho * g * std::pow(ulen, *i < 3 ? 2 : 3);
    if (std::find(table.headings.begin(), table.headings.end(), heading) == table.headings.end()) {
      if (table.headings.size() >= limits::headings) {
        problems.add(file.source, row.line, "BETA", fmt::format("{:g}", heading), fmt::format("more than {} headings", limits::headings));
        break;
      }
      table.headings.push_back(heading);
    }
  }
  table.periods = order.periods();
  std::sort(table.headings.begin(), table.headings.end());
  for (std::size_t b = 0; b < table.periods.size(); ++b) {
    for (double h : table.headings) {
      if (table.values.count({b, h}) == 0) {
        problems.add(file.source, order.first_line(b), "BETA", fmt::format("{:g}", h),
                     fmt::format("period {:g} s has no rows for this heading (other periods have)", table.periods[b]));
      }
    }
  }
  if (table.periods.empty()) problems.add(file.source, 0, "PER", "", "no rows with a period > 0");
  return table;
}

std::optional<Matrix6> parse_hydrostatics(const WamitText& file, double rho, double g, double ulen, Problems& problems) {
  Matrix6 c = Matrix6::Zero();
  std::array<int, 36> lines{};
  for (const auto& row : numeric_rows(file, 3, 3, "I J Cbar", problems)) {
    const auto i = mode_index(file, row, row.fields[0], "I", problems);
    const auto j = mode_index(file, row, row.fields[1], "J", problems);
    if (!i || !j) continue;
    const auto entry = static_cast<std::size_t>(*i * 6 + *j);
    if (lines[entry] != 0) {
      problems.add(file.source, row.line, "I J", fmt::format("{} {}", *i + 1, *j + 1), fmt::format("duplicate entry (first on line {})", lines[entry]));
      continue;
    }
    lines[entry] = row.line;
    c(*i, *j) = row.fields[2] * rho * g * std::pow(ulen, 2 + rotations(*i, *j));
  }
  return c;
}

// The index of `period` among the database's periods (relative 1e-6: the files print ~7 digits).
std::optional<std::size_t> matching_period(const std::vector<double>& periods, double period) {
  for (std::size_t i = 0; i < periods.size(); ++i) {
    if (std::abs(periods[i] - period) <= 1e-6 * period) return i;
  }
  return std::nullopt;
}

// Fills `forces` (the database layout: omega ascending x heading) from a force table whose
// periods must be those of the .1 file.
void place_forces(const ForceTable& table, const std::vector<double>& periods_by_omega, const std::vector<double>& headings,
                  std::vector<Vector6c>& forces, Problems& problems) {
  forces.assign(periods_by_omega.size() * headings.size(), Vector6c::Zero());
  if (table.headings != headings) {
    problems.add(table.file->source, 0, "BETA", fmt::format("{}", fmt::join(table.headings, ", ")),
                 fmt::format("the headings differ from the other force file's ({})", fmt::join(headings, ", ")));
    return;
  }
  std::vector<bool> found(periods_by_omega.size(), false);
  for (std::size_t b = 0; b < table.periods.size(); ++b) {
    const auto w = matching_period(periods_by_omega, table.periods[b]);
    if (!w) {
      problems.add(table.file->source, 0, "PER", fmt::format("{:g}", table.periods[b]), "this period is not in the .1 file");
      continue;
    }
    found[*w] = true;
    for (std::size_t h = 0; h < headings.size(); ++h) forces[*w * headings.size() + h] = table.values.at({b, headings[h]});
  }
  for (std::size_t w = 0; w < found.size(); ++w) {
    if (!found[w]) problems.add(table.file->source, 0, "PER", fmt::format("{:g}", periods_by_omega[w]), "the .1 file's period has no rows here");
  }
}

std::optional<WamitText> read_if_present(const std::filesystem::path& path) {
  auto text = detail::read_input_file_if_present(path, "WAMIT file");
  if (!text) return std::nullopt;
  return WamitText{std::move(*text), path.string()};
}

}  // namespace

hydrodb::HydrodynamicDatabase parse_wamit_database(const WamitTexts& texts, double ulen, double rho, double g) {
  Problems problems;
  if (!texts.radiation) problems.add("WAMIT database", 0, ".1", "", "the added mass and damping file (.1) is required");
  if (!texts.excitation && !(texts.froude_krylov && texts.scattering)) {
    problems.add(texts.radiation ? texts.radiation->source : "WAMIT database", 0, ".3", "",
                 "the exciting forces are required: a .3 file, or both .3fk and .3sc");
  }
  if (!(ulen > 0.0) || !(rho > 0.0) || !(g > 0.0)) problems.add("WAMIT database", 0, "ulen, rho, g", fmt::format("{}, {}, {}", ulen, rho, g), "must be > 0");
  problems.throw_if_any();
  hydrodb::HydrodynamicDatabase d;
  d.format = "WAMIT";
  d.source = texts.radiation->source;
  d.water_density = rho;
  d.gravity = g;
  d.reference_length = ulen;
  const auto radiation = parse_radiation(*texts.radiation, rho, ulen, problems);
  std::optional<ForceTable> total, fk, sc;
  if (texts.excitation) total = parse_forces(*texts.excitation, rho, g, ulen, problems);
  if (texts.froude_krylov) fk = parse_forces(*texts.froude_krylov, rho, g, ulen, problems);
  if (texts.scattering) sc = parse_forces(*texts.scattering, rho, g, ulen, problems);
  if (texts.hydrostatics) d.hydrostatic_stiffness = parse_hydrostatics(*texts.hydrostatics, rho, g, ulen, problems);
  problems.throw_if_any();
  // Ascending frequency = descending period.
  std::vector<std::size_t> order(radiation.periods.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radiation.periods[a] > radiation.periods[b]; });
  std::vector<double> periods_by_omega;
  for (std::size_t b : order) {
    periods_by_omega.push_back(radiation.periods[b]);
    d.omegas.push_back(2.0 * pi / radiation.periods[b]);
    d.added_mass.push_back(radiation.blocks[b].added_mass);
    d.damping.push_back(radiation.blocks[b].damping);
  }
  if (radiation.infinite) d.infinite_frequency_added_mass = radiation.infinite->added_mass;
  if (radiation.zero) d.zero_frequency_added_mass = radiation.zero->added_mass;
  const ForceTable& grid = total ? *total : *fk;
  d.headings_deg = grid.headings;
  if (total) place_forces(*total, periods_by_omega, d.headings_deg, d.excitation, problems);
  if (fk && sc) {
    place_forces(*fk, periods_by_omega, d.headings_deg, d.froude_krylov, problems);
    place_forces(*sc, periods_by_omega, d.headings_deg, d.diffraction, problems);
  }
  problems.throw_if_any();
  if (!total) {
    d.excitation.resize(d.froude_krylov.size());
    for (std::size_t i = 0; i < d.excitation.size(); ++i) d.excitation[i] = d.froude_krylov[i] + d.diffraction[i];
  }
  d.validate();
  return d;
}

hydrodb::HydrodynamicDatabase read_wamit_database(const std::filesystem::path& radiation_file, double ulen, double rho, double g) {
  if (radiation_file.extension() != ".1") {
    throw InputError({{radiation_file.string(), 0, "database", radiation_file.filename().string(), "name the WAMIT .1 file (NAME.1)"}});
  }
  WamitTexts texts;
  texts.radiation = read_if_present(radiation_file);
  if (!texts.radiation) throw InputError({{radiation_file.string(), 0, "database", "", "cannot open the WAMIT .1 file (does it exist?)"}});
  const auto sibling = [&](const char* extension) {
    auto p = radiation_file;
    return read_if_present(p.replace_extension(extension));
  };
  texts.excitation = sibling(".3");
  texts.froude_krylov = sibling(".3fk");
  texts.scattering = sibling(".3sc");
  texts.hydrostatics = sibling(".hst");
  return parse_wamit_database(texts, ulen, rho, g);
}

}  // namespace seastrip::io
