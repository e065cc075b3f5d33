#include "seastrip/io/strip_hydrodynamics_cache.hpp"

#include <array>

#include "cache_files.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip::io {
namespace {

using detail::read_array;
using detail::read_complex_array;
using Complex = std::complex<double>;

// Per condition, how many of each per-station array it has (an invalid condition has none, side
// elevations and hull pressures only when asked for): the arrays are stored end to end.
enum Counted : std::size_t { added_mass, damping, froude_krylov, diffraction, side_elevation, hull_pressures, counted };

template <class Matrix, class Value>
void append_row_major(std::vector<Value>& out, const Matrix& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out.push_back(m(r, c));
  }
}

// Every array of the results, flattened in condition order.
struct FlatResults {
  std::vector<double> conditions, wave_numbers, encounter_frequencies, valid, counts, added_mass, damping;
  std::vector<double> section_added_mass, section_damping, pressure_panels;
  std::vector<Complex> froude_krylov, diffraction, diffraction_haskind, excitation;
  std::vector<Complex> section_froude_krylov, section_diffraction, section_side, pressure_incident, pressure_diffraction, pressure_radiation;
  std::vector<std::string> messages;
};

void append_sections(FlatResults& f, const strip::ConditionResult& r) {
  for (const auto& m : r.section_added_mass) append_row_major(f.section_added_mass, m);
  for (const auto& m : r.section_damping) append_row_major(f.section_damping, m);
  for (const auto& v : r.section_froude_krylov) append_row_major(f.section_froude_krylov, v);
  for (const auto& v : r.section_diffraction) append_row_major(f.section_diffraction, v);
  for (const auto& sides : r.section_side_diffracted_elevation) f.section_side.insert(f.section_side.end(), sides.begin(), sides.end());
  for (const auto& p : r.section_hull_pressures) {
    for (Eigen::Index size : {p.incident.size(), p.diffraction.size(), p.radiation.rows()}) f.pressure_panels.push_back(static_cast<double>(size));
    append_row_major(f.pressure_incident, p.incident);
    append_row_major(f.pressure_diffraction, p.diffraction);
    append_row_major(f.pressure_radiation, p.radiation);
  }
  for (std::size_t size : {r.section_added_mass.size(), r.section_damping.size(), r.section_froude_krylov.size(), r.section_diffraction.size(),
                           r.section_side_diffracted_elevation.size(), r.section_hull_pressures.size()}) {
    f.counts.push_back(static_cast<double>(size));
  }
}

FlatResults flatten(const std::vector<strip::ConditionResult>& results) {
  FlatResults f;
  for (const auto& r : results) {
    f.conditions.insert(f.conditions.end(), {r.condition.speed, r.condition.heading_deg, r.condition.omega});
    f.wave_numbers.push_back(r.wave_number);
    f.encounter_frequencies.push_back(r.encounter_frequency);
    f.valid.push_back(r.valid ? 1.0 : 0.0);
    f.messages.push_back(r.message);
    append_row_major(f.added_mass, r.added_mass);
    append_row_major(f.damping, r.damping);
    append_row_major(f.froude_krylov, r.froude_krylov);
    append_row_major(f.diffraction, r.diffraction);
    append_row_major(f.diffraction_haskind, r.diffraction_haskind);
    append_row_major(f.excitation, r.excitation);
    append_sections(f, r);
  }
  return f;
}

void write_results(detail::NetcdfWriter& file, const std::vector<strip::ConditionResult>& results) {
  auto f = flatten(results);
  const std::size_t n = results.size();
  detail::PendingArrays a(file);
  a.add("condition", {n, 3}, std::move(f.conditions));
  a.add("wave_number", {n}, std::move(f.wave_numbers));
  a.add("encounter_frequency", {n}, std::move(f.encounter_frequencies));
  a.add("valid", {n}, std::move(f.valid));
  a.add("section_counts", {n, counted}, std::move(f.counts));
  a.add_strings("message", std::move(f.messages));
  a.add("added_mass", {n, 6, 6}, std::move(f.added_mass));
  a.add("damping", {n, 6, 6}, std::move(f.damping));
  for (const auto& [name, values] : {std::pair{"froude_krylov", &f.froude_krylov}, std::pair{"diffraction", &f.diffraction},
                                     std::pair{"diffraction_haskind", &f.diffraction_haskind}, std::pair{"excitation", &f.excitation}}) {
    a.add_complex(name, {n, 6}, *values);
  }
  // Shapes before the moves: a function's arguments are evaluated in no fixed order.
  const std::size_t stations = f.section_added_mass.size() / 9, dampings = f.section_damping.size() / 9;
  const std::size_t pressure_entries = f.pressure_panels.size() / 3;
  a.add("section_added_mass", {stations, 3, 3}, std::move(f.section_added_mass));
  a.add("section_damping", {dampings, 3, 3}, std::move(f.section_damping));
  a.add_complex("section_froude_krylov", {f.section_froude_krylov.size() / 3, 3}, f.section_froude_krylov);
  a.add_complex("section_diffraction", {f.section_diffraction.size() / 3, 3}, f.section_diffraction);
  a.add_complex("section_side_diffracted_elevation", {f.section_side.size() / 2, 2}, f.section_side);
  a.add("pressure_panels", {pressure_entries, 3}, std::move(f.pressure_panels));
  a.add_complex("pressure_incident", {f.pressure_incident.size()}, f.pressure_incident);
  a.add_complex("pressure_diffraction", {f.pressure_diffraction.size()}, f.pressure_diffraction);
  a.add_complex("pressure_radiation", {f.pressure_radiation.size() / 3, 3}, f.pressure_radiation);
  a.write_and_close("strip hydrodynamics");
}

