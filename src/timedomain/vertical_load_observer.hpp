#pragma once
// Private to the timedomain module: the vertical shear force and bending moment at the cuts of a
// strip::VerticalLoadModel, observed at every recorded step of a ship's run (strip/loads.hpp):
//
//   V = m_c (z'' - x_c theta'') + g m_c - [sectional fluid forces forward of the cut] - V_still,
//
// the fluid forces being the stations' hydrostatic (+ Froude-Krylov) forces (exact wetted hull,
// or the linear buoyancy rho g B (z - x theta)), the linear wave forces (diffraction with STF's
// speed terms, and Froude-Krylov unless the hull integrates it) and the radiation of the cut's
// memory (memory::LoadRadiation: A, B, C and the convolution over the whole motion history).
#include <complex>
#include <vector>

#include "convolution_history.hpp"
#include "phasor_clock.hpp"
#include "seastrip/strip/loads.hpp"
#include "seastrip/timedomain/rigid_body.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"

namespace seastrip::timedomain::detail {

/// The linear wave loads of the cuts: per component and cut, shear and moment per unit amplitude.
struct WaveLoads {
  std::vector<std::vector<std::complex<double>>> shear, moment;
  std::vector<double> omegas, phases, amplitudes;  ///< per component: omega_e, phase, amplitude
  double ramp_time = 0.0;
};

class VerticalLoadObserver {
 public:
  /// `hull` (with `hull_model`, its index among the models) when the forces come from the exact
  /// wetted hull, else null (linear restoring). Fills `out`'s still-water values.
  VerticalLoadObserver(const strip::ShipModel& ship, const strip::VerticalLoadModel& loads, const memory::LoadRadiation& radiation, const WaveLoads& waves,
                       const ShipWettedHull* hull, std::size_t hull_model, double gravity, double time_step, std::size_t steps,
                       ShipTimeSeries& out);

  /// Not copyable: groups_ point into runs_.
  VerticalLoadObserver(const VerticalLoadObserver&) = delete;
  VerticalLoadObserver& operator=(const VerticalLoadObserver&) = delete;

  /// Every step: the history; recorded steps: their shear and moment into the series.
  void operator()(const Observation& o);

 private:
  void add_history(const Vector6& x, const Vector6& v);
  void station_forces(const Observation& o);
  void form_history_sums(std::size_t n);
  /// K_v or K_d entry (row, column) of a cut's memory at a lag, 0 beyond its end.
  [[nodiscard]] double sample(std::size_t cut, int row, int column, std::size_t lag, bool velocity) const;

  const strip::VerticalLoadModel& loads_;
  const memory::LoadRadiation& radiation_;
  const WaveLoads& waves_;
  bool exact_hull_ = false;
  std::size_t hull_model_ = 0;
  double gravity_ = 0.0, h_ = 0.0;
  ShipTimeSeries& out_;
  PhasorClock clock_;
  std::vector<double> station_x_, station_force_;
  std::vector<std::vector<KernelRun>> runs_;  ///< per cut: the rows' (0 shear, 1 moment) even-lag hat-filtered runs
  std::vector<RunGroup> groups_;               ///< every cut's runs by mode, into run_dots_ (cut after cut, in runs_' order)
  std::vector<double> run_dots_, group_dots_;
  HistoryDots dots_;
  std::vector<Eigen::Vector2d> history_sums_;
  std::array<std::vector<double>, 6> position_by_mode_, velocity_by_mode_;
  std::vector<double> shear_now_, moment_now_;
};

}  // namespace seastrip::timedomain::detail
