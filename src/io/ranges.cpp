#include "seastrip/io/ranges.hpp"

#include <charconv>
#include <cmath>

#include "seastrip/core/error.hpp"
#include "seastrip/core/parse.hpp"

namespace seastrip::io {

std::vector<double> parse_range(const std::string& text, const std::string& source, bool positive) {
  IssueList issues;
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? std::string::npos : text.find(':', first + 1);
  if (first == std::string::npos || second == std::string::npos || text.find(':', second + 1) != std::string::npos) {
    throw InputError({{source, 0, "START:STOP:COUNT", text, "expected three fields START:STOP:COUNT, e.g. 0.2:2.0:46"}});
  }
  const std::string start_text = text.substr(0, first);
  const std::string stop_text = text.substr(first + 1, second - first - 1);
  const std::string count_text = text.substr(second + 1);
  double start = 0.0;
  double stop = 0.0;
  long count = 0;
  const bool start_ok = parse_number(start_text, start) && std::isfinite(start);
  const bool stop_ok = parse_number(stop_text, stop) && std::isfinite(stop);
  const auto [ptr, error] = std::from_chars(count_text.data(), count_text.data() + count_text.size(), count);
  const bool count_ok = !count_text.empty() && error == std::errc() && ptr == count_text.data() + count_text.size();
  if (!start_ok) issues.add({source, 0, "START", start_text, "not a number"});
  if (!stop_ok) issues.add({source, 0, "STOP", stop_text, "not a number"});
  if (!count_ok) issues.add({source, 0, "COUNT", count_text, "not an integer"});
  if (positive && start_ok && !(start > 0.0)) issues.add({source, 0, "START", start_text, "frequencies must be > 0 rad/s"});
  if (positive && stop_ok && !(stop > 0.0)) issues.add({source, 0, "STOP", stop_text, "frequencies must be > 0 rad/s"});
  if (count_ok && count < 1) issues.add({source, 0, "COUNT", count_text, "COUNT must be >= 1"});
  if (count_ok && count > 100000) issues.add({source, 0, "COUNT", count_text, "COUNT must be <= 100000"});
  if (start_ok && stop_ok && count_ok && count > 1 && stop < start) {
    issues.add({source, 0, "STOP", stop_text, "STOP must be >= START"});
  }
  issues.throw_if_any();
  std::vector<double> values;
  for (long k = 0; k < count; ++k) {
    values.push_back(count == 1 ? start
                                : start + (stop - start) * static_cast<double>(k) / static_cast<double>(count - 1));
  }
  return values;
}

}  // namespace seastrip::io