// Values taken in order from one array of a file; running out is an input error naming it.
template <class Value>
class Reading {
 public:
  Reading(const detail::NetcdfReader& file, std::string name, std::vector<Value> values)
      : file_(file), name_(std::move(name)), values_(std::move(values)) {}
  const Value* take(std::size_t count) {
    if (count > values_.size() - at_) throw InputError({{file_.source(), 0, name_, "", "has fewer values than its counts say"}});
    at_ += count;
    return values_.data() + (at_ - count);
  }
  void expect_all_taken() const {
    if (at_ != values_.size()) throw InputError({{file_.source(), 0, name_, "", "has more values than its counts say"}});
  }

 private:
  const detail::NetcdfReader& file_;
  std::string name_;
  std::vector<Value> values_;
  std::size_t at_ = 0;
};

Reading<double> reals(const detail::NetcdfReader& file, const std::string& name, std::size_t per_item) {
  return {file, name, read_array(file, name, per_item)};
}
Reading<Complex> complexes(const detail::NetcdfReader& file, const std::string& name, std::size_t per_item) {
  return {file, name, read_complex_array(file, name, per_item)};
}

// Whole-condition arrays: every condition has one item of each.
struct ConditionArrays {
  Reading<double> conditions, wave_numbers, encounter_frequencies, valid, counts, added_mass, damping;
  Reading<Complex> froude_krylov, diffraction, diffraction_haskind, excitation;
};
// Per-station arrays: items as the counts say.
struct SectionArrays {
  Reading<double> added_mass, damping, pressure_panels;
  Reading<Complex> froude_krylov, diffraction, side, pressure_incident, pressure_diffraction, pressure_radiation;
};

void read_sections(SectionArrays& s, const double* counts, strip::ConditionResult& r) {
  using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const auto count = [&](Counted c) { return static_cast<std::size_t>(counts[c]); };
  for (std::size_t i = 0; i < count(added_mass); ++i) r.section_added_mass.emplace_back(Eigen::Map<const RowMajor3>(s.added_mass.take(9)));
  for (std::size_t i = 0; i < count(damping); ++i) r.section_damping.emplace_back(Eigen::Map<const RowMajor3>(s.damping.take(9)));
  for (std::size_t i = 0; i < count(froude_krylov); ++i) r.section_froude_krylov.emplace_back(Eigen::Map<const Eigen::Vector3cd>(s.froude_krylov.take(3)));
  for (std::size_t i = 0; i < count(diffraction); ++i) r.section_diffraction.emplace_back(Eigen::Map<const Eigen::Vector3cd>(s.diffraction.take(3)));
  for (std::size_t i = 0; i < count(side_elevation); ++i) {
    const Complex* z = s.side.take(2);
    r.section_side_diffracted_elevation.push_back({z[0], z[1]});
  }
  for (std::size_t i = 0; i < count(hull_pressures); ++i) {
    const double* sizes = s.pressure_panels.take(3);
    const auto incident = static_cast<Eigen::Index>(sizes[0]), diffracted = static_cast<Eigen::Index>(sizes[1]), radiated = static_cast<Eigen::Index>(sizes[2]);
    strip::SectionPressures p;
    p.incident = Eigen::Map<const Eigen::VectorXcd>(s.pressure_incident.take(static_cast<std::size_t>(incident)), incident);
    p.diffraction = Eigen::Map<const Eigen::VectorXcd>(s.pressure_diffraction.take(static_cast<std::size_t>(diffracted)), diffracted);
    p.radiation = Eigen::Map<const Eigen::Matrix<Complex, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        s.pressure_radiation.take(3 * static_cast<std::size_t>(radiated)), radiated, 3);
    r.section_hull_pressures.push_back(std::move(p));
  }
}

