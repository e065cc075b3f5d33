#include "seastrip/timedomain/ship_simulation.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <limits>

#include "seastrip/core/error.hpp"

namespace seastrip::timedomain {
void ShipSimulationOptions::validate(const std::string& source) const {
  IssueList issues;
  if (!(time_step > 0.0) || !std::isfinite(time_step)) issues.add({source, 0, "time_step", fmt::format("{}", time_step), "must be > 0"});
  if (!(duration > 0.0) || !std::isfinite(duration)) issues.add({source, 0, "duration", fmt::format("{}", duration), "must be > 0"});
  if (!(ramp_time >= 0.0)) issues.add({source, 0, "ramp_time", fmt::format("{}", ramp_time), "must be >= 0"});
  if (!(roll_linear_damping >= 0.0) || !(roll_quadratic_damping >= 0.0)) {
    issues.add({source, 0, "roll damping", "", "roll_linear_damping and roll_quadratic_damping must be >= 0"});
  }
  if (record_every < 1) issues.add({source, 0, "record_every", std::to_string(record_every), "must be >= 1"});
  issues.throw_if_any();
}

std::complex<double> first_harmonic(const ShipTimeSeries& series, int mode, double omega, int periods) {
  std::vector<double> values;
  for (const auto& m : series.motions) values.push_back(m(mode));
  return first_harmonic(series.time, values, omega, periods);
}

std::complex<double> first_harmonic(const std::vector<double>& time, const std::vector<double>& values, double omega,
                                    int periods) {
  return harmonic_fit(time, values, omega, periods).amplitude;
}

QuadraticRollDamping ship_quadratic_roll_damping(const strip::ShipModel& ship, const strip::ShipRollDampingModel& model,
                                                 double omega_e, double speed, double wave_damping_about_g) {
  return fit_quadratic_roll_damping(
      [&](double amplitude) {
        return strip::ship_roll_damping(ship, model, amplitude, omega_e, speed, wave_damping_about_g).added();
      },
      omega_e);
}

PeakStatistics peak_statistics(const ShipTimeSeries& series, int mode, double start, double exposure) {
  std::vector<double> values;
  for (const auto& m : series.motions) values.push_back(m(mode));
  return peak_statistics(series.time, values, start, exposure);
}

PeakStatistics peak_statistics(const std::vector<double>& time, const std::vector<double>& record, double start,
                               double exposure) {
  PeakStatistics p;
  p.exposure = exposure;
  std::vector<double> values, times;
  for (std::size_t i = 0; i < time.size() && i < record.size(); ++i) {
    if (time[i] >= start) {
      values.push_back(record[i]);
      times.push_back(time[i]);
    }
  }
  if (values.size() < 3) return p;
  for (double v : values) p.mean += v;
  p.mean /= static_cast<double>(values.size());
  std::vector<double> highs, lows;  // per cycle, both as positive amplitudes
  double high = -1e300, low = 1e300, first_crossing = 0.0, last_crossing = 0.0;
  bool started = false;
  for (std::size_t i = 1; i < values.size(); ++i) {
    const double a = values[i - 1] - p.mean, b = values[i] - p.mean;
    if (a < 0.0 && b >= 0.0) {  // zero up-crossing closes a cycle
      if (started) {
        highs.push_back(high);
        lows.push_back(-low);
        last_crossing = times[i];
      } else {
        first_crossing = times[i];
      }
      started = true;
      high = -1e300;
      low = 1e300;
    }
    high = std::max(high, b);
    low = std::min(low, b);
  }
  p.cycles = static_cast<int>(highs.size());
  if (p.cycles == 0) return p;
  p.positive_peaks = highs;
  p.negative_peaks = lows;
  p.zero_crossing_period = (last_crossing - first_crossing) / p.cycles;
  const auto summarise = [&](std::vector<double> peaks, double& mean, double& largest, double& significant, double& extreme) {
    double sum = 0.0, square = 0.0;
    for (double v : peaks) {
      sum += v;
      square += v * v;
    }
    mean = sum / static_cast<double>(peaks.size());
    std::sort(peaks.begin(), peaks.end(), std::greater<>());
    largest = peaks.front();
    const std::size_t third = std::max<std::size_t>(1, peaks.size() / 3);
    significant = 0.0;
    for (std::size_t i = 0; i < third; ++i) significant += peaks[i];
    significant /= static_cast<double>(third);
    const double sigma = std::sqrt(0.5 * square / static_cast<double>(peaks.size()));
    const double count = exposure / p.zero_crossing_period;
    extreme = count > 1.0 ? sigma * std::sqrt(2.0 * std::log(count)) : largest;
  };
  summarise(highs, p.positive_mean, p.positive_max, p.positive_significant, p.positive_extreme);
  summarise(lows, p.negative_mean, p.negative_max, p.negative_significant, p.negative_extreme);
  return p;
}

}  // namespace seastrip::timedomain
