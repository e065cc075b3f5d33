#include "seastrip/io/sweep_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "input_file.hpp"
#include "netcdf_writer.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r"), last = field.find_last_not_of(" \t\r");
    out.push_back(first == std::string::npos ? std::string() : field.substr(first, last - first + 1));
  }
  return out;
}

std::optional<double> number_of(const std::string& text) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

scenario::ScatterDiagram parse_scatter_csv(const std::string& text, const std::string& source) {
  IssueList issues;
  scenario::ScatterDiagram d;
  d.source = source;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  int hs_column = -1, period_column = -1, weight_column = -1;
  std::map<std::pair<double, double>, std::pair<double, int>> cells;  // (hs, T) -> (weight, line)
  while (std::getline(lines, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const auto f = fields_of(line);
    if (hs_column < 0) {  // the header
      for (std::size_t c = 0; c < f.size(); ++c) {
        std::string name = f[c];
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
        if (name == "hs") hs_column = static_cast<int>(c);
        if (name == "tp" || name == "tz" || name == "t1" || name == "tm01") {
          period_column = static_cast<int>(c);
          d.period = name == "tp" ? scenario::ScatterPeriod::peak : name == "tz" ? scenario::ScatterPeriod::zero_crossing : scenario::ScatterPeriod::mean;
        }
        if (name == "probability" || name == "count") weight_column = static_cast<int>(c);
      }
      if (hs_column < 0 || period_column < 0 || weight_column < 0) {
        issues.add({source, number, "header", line, "needs the columns hs, one of tp/tz/t1/tm01, and probability or count"});
        issues.throw_if_any();
      }
      continue;
    }
    const int needed = std::max({hs_column, period_column, weight_column});
    if (static_cast<int>(f.size()) <= needed) {
      issues.add({source, number, "row", line, fmt::format("expected {} fields", needed + 1)});
      continue;
    }
    const auto hs = number_of(f[hs_column]), t = number_of(f[period_column]), w = number_of(f[weight_column]);
    if (!hs || !(*hs > 0.0)) issues.add({source, number, "hs", f[hs_column], "must be a number > 0 m"});
    if (!t || !(*t > 0.0)) issues.add({source, number, "period", f[period_column], "must be a number > 0 s"});
    if (!w || !(*w >= 0.0)) issues.add({source, number, "probability", f[weight_column], "must be a number >= 0"});
    if (!hs || !t || !w) continue;
    if (const auto it = cells.find({*hs, *t}); it != cells.end()) {
      issues.add({source, number, "hs, period", fmt::format("{}, {}", *hs, *t), fmt::format("the cell is given twice (also on line {})", it->second.second)});
      continue;
    }
    cells[{*hs, *t}] = {*w, number};
  }
  if (hs_column < 0) issues.add({source, 0, "header", "", "the file has no header line (hs, tp/tz/t1, probability/count)"});
  issues.throw_if_any();
  double total = 0.0;
  for (const auto& [key, value] : cells) {
    if (std::find(d.hs.begin(), d.hs.end(), key.first) == d.hs.end()) d.hs.push_back(key.first);
    if (std::find(d.periods.begin(), d.periods.end(), key.second) == d.periods.end()) d.periods.push_back(key.second);
    total += value.first;
  }
  if (!(total > 0.0)) throw InputError({{source, 0, "probability", fmt::format("{}", total), "the cells' probabilities (counts) must have a positive sum"}});
  std::sort(d.hs.begin(), d.hs.end());
  std::sort(d.periods.begin(), d.periods.end());
  d.probability.assign(d.hs.size() * d.periods.size(), 0.0);
  for (const auto& [key, value] : cells) {
    const auto h = std::find(d.hs.begin(), d.hs.end(), key.first) - d.hs.begin();
    const auto t = std::find(d.periods.begin(), d.periods.end(), key.second) - d.periods.begin();
    d.probability[static_cast<std::size_t>(h) * d.periods.size() + static_cast<std::size_t>(t)] = value.first / total;
  }
  return d;
}

scenario::ScatterDiagram read_scatter_csv(const std::filesystem::path& path) {
  return parse_scatter_csv(detail::read_input_file(path, "scatter diagram"), path.string());
}

std::string sweep_fingerprint(const std::vector<std::string>& texts) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const auto& text : texts) {
    for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
    h = (h ^ 0xffu) * 0x100000001b3ull;  // separates the texts
  }
  return fmt::format("{:016x}", h);
}

std::string sweep_case_fingerprint(const std::string& case_text, const std::string& scatter_text, const std::string& build) {
  return sweep_fingerprint({build, case_text, scatter_text});
}