// Counts are whole numbers from 0 to a bound no file of this size can exceed.
void check_counts(const detail::NetcdfReader& file, const std::vector<double>& counts) {
  for (double c : counts) {
    if (!(c >= 0.0 && c <= 1e9 && c == std::floor(c))) throw InputError({{file.source(), 0, "section_counts", fmt::format("{}", c), "not a count"}});
  }
}

std::vector<strip::ConditionResult> read_results(const detail::NetcdfReader& file) {
  const auto counts = read_array(file, "section_counts", counted);
  check_counts(file, counts);
  const auto messages = file.has_variable("message") ? file.strings("message") : std::vector<std::string>{};
  const std::size_t n = counts.size() / counted;
  if (messages.size() != n) throw InputError({{file.source(), 0, "message", "", "not one per condition"}});
  ConditionArrays c{reals(file, "condition", 3), reals(file, "wave_number", 1), reals(file, "encounter_frequency", 1),
                    reals(file, "valid", 1), {file, "section_counts", counts}, reals(file, "added_mass", 36), reals(file, "damping", 36),
                    complexes(file, "froude_krylov", 6), complexes(file, "diffraction", 6), complexes(file, "diffraction_haskind", 6),
                    complexes(file, "excitation", 6)};
  SectionArrays s{reals(file, "section_added_mass", 9), reals(file, "section_damping", 9), reals(file, "pressure_panels", 3),
                  complexes(file, "section_froude_krylov", 3), complexes(file, "section_diffraction", 3),
                  complexes(file, "section_side_diffracted_elevation", 2), complexes(file, "pressure_incident", 1),
                  complexes(file, "pressure_diffraction", 1), complexes(file, "pressure_radiation", 3)};
  std::vector<strip::ConditionResult> results(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& r = results[i];
    const double* condition = c.conditions.take(3);
    r.condition = {condition[0], condition[1], condition[2]};
    r.wave_number = *c.wave_numbers.take(1);
    r.encounter_frequency = *c.encounter_frequencies.take(1);
    r.valid = *c.valid.take(1) != 0.0;
    r.message = messages[i];
    r.added_mass = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(c.added_mass.take(36));
    r.damping = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(c.damping.take(36));
    r.froude_krylov = Eigen::Map<const strip::Vector6c>(c.froude_krylov.take(6));
    r.diffraction = Eigen::Map<const strip::Vector6c>(c.diffraction.take(6));
    r.diffraction_haskind = Eigen::Map<const strip::Vector6c>(c.diffraction_haskind.take(6));
    r.excitation = Eigen::Map<const strip::Vector6c>(c.excitation.take(6));
    read_sections(s, c.counts.take(counted), r);
  }
  for (const auto* all : {&c.conditions, &c.wave_numbers, &c.encounter_frequencies, &c.valid, &c.added_mass, &c.damping, &s.added_mass,
                          &s.damping, &s.pressure_panels}) {
    all->expect_all_taken();
  }
  for (const auto* all : {&c.froude_krylov, &c.diffraction, &c.diffraction_haskind, &c.excitation, &s.froude_krylov, &s.diffraction, &s.side,
                          &s.pressure_incident, &s.pressure_diffraction, &s.pressure_radiation}) {
    all->expect_all_taken();
  }
  return results;
}

}  // namespace

DirectoryStripHydrodynamicsStore::DirectoryStripHydrodynamicsStore(std::filesystem::path directory)
    : files_(std::make_unique<detail::CacheDirectory>(std::move(directory), "strip")) {}

DirectoryStripHydrodynamicsStore::~DirectoryStripHydrodynamicsStore() = default;

std::filesystem::path DirectoryStripHydrodynamicsStore::file_of(const std::string& key) const { return files_->file_of(key); }

std::optional<std::vector<strip::ConditionResult>> DirectoryStripHydrodynamicsStore::load(const std::string& key) {
  auto results = files_->load<std::vector<strip::ConditionResult>>(key, "the hydrodynamics were", read_results);
  if (results) ++loaded_;
  return results;
}

void DirectoryStripHydrodynamicsStore::save(const std::string& key, const std::vector<strip::ConditionResult>& results) {
  files_->save(key, "a ship's strip hydrodynamics (seastrip rao/sea --cache)", [&](detail::NetcdfWriter& file) { write_results(file, results); });
  ++saved_;
}

std::vector<std::string> DirectoryStripHydrodynamicsStore::warnings() const { return files_->warnings(); }

}  // namespace seastrip::io
