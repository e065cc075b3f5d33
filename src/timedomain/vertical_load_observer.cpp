#include "vertical_load_observer.hpp"

#include "seastrip/timedomain/forces/linear_excitation.hpp"
#include "seastrip/timedomain/forces/wetted_hull.hpp"

namespace seastrip::timedomain::detail {

VerticalLoadObserver::VerticalLoadObserver(const strip::ShipModel& ship, const strip::VerticalLoadModel& loads, const memory::LoadRadiation& radiation,
                                           const WaveLoads& waves, const ShipWettedHull* hull, std::size_t hull_model, double gravity,
                                           double time_step, std::size_t steps, ShipTimeSeries& out)
    : loads_(loads), radiation_(radiation), waves_(waves), exact_hull_(hull != nullptr), hull_model_(hull_model), gravity_(gravity),
      h_(time_step), out_(out), clock_(waves.omegas, waves.phases, time_step) {
  for (const auto& st : ship.hull().stations()) station_x_.push_back(st.x - ship.hull().midship_x());
  std::vector<double> still;
  if (hull != nullptr) {
    (void)hull->forces(Vector6::Zero(), {}, false, &still);
  } else {
    still = loads.station_buoyancy();
  }
  const auto cuts = loads.cuts().size();
  runs_.resize(cuts);
  for (std::size_t c = 0; c < cuts; ++c) {
    const auto& cut = loads.cuts()[c];
    double v = gravity * cut.mass, m = gravity * cut.mass_lever;
    for (std::size_t i = 0; i < station_x_.size(); ++i) {
      v -= cut.shear_weights[i] * still[i];
      m -= cut.moment_weights[i] * still[i];
    }
    out.still_water_shear.push_back(v);
    out.still_water_moment.push_back(m);
    const auto& kernels = radiation.cuts[c];
    for (int r = 0; r < 2; ++r) {
      for (int j = 0; j < 6; ++j) {
        bool any = false;
        for (std::size_t lag = 0; lag < kernels.velocity_kernel.size() && !any; ++lag) {
          any = kernels.velocity_kernel[lag](r, j) != 0.0 || kernels.displacement_kernel[lag](r, j) != 0.0;
        }
        if (!any) continue;
        runs_[c].push_back(kernel_run(r, j, 0, kernels.velocity_kernel.size() + 2, [&](std::size_t lag, bool velocity) {
          return hat_filtered([&](std::size_t l) { return sample(c, r, j, l, velocity); }, lag);
        }));
      }
    }
  }
  std::vector<const KernelRun*> all_runs;
  for (const auto& cut_runs : runs_) {
    for (const auto& run : cut_runs) all_runs.push_back(&run);
  }
  groups_ = group_by_history(all_runs);
  run_dots_.resize(all_runs.size());
  history_sums_.resize(cuts);
  shear_now_.resize(cuts);
  moment_now_.resize(cuts);
  for (int j = 0; j < 6; ++j) {
    position_by_mode_[j].reserve(steps + 1);
    velocity_by_mode_[j].reserve(steps + 1);
  }
}

void VerticalLoadObserver::add_history(const Vector6& x, const Vector6& v) {
  for (int j = 0; j < 6; ++j) {
    position_by_mode_[j].push_back(x(j));
    velocity_by_mode_[j].push_back(v(j));
  }
}

void VerticalLoadObserver::station_forces(const Observation& o) {
  if (exact_hull_) {
    station_force_ = static_cast<const WettedHullRun&>(*o.runs[hull_model_]).station_forces();
    return;
  }
  // Linear model: still-water buoyancy minus rho g B times the section's heave.
  const auto& x = o.evaluation.x;
  station_force_.resize(station_x_.size());
  for (std::size_t i = 0; i < station_x_.size(); ++i) {
    station_force_[i] = loads_.station_buoyancy()[i] - loads_.station_heave_stiffness()[i] * (x(2) - station_x_[i] * x(4));
  }
}

double VerticalLoadObserver::sample(std::size_t cut, int row, int column, std::size_t lag, bool velocity) const {
  const auto& k = radiation_.cuts[cut];
  if (lag >= k.velocity_kernel.size()) return 0.0;
  return velocity ? k.velocity_kernel[lag](row, column) : k.displacement_kernel[lag](row, column);
}

// Product integration at the step's start (convolution_history.hpp): the history points
// 0 .. n - 1 by the filtered kernel, the oldest without its older half, the newest (y_n) with its
// older half only.
void VerticalLoadObserver::form_history_sums(std::size_t n) {
  // Every run's history sum (HistoryDots), the runs of one mode together (they share its history's loads).
  for (const auto& group : groups_) {
    group_dots_.resize(group.runs.size());
    dots_.compute(group.runs, 0, velocity_by_mode_[group.column], position_by_mode_[group.column], n, h_, group_dots_.data());
    for (std::size_t i = 0; i < group.runs.size(); ++i) run_dots_[group.indices[i]] = group_dots_[i];
  }
  std::size_t index = 0;  // into run_dots_
  for (std::size_t c = 0; c < runs_.size(); ++c) {
    history_sums_[c].setZero();
    if (n == 0) {
      index += runs_[c].size();
      continue;
    }
    for (const auto& run : runs_[c]) {
      const auto& velocity = velocity_by_mode_[run.column];
      const auto& position = position_by_mode_[run.column];
      const auto older = [&](std::size_t lag, std::size_t m) {
        return older_half_hat([&](std::size_t l) { return sample(c, run.row, run.column, l, true); }, lag, h_) * velocity[m] +
               older_half_hat([&](std::size_t l) { return sample(c, run.row, run.column, l, false); }, lag, h_) * position[m];
      };
      history_sums_[c](run.row) += run_dots_[index++] - older(2 * n, 0) + older(0, n);
    }
  }
}

void VerticalLoadObserver::operator()(const Observation& o) {
  const auto& e = o.evaluation;
  add_history(e.x, e.v);
  if (!o.recorded) return;
  station_forces(o);
  form_history_sums(e.step);
  const double ramp = ramp_factor(e.time, waves_.ramp_time);
  const auto& phasor = clock_.at(e.time);
  const Vector6& a = o.acceleration;
  for (std::size_t c = 0; c < runs_.size(); ++c) {
    const auto& cut = loads_.cuts()[c];
    const auto& r = radiation_.cuts[c];
    Eigen::Vector2d fluid = -(r.added_mass * a + r.damping * e.v + r.stiffness * e.x) - history_sums_[c];
    for (std::size_t i = 0; i < station_x_.size(); ++i) {
      fluid(0) += cut.shear_weights[i] * station_force_[i];
      fluid(1) += cut.moment_weights[i] * station_force_[i];
    }
    for (std::size_t w = 0; w < waves_.amplitudes.size(); ++w) {
      const std::complex<double> wave = waves_.amplitudes[w] * ramp * phasor[w];
      fluid(0) += (waves_.shear[w][c] * wave).real();
      fluid(1) += (waves_.moment[w][c] * wave).real();
    }
    shear_now_[c] = cut.mass * a(2) - cut.mass_x * a(4) + gravity_ * cut.mass - fluid(0) - out_.still_water_shear[c];
    moment_now_[c] = cut.mass_lever * a(2) - cut.mass_lever_x * a(4) + gravity_ * cut.mass_lever - fluid(1) - out_.still_water_moment[c];
  }
  out_.shear.push_back(shear_now_);
  out_.moment.push_back(moment_now_);
}

}  // namespace seastrip::timedomain::detail