DirectorySweepStore::DirectorySweepStore(std::filesystem::path directory, std::string fingerprint)
    : cases_(std::move(directory) / "cases"), fingerprint_(std::move(fingerprint)) {
  std::filesystem::create_directories(cases_);
}

std::optional<std::vector<scenario::SweepCaseResult>> DirectorySweepStore::load(const scenario::SweepUnit& unit) const {
  const auto path = cases_ / (unit.name + ".csv");
  const auto text = detail::read_input_file_if_present(path, "sweep unit");
  if (!text) return std::nullopt;
  const std::string expected = "# seastrip sweep " + fingerprint_;
  if (text->compare(0, expected.size(), expected) != 0) {
    throw InputError({{path.string(), 1, "fingerprint", text->substr(0, text->find('\n')),
                       fmt::format("the unit belongs to another sweep, or to this sweep run by another build of seastrip (this one is {}): "
                                   "give another --out directory or remove {}",
                                   fingerprint_, cases_.string())}});
  }
  return scenario::parse_sweep_results(*text, path.string());
}

void DirectorySweepStore::save(const scenario::SweepUnit& unit, const std::vector<scenario::SweepCaseResult>& results) {
  write_text_file_atomically(cases_ / (unit.name + ".csv"), [&](std::ostream& out) {
    out << "# seastrip sweep " << fingerprint_ << " unit " << unit.name << '\n' << scenario::serialize_sweep_results(results);
  });
}

namespace {

// cases.nc: dimensions case x response (the responses of the first case, every case has them),
// the case keys and sea states as coordinates along `case`, the statistics as (case, response).
void write_cases_netcdf(const std::filesystem::path& path, const scenario::SweepResult& result) {
  AtomicPath atomic(path);
  detail::NetcdfWriter nc(atomic.temporary(), path);
  nc.provenance("seastrip sweep " + result.case_source);
  nc.global_text("mode", to_string(result.mode));
  const auto& cases = result.cases;
  const auto& first = cases.front().responses;
  const int dc = nc.dimension("case", cases.size()), dr = nc.dimension("response", first.size());
  const int names = nc.string_variable("response", {dr}), units = nc.string_variable("response_unit", {dr});
  struct Column {
    const char* name;
    const char* unit;
    double (*value)(const scenario::SweepCaseResult&);
  };
  const Column columns[] = {
      {"hs", "m", [](const auto& c) { return c.hs; }},
      {"period", "s", [](const auto& c) { return c.period; }},
      {"peak_period", "s", [](const auto& c) { return c.peak_period; }},
      {"heading", "deg", [](const auto& c) { return c.heading_deg; }},
      {"speed", "m/s", [](const auto& c) { return c.speed; }},
      {"probability", "1", [](const auto& c) { return c.probability; }},
      {"seed_index", "1", [](const auto& c) { return static_cast<double>(c.key.seed); }},
  };
  std::vector<int> case_ids;
  for (const auto& col : columns) {
    case_ids.push_back(nc.variable(col.name, {dc}));
    nc.text_attribute(case_ids.back(), "units", col.unit);
  }
  struct Statistic {
    const char* name;
    double (*value)(const scenario::SweepResponse&);
  };
  const Statistic statistics[] = {{"sigma", [](const auto& r) { return r.sigma; }},
                                  {"upcrossing_rate", [](const auto& r) { return r.upcrossing_rate; }},
                                  {"mean", [](const auto& r) { return r.mean; }},
                                  {"maximum", [](const auto& r) { return r.maximum; }},
                                  {"minimum", [](const auto& r) { return r.minimum; }}};
  std::vector<int> statistic_ids;
  for (const auto& st : statistics) {
    statistic_ids.push_back(nc.variable(st.name, {dc, dr}));
    nc.text_attribute(statistic_ids.back(), "units", std::string(st.name) == "upcrossing_rate" ? "1/s" : "see response_unit");
  }
  nc.end_definitions();
  std::vector<std::string> response_names, response_units;
  for (const auto& r : first) response_names.push_back(r.quantity), response_units.push_back(r.unit);
  nc.put_strings(names, response_names, "response");
  nc.put_strings(units, response_units, "response_unit");
  std::vector<double> values(cases.size());
  for (std::size_t k = 0; k < std::size(columns); ++k) {
    for (std::size_t i = 0; i < cases.size(); ++i) values[i] = columns[k].value(cases[i]);
    nc.put(case_ids[k], values.data(), columns[k].name);
  }
  values.assign(cases.size() * first.size(), 0.0);
  for (std::size_t k = 0; k < std::size(statistics); ++k) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      for (std::size_t r = 0; r < first.size() && r < cases[i].responses.size(); ++r) values[i * first.size() + r] = statistics[k].value(cases[i].responses[r]);
    }
    nc.put(statistic_ids[k], values.data(), statistics[k].name);
  }
  nc.close();
  atomic.commit();
}

}  // namespace

std::vector<std::filesystem::path> write_sweep_results(const std::filesystem::path& directory, const scenario::SweepSpec& spec,
                                                       const scenario::SweepResult& result) {
  std::filesystem::create_directories(directory);
  std::vector<std::filesystem::path> written{directory / "cases.csv", directory / "long_term.csv"};
  write_csv_file_atomically(written[0], [&](std::ostream& out) {
    out << "speed_index,heading_index,hs_index,period_index,seed_index,hs,period,peak_period,heading_deg,speed,probability,seed,"
           "quantity,unit,sigma,significant,upcrossing_rate,mean,maximum,minimum\n";
    for (const auto& c : result.cases) {
      for (const auto& r : c.responses) {
        out << fmt::format("{},{},{},{},{},{},{},{:.8g},{},{:.8g},{:.8g},{},{},{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n", c.key.speed,
                           c.key.heading, c.key.hs, c.key.period, c.key.seed, c.hs, c.period, c.peak_period, c.heading_deg, c.speed,
                           c.probability, c.seed, r.quantity, r.unit, r.sigma, 2.0 * r.sigma, r.upcrossing_rate, r.mean, r.maximum,
                           r.minimum);
      }
    }
  });
  write_csv_file_atomically(written[1], [&](std::ostream& out) {
    out << "quantity,unit,branch,basis,probability_per_cycle,return_period_years,level\n";
    for (const auto& l : result.long_term) {
      out << fmt::format("{},{},{},{},{:.6g},{:g},{:.8g}\n", l.quantity, l.unit, l.branch, l.basis, l.probability, l.return_period_years,
                         l.level);
    }
  });
  written.push_back(directory / "long_term_exceedance.csv");
  write_csv_file_atomically(written.back(), [&](std::ostream& out) {
    out << "quantity,unit,branch,basis,level,probability_per_cycle\n";
    for (const auto& c : result.exceedance_curves) {
      for (std::size_t i = 0; i < c.level.size(); ++i) {
        out << fmt::format("{},{},{},{},{:.8g},{:.6g}\n", c.quantity, c.unit, c.branch, c.basis, c.level[i], c.probability[i]);
      }
    }
  });
  if (!result.cases.empty()) {
    written.push_back(directory / "cases.nc");
    write_cases_netcdf(written.back(), result);
  }
  if (!result.expected_mean_loads.empty()) {
    written.push_back(directory / "mean_loads.csv");
    write_csv_file_atomically(written.back(), [&](std::ostream& out) {
      out << "speed_index,heading_index,hs_index,period_index,hs,period,peak_period,heading_deg,speed,probability,"
             "mean_added_resistance,mean_drift_force_y_reflection,mean_drift_moment_z_reflection\n";
      for (const auto& c : result.cases) {
        if (!c.mean_loads) continue;
        const auto& m = *c.mean_loads;
        out << fmt::format("{},{},{},{},{},{},{:.8g},{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n", c.key.speed, c.key.heading, c.key.hs,
                           c.key.period, c.hs, c.period, c.peak_period, c.heading_deg, c.speed, c.probability, m.added_resistance,
                           m.drift_force_y_reflection, m.drift_moment_z_reflection);
      }
    });
    written.push_back(directory / "expected_mean_loads.csv");
    write_csv_file_atomically(written.back(), [&](std::ostream& out) {
      out << "heading_deg,speed,cells_probability,expected_added_resistance,expected_drift_force_y_reflection,"
             "expected_drift_moment_z_reflection\n";
      for (const auto& e : result.expected_mean_loads) {
        out << fmt::format("{},{:.6g},{:.6g},{:.8g},{:.8g},{:.8g}\n", e.heading_deg, e.speed, e.probability, e.expected.added_resistance,
                           e.expected.drift_force_y_reflection, e.expected.drift_moment_z_reflection);
      }
    });
  }
  if (!spec.criteria.empty()) {
    written.push_back(directory / "operability.csv");
    write_csv_file_atomically(written.back(), [&](std::ostream& out) {
      out << "heading_deg,speed,operable_percent";
      for (const auto& k : spec.criteria) out << fmt::format(",failed_percent_{}_{}", k.response, to_string(k.statistic));
      out << '\n';
      for (const auto& o : result.operability) {
        out << fmt::format("{},{:.6g},{:.6g}", o.heading_deg, o.speed, 100.0 * o.operable);
        for (double f : o.criterion_failed) out << fmt::format(",{:.6g}", 100.0 * f);
        out << '\n';
      }
    });
  }
  return written;
}

}  // namespace seastrip::io
