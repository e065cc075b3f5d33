#include "seastrip/strip/seakeeping.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <exception>
#include <map>

#include "frequency_plan.hpp"
#include "seastrip/strip/hydrodynamics_store.hpp"
#include "seastrip/core/error.hpp"
#include "../core/parallel_for.hpp"

namespace seastrip::strip {
namespace {

using core::parallel_for;

using complex = std::complex<double>;
constexpr complex imaginary_unit{0.0, 1.0};

// pressures += w * (heading q's incident and diffraction pressures, the radiation pressures).
void add_weighted(SectionPressures& pressures, const bem2d::HullPressures& solved, std::size_t q, double w) {
  if (pressures.radiation.rows() == 0) {
    const auto n = solved.radiation.rows();
    pressures = {Eigen::VectorXcd::Zero(n), Eigen::VectorXcd::Zero(n), Eigen::MatrixX3cd::Zero(n, 3)};
  }
  pressures.incident += w * solved.incident[q];
  pressures.diffraction += w * solved.diffraction[q];
  pressures.radiation += w * solved.radiation;
}

// Integral over the immersed section of e^{k z - i k y sin(beta)} dA, by Green's theorem along the
// hull contour (counter-clockwise, waterline closing it where the integrand's antiderivative
// (e^{kz} - 1)/k vanishes): int f dA = -oint (e^{kz} - 1)/k e^{-i k y s} dy.
complex incident_area_integral(const std::vector<Point2>& contour, double k, double sin_heading) {
  constexpr double offset = 0.7745966692414834;
  constexpr double weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  complex sum = 0.0;
  for (std::size_t i = 1; i < contour.size(); ++i) {
    const Point2 a = contour[i - 1];
    const Point2 b = contour[i];
    for (int q = 0; q < 3; ++q) {
      const double s = 0.5 * (1.0 + (q - 1) * offset);
      const double y = a.y + s * (b.y - a.y);
      const double z = a.z + s * (b.z - a.z);
      const double antiderivative = std::expm1(k * z) / k;
      sum -= weights[q] * (b.y - a.y) * antiderivative * std::polar(1.0, -k * y * sin_heading);
    }
  }
  return sum;
}

}  // namespace

GlobalCoefficients strip_coefficients(const ShipModel& ship, const std::vector<bem2d::Matrix3>& sectional_added_mass,
                                      const std::vector<bem2d::Matrix3>& sectional_damping, double omega, double speed) {
  // Section force f = -(i omega - U d/dx)[m(x) V(x)], m = a - i b / omega, section velocity
  // V = (i omega P - U P') eta, global force F = int P^T f dx (Salvesen, Tuck & Faltinsen 1970;
  // integrating the U d/dx term by parts gives their Table 1 and, from the aft end, the transom
  // terms). H = omega^2 A - i omega B is the force per unit motion.
  // P and dP/dx are real and mostly zeros: their products with the complex matrices are taken
  // as real-complex products (half the arithmetic of a complex one, a fortieth of the RAO set).
  const auto& stations = ship.stations();
  const Matrix36 slope = section_motion_slope();
  const auto section_velocity = [&](const Matrix36& p) {  // i omega P - U P'
    Matrix36c velocity;
    velocity.real() = -speed * slope;
    velocity.imag() = omega * p;
    return velocity;
  };
  const auto sectional_mass = [&](std::size_t s) {  // a - i b / omega
    Eigen::Matrix3cd m;
    m.real() = sectional_added_mass[s];
    m.imag() = -sectional_damping[s] / omega;
    return m;
  };
  Matrix6c h = Matrix6c::Zero();
  for (std::size_t s = 0; s < stations.size(); ++s) {
    const Matrix36 p = section_motion_map(stations[s].x);
    const Matrix36c momentum = sectional_mass(s) * section_velocity(p);
    h += stations[s].weight * (-imaginary_unit * omega * (p.transpose() * momentum) - speed * (slope.transpose() * momentum));
  }
  if (ship.options().transom_terms && !stations.empty()) {
    const auto& aft = stations.front();
    const Matrix36 p = section_motion_map(aft.x);
    h -= speed * (p.transpose() * (sectional_mass(0) * section_velocity(p)));
  }
  GlobalCoefficients result;
  result.added_mass = h.real() / (omega * omega);
  result.damping = -h.imag() / omega;
  return result;
}

double section_heading_deg(const ConditionResult& result) {
  return result.condition.heading_deg + (result.encounter_frequency < 0.0 ? 180.0 : 0.0);
}

double station_side_offset(const ShipModel& ship, std::size_t hull_index) {
  double half_width = 0.0;
  for (const auto& p : ship.hull().closed_contour(hull_index)) half_width = std::max(half_width, std::abs(p.y));
  return 1.2 * half_width;
}

// Per station, the incident wave's phase e^{-i k x cos(beta)} and its surge Froude-Krylov area
// integral depend on the wave (omega, heading) alone: formed once per distinct wave, not for each
// speed that meets it (three speeds in the S-175 RAO set; the area integral's exponentials and
// sines were a twentieth of its section hydrodynamics).
struct StationWaveTerms {
  std::vector<std::size_t> wave_of_condition;
  std::vector<std::vector<complex>> phase, surge_area_integral;  ///< [wave][station]
};

static StationWaveTerms station_wave_terms(const ShipModel& ship, const std::vector<ConditionResult>& results) {
  StationWaveTerms terms;
  std::map<std::pair<double, double>, std::size_t> wave_index;
  std::vector<std::size_t> representative;
  for (std::size_t c = 0; c < results.size(); ++c) {
    const auto [it, inserted] = wave_index.try_emplace({results[c].condition.omega, results[c].condition.heading_deg}, representative.size());
    if (inserted) representative.push_back(c);
    terms.wave_of_condition.push_back(it->second);
  }
  const auto& stations = ship.stations();
  terms.phase.assign(representative.size(), std::vector<complex>(stations.size()));
  terms.surge_area_integral = terms.phase;
  parallel_for(representative.size(), [&](std::size_t w) {
    const auto& r = results[representative[w]];
    const double k = r.wave_number;
    const double beta = r.condition.heading_deg * pi / 180.0;
    const double cos_beta = std::cos(beta), sin_beta = std::sin(beta);
    for (std::size_t s = 0; s < stations.size(); ++s) {
      terms.phase[w][s] = std::polar(1.0, -k * stations[s].x * cos_beta);
      terms.surge_area_integral[w][s] = incident_area_integral(stations[s].full_contour, k, sin_beta);
    }
  });
  return terms;
}

static void check_conditions(const std::vector<WaveCondition>& conditions) {
  IssueList issues;
  for (const auto& c : conditions) {
    if (!(c.omega > 0.0) || !std::isfinite(c.omega)) {
      issues.add({"conditions", 0, "omega", fmt::format("{}", c.omega), "wave frequencies must be > 0"});
    }
    if (!(c.speed >= 0.0) || !std::isfinite(c.speed)) {
      issues.add({"conditions", 0, "speed", fmt::format("{}", c.speed), "speeds must be >= 0"});
    }
    if (!std::isfinite(c.heading_deg)) issues.add({"conditions", 0, "heading", "", "must be finite"});
  }
  issues.throw_if_any();
}

// Each condition's wave number and encounter frequency, with the rejection of those whose
// encounter frequency is too low for strip theory; and the section frequencies' plan.
struct ConditionPlan {
  std::vector<ConditionResult> results;
  std::vector<double> heading_eff;  ///< the heading the sections see [deg] (section_heading_deg)
  detail::FrequencyPlan frequencies;
};

static ConditionPlan plan_conditions(const ShipModel& ship, const std::vector<WaveCondition>& conditions) {
  const auto& options = ship.options();
  const double g = options.gravity;
  const std::size_t n_conditions = conditions.size();
  ConditionPlan plan;
  plan.results.resize(n_conditions);
  plan.heading_eff.assign(n_conditions, 0.0);
  std::vector<double> encounter_abs(n_conditions, 0.0);
  std::vector<bool> valid(n_conditions, true);
  const double min_encounter = options.min_encounter_fraction * std::sqrt(g / ship.length());
  for (std::size_t c = 0; c < n_conditions; ++c) {
    auto& r = plan.results[c];
    r.condition = conditions[c];
    r.wave_number = waves::wave_number(conditions[c].omega, options.water_depth, g);
    r.encounter_frequency =
        encounter_frequency(conditions[c].omega, conditions[c].speed, conditions[c].heading_deg, g, options.water_depth);
    encounter_abs[c] = std::abs(r.encounter_frequency);
    plan.heading_eff[c] = section_heading_deg(r);
    if (encounter_abs[c] < min_encounter) {
      r.valid = valid[c] = false;
      r.message = fmt::format(
          "omega = {:g} rad/s, U = {:g} m/s, heading {:g} deg: encounter frequency {:.3g} rad/s is below {:.3g} "
          "rad/s (the waves ride with the ship); strip theory has no answer there, row left out",
          conditions[c].omega, conditions[c].speed, conditions[c].heading_deg, r.encounter_frequency, min_encounter);
    }
  }
  // Frequencies at which the sections are solved, and each condition's interpolation weights.
  plan.frequencies = detail::plan_section_frequencies(encounter_abs, valid, static_cast<std::size_t>(options.frequency_grid_count));
  return plan;
}

// The sections' results: coefficients per frequency node, forces interpolated per condition.
struct SectionResults {
  std::vector<std::vector<bem2d::Matrix3>> node_added_mass, node_damping;  ///< [node][station]
  /// [condition][station]: sectional excitation at |omega_e| and the effective heading.
  std::vector<std::vector<bem2d::ComplexVector3>> froude_krylov, direct, haskind;
  /// [condition][station]: diffracted elevation at the two sides (side_elevations only).
  std::vector<std::vector<std::array<complex, 2>>> side;
  /// [condition][station]: the sections' hull pressures (hull_pressures only).
  std::vector<std::vector<SectionPressures>> pressures;
  /// [station][node]: the first physics warning of the 2D solver (panel size vs wavelength, ...).
  std::vector<std::vector<std::string>> node_warnings;
};

static SectionResults empty_section_results(std::size_t n_nodes, std::size_t n_stations, std::size_t n_conditions,
                                            const SectionOutputs& outputs) {
  SectionResults sections;
  sections.node_added_mass.assign(n_nodes, std::vector<bem2d::Matrix3>(n_stations));
  sections.node_damping = sections.node_added_mass;
  sections.froude_krylov.assign(n_conditions, std::vector<bem2d::ComplexVector3>(n_stations, bem2d::ComplexVector3::Zero()));
  sections.direct = sections.froude_krylov;
  sections.haskind = sections.froude_krylov;
  sections.side.assign(outputs.side_elevations ? n_conditions : 0,
                       std::vector<std::array<complex, 2>>(n_stations, {complex(0.0), complex(0.0)}));
  sections.pressures.assign(outputs.hull_pressures ? n_conditions : 0, std::vector<SectionPressures>(n_stations));
  sections.node_warnings.assign(n_stations, std::vector<std::string>(n_nodes));
  return sections;
}

// Station s solved at the frequency nodes [first_node, end_node), with the incident waves of the
// conditions each node serves; their forces added to the conditions with the node's weight. One
// request and one result are reused across the nodes, so that their vectors keep their storage
// and a warm solve allocates nothing.
static void solve_station_nodes(const ShipModel& ship, std::size_t s, std::size_t first_node, std::size_t end_node, const ConditionPlan& plan,
                                const SectionOutputs& outputs, SectionResults& sections) {
  const auto& station = ship.stations()[s];
  const auto& nodes = plan.frequencies.nodes;
  bem2d::FrequencyRequest request;
  if (outputs.side_elevations) {
    const double offset = station_side_offset(ship, station.hull_index);
    request.elevation_points_y = {-offset, offset};
  }
  request.hull_pressures = outputs.hull_pressures;
  request.far_fields = false;  // strip theory uses the sections' forces, not their far fields
  bem2d::FrequencyResult solved;
  for (std::size_t j = first_node; j < end_node; ++j) {
    const auto& node_conditions = plan.frequencies.node_conditions[j];
    request.omega = nodes[j];
    request.headings_deg.clear();
    request.incident_wave_numbers.clear();
    for (const auto& nc : node_conditions) {
      request.headings_deg.push_back(plan.heading_eff[nc.condition]);
      request.incident_wave_numbers.push_back(plan.results[nc.condition].wave_number);
    }
    station.solver->solve(request, solved);
    sections.node_added_mass[j][s] = solved.added_mass;
    sections.node_damping[j][s] = solved.damping;
    if (!solved.warnings.empty()) {
      sections.node_warnings[s][j] = fmt::format("station x = {:.4g} m: {}", station.x, solved.warnings.front());
    }
    for (std::size_t q = 0; q < node_conditions.size(); ++q) {
      const auto [c, w] = node_conditions[q];
      sections.froude_krylov[c][s] += w * solved.excitation[q].froude_krylov;
      sections.direct[c][s] += w * solved.excitation[q].diffraction;
      sections.haskind[c][s] += w * solved.excitation[q].diffraction_haskind;
      if (outputs.side_elevations) {
        for (int side = 0; side < 2; ++side) sections.side[c][s][side] += w * solved.excitation[q].diffracted_elevation[side];
      }
      if (outputs.hull_pressures) add_weighted(sections.pressures[c][s], solved.hull_pressures, q, w);
    }
  }
}

// Section hydrodynamics as one parallel batch over stations x frequency nodes: tasks of a station
// and a run of its nodes, as many runs per station as give each thread about eight tasks (one on
// 2 threads and 25 stations; on 64 threads, 21 runs of 3 nodes), so that the threads share the
// work whatever the number of stations, while a run keeps its solver's incident waves (a
// condition's wave comes again at the neighbouring node; shorter runs than needed lose that: 4
// runs a station cost the S-175 RAO set 1 % on one core). A condition interpolates between two
// neighbouring nodes, which may lie in two runs of one station: the even runs are solved first,
// then the odd ones, so that no two tasks add to one condition and station at once. Such a sum
// has two terms, and a + b = b + a exactly: the results are the same on any number of threads.
static SectionResults solve_sections(const ShipModel& ship, const ConditionPlan& plan, const SectionOutputs& outputs,
                                     const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t n_stations = ship.stations().size();
  const std::size_t n_nodes = plan.frequencies.nodes.size();
  SectionResults sections = empty_section_results(n_nodes, n_stations, plan.results.size(), outputs);
  if (n_nodes == 0 || n_stations == 0) return sections;
  constexpr std::size_t tasks_per_thread = 8;
  const std::size_t wanted_runs = std::clamp<std::size_t>((tasks_per_thread * core::parallel_threads() + n_stations - 1) / n_stations, 1, n_nodes);
  const std::size_t nodes_per_run = (n_nodes + wanted_runs - 1) / wanted_runs;
  const std::size_t runs = (n_nodes + nodes_per_run - 1) / nodes_per_run;
  std::size_t done = 0;
  for (std::size_t parity = 0; parity < 2; ++parity) {
    const std::size_t runs_of_parity = (runs + 1 - parity) / 2;  // runs parity, parity + 2, ...
    parallel_for(n_stations * runs_of_parity, [&](std::size_t task) {
      const std::size_t s = task / runs_of_parity;
      const std::size_t first = (2 * (task % runs_of_parity) + parity) * nodes_per_run;
      const std::size_t end = std::min(first + nodes_per_run, n_nodes);
      solve_station_nodes(ship, s, first, end, plan, outputs, sections);
#pragma omp critical(strip_progress)
      {
        done += end - first;
        if (progress) progress(done, n_stations * n_nodes);
      }
    });
  }
  return sections;
}

// Condition c's sectional coefficients interpolated from the frequency nodes, its first physics
// warning, and the ship's added mass and damping (STF 1970, strip_coefficients).
static void add_coefficients(const ShipModel& ship, const SectionResults& sections,
                             const std::vector<std::pair<std::size_t, double>>& condition_nodes, ConditionResult& r) {
  const auto& options = ship.options();
  const std::size_t n_stations = ship.stations().size();
  std::vector<bem2d::Matrix3> a(n_stations, bem2d::Matrix3::Zero()), b(n_stations, bem2d::Matrix3::Zero());
  for (const auto& [node, w] : condition_nodes) {
    for (std::size_t s = 0; s < n_stations; ++s) {
      a[s] += w * sections.node_added_mass[node][s];
      b[s] += w * sections.node_damping[node][s];
    }
  }
  for (const auto& [node, w] : condition_nodes) {
    for (std::size_t s = 0; s < n_stations && r.message.empty(); ++s) {
      if (w != 0.0 && !sections.node_warnings[s][node].empty()) r.message = sections.node_warnings[s][node];
    }
  }
  const auto coefficients = strip_coefficients(ship, a, b, r.encounter_frequency, r.condition.speed);
  r.section_added_mass = std::move(a);
  r.section_damping = std::move(b);
  r.added_mass = coefficients.added_mass;
  r.damping = coefficients.damping;
  if (options.include_surge) r.added_mass(0, 0) = options.surge_added_mass_fraction * ship.mass().mass;
}

// Condition c's exciting forces: STF (1970) eqs. 35-37 with the speed terms of the diffraction
// part, and the sectional forces with the incident phase at each station.
static void add_excitation(const ShipModel& ship, const SectionResults& sections, const StationWaveTerms& wave_terms, std::size_t c,
                           const SectionOutputs& outputs, ConditionResult& r) {
  const auto& options = ship.options();
  const auto& stations = ship.stations();
  const std::size_t n_stations = stations.size();
  const double rho = options.water_density;
  const double g = options.gravity;
  const std::size_t wave = wave_terms.wave_of_condition[c];
  const double omega_e = r.encounter_frequency;
  const double speed = r.condition.speed;
  const double k = r.wave_number;
  const double cos_beta = std::cos(r.condition.heading_deg * pi / 180.0);
  const bool overtaking = omega_e < 0.0;
  const bool haskind_chosen = options.excitation == StripOptions::Excitation::haskind;
  Vector6c fk = Vector6c::Zero(), direct = Vector6c::Zero(), haskind = Vector6c::Zero();
  bem2d::ComplexVector3 direct_sum = bem2d::ComplexVector3::Zero(), haskind_sum = bem2d::ComplexVector3::Zero();
  // With omega_e < 0 the sections were solved at |omega_e| for the mirrored wave; back to
  // e^{i omega_e t}: pressure terms conjugate, velocity (diffraction) terms change sign too.
  const auto pressure_term = [&](const bem2d::ComplexVector3& f) { return overtaking ? bem2d::ComplexVector3(f.conjugate()) : f; };
  const auto velocity_term = [&](const bem2d::ComplexVector3& f) { return overtaking ? bem2d::ComplexVector3(-f.conjugate()) : f; };
  for (std::size_t s = 0; s < n_stations; ++s) {
    const auto& st = stations[s];
    const complex phase = wave_terms.phase[wave][s];
    const bem2d::ComplexVector3 f_fk = pressure_term(sections.froude_krylov[c][s]);
    const bem2d::ComplexVector3 f_direct = velocity_term(sections.direct[c][s]);
    const bem2d::ComplexVector3 f_haskind = velocity_term(sections.haskind[c][s]);
    const Matrix36 p = section_motion_map(st.x);
    fk += st.weight * phase * (p.transpose() * f_fk);
    direct += st.weight * phase * (p.transpose() * f_direct);
    haskind += st.weight * phase * (p.transpose() * f_haskind);
    r.section_froude_krylov.push_back(phase * f_fk);
    if (outputs.side_elevations && !overtaking) {
      r.section_side_diffracted_elevation.push_back({phase * sections.side[c][s][0], phase * sections.side[c][s][1]});
    }
    r.section_diffraction.push_back(phase * (haskind_chosen ? f_haskind : f_direct));
    direct_sum += st.weight * phase * f_direct;
    haskind_sum += st.weight * phase * f_haskind;
    // Surge Froude-Krylov: F1 = -int grad_x p dV = i k cos(beta) int p dV.
    fk(0) += st.weight * phase * rho * g * imaginary_unit * k * cos_beta * wave_terms.surge_area_integral[wave][s];
  }
  // Speed terms: F5 -= U/(i omega_e) int h3 dx, F6 += U/(i omega_e) int h2 dx (STF eq. 37).
  const complex speed_factor = speed / (imaginary_unit * omega_e);
  direct(4) -= speed_factor * direct_sum(1);
  direct(5) += speed_factor * direct_sum(0);
  haskind(4) -= speed_factor * haskind_sum(1);
  haskind(5) += speed_factor * haskind_sum(0);
  if (options.transom_terms) {
    const auto& aft = stations.front();
    const complex phase = wave_terms.phase[wave].front();  // e^{-i k x cos(beta)} at the aft station
    const Matrix36 p = section_motion_map(aft.x);
    const auto transom = [&](const bem2d::ComplexVector3& eff) {
      return Vector6c(speed_factor * phase * (p.transpose() * velocity_term(eff)));
    };
    direct += transom(sections.direct[c].front());
    haskind += transom(sections.haskind[c].front());
  }
  r.froude_krylov = fk;
  r.diffraction = direct;
  r.diffraction_haskind = haskind;
  r.excitation = fk + (haskind_chosen ? haskind : direct);
  if (!options.include_surge) r.excitation(0) = 0.0;
}

// compute_hydrodynamics without a store: the sections solved, the forces summed.
static std::vector<ConditionResult> solve_hydrodynamics(const ShipModel& ship, const std::vector<WaveCondition>& conditions,
                                                        const std::function<void(std::size_t, std::size_t)>& progress,
                                                        const SectionOutputs& outputs) {
  check_conditions(conditions);
  ConditionPlan plan = plan_conditions(ship, conditions);
  SectionResults sections = solve_sections(ship, plan, outputs, progress);
  auto& results = plan.results;
  const StationWaveTerms wave_terms = station_wave_terms(ship, results);
  parallel_for(results.size(), [&](std::size_t c) {
    auto& r = results[c];
    if (!r.valid) return;
    add_coefficients(ship, sections, plan.frequencies.condition_nodes[c], r);
    if (outputs.hull_pressures) r.section_hull_pressures = std::move(sections.pressures[c]);
    add_excitation(ship, sections, wave_terms, c, outputs, r);
  });
  return std::move(results);
}

std::vector<ConditionResult> compute_hydrodynamics(const ShipModel& ship, const std::vector<WaveCondition>& conditions,
                                                   const std::function<void(std::size_t, std::size_t)>& progress,
                                                   const SectionOutputs& outputs, HydrodynamicsStore* store) {
  if (store == nullptr) return solve_hydrodynamics(ship, conditions, progress, outputs);
  const std::string key = hydrodynamics_key(ship, conditions, outputs);
  // A store's results must at least be one per condition, of that condition (the key says the
  // rest); anything else is not ours and is solved again.
  if (auto stored = store->load(key); stored && stored->size() == conditions.size()) {
    const bool same = std::equal(conditions.begin(), conditions.end(), stored->begin(), [](const WaveCondition& c, const ConditionResult& r) {
      return c.speed == r.condition.speed && c.heading_deg == r.condition.heading_deg && c.omega == r.condition.omega;
    });
    if (same) return std::move(*stored);
  }
  auto results = solve_hydrodynamics(ship, conditions, progress, outputs);
  store->save(key, results);
  return results;
}

MotionEquations motion_equations(const ShipModel& ship, const ShipRollDampingModel& roll_model) {
  roll_model.validate();
  MotionEquations e;
  e.mass_matrix = ship.mass_matrix();
  e.restoring = ship.restoring();
  e.centre_of_gravity = ship.mass().centre_of_gravity;
  e.include_surge = ship.options().include_surge;
  if (roll_model.kind == ShipRollDampingModel::Kind::ikeda) {
    e.amplitude_dependent_roll_damping = true;
    e.roll_damping = [&ship, roll_model](double amplitude, double omega_e, double speed, double wave_damping_about_g) {
      return ship_roll_damping(ship, roll_model, amplitude, omega_e, speed, wave_damping_about_g);
    };
  } else {
    e.roll_damping = [linear = roll_model.user_linear](double, double, double, double) {
      ShipRollDamping viscous;
      viscous.user_linear = linear;
      return viscous;
    };
  }
  return e;
}

void solve_motions(const ShipModel& ship, std::vector<ConditionResult>& results, const ShipRollDampingModel& roll_model,
                   const RollLinearisation& linearisation, const ExternalTerms& external,
                   const std::vector<MotionPoint>& points) {
  solve_motions(motion_equations(ship, roll_model), results, linearisation, external, points);
}

namespace {

void check_linearisation(const RollLinearisation& linearisation, std::size_t conditions) {
  IssueList issues;
  if (!(linearisation.roll_amplitude > 0.0) || !(linearisation.wave_amplitude >= 0.0)) {
    issues.add({"roll damping", 0, "roll_amplitude / wave_amplitude", "", "roll amplitude must be > 0, wave amplitude >= 0"});
  }
  if (!linearisation.roll_amplitudes.empty() && linearisation.roll_amplitudes.size() != conditions) {
    issues.add({"roll damping", 0, "roll_amplitudes", std::to_string(linearisation.roll_amplitudes.size()),
                "give one roll amplitude per condition or none"});
  }
  issues.throw_if_any();
}

// The motions of G and of the points from the motions of O.
void record_motions(ConditionResult& r, const Vector6c& motions, const Vector3& g_position, const std::vector<MotionPoint>& points) {
  const double omega_e = r.encounter_frequency;
  const double k = r.wave_number;
  const double beta = r.condition.heading_deg * pi / 180.0;
  r.motions = motions;
  r.point_vertical_motion.clear();
  r.point_vertical_acceleration.clear();
  r.point_relative_motion.clear();
  const Eigen::Vector3cd rotation = motions.tail<3>();
  const Eigen::Vector3cd translation = motions.head<3>() + rotation.cross(g_position.cast<complex>());
  r.motions_at_g.head<3>() = translation;
  r.motions_at_g.tail<3>() = rotation;
  for (const auto& point : points) {
    const Vector3& p = point.position;
    const complex vertical = motions(2) + motions(3) * p.y() - motions(4) * p.x();
    const complex incident = std::polar(1.0, -k * (p.x() * std::cos(beta) + p.y() * std::sin(beta)));
    r.point_vertical_motion.push_back(vertical);
    r.point_vertical_acceleration.push_back(-omega_e * omega_e * vertical);
    r.point_relative_motion.push_back(incident - vertical);
  }
}

}  // namespace

void solve_motions(const MotionEquations& equations, std::vector<ConditionResult>& results,
                   const RollLinearisation& linearisation, const ExternalTerms& external,
                   const std::vector<MotionPoint>& points) {
  check_linearisation(linearisation, results.size());
  const Vector3& g_position = equations.centre_of_gravity;
  const double z_g = g_position.z();
  parallel_for(results.size(), [&](std::size_t c) {
    auto& r = results[c];
    if (!r.valid) return;
    const double omega_e = r.encounter_frequency;
    const double speed = r.condition.speed;
    // Equations of motion about O.
    const double b44_about_g = r.damping(3, 3) + z_g * (r.damping(3, 1) + r.damping(1, 3)) + z_g * z_g * r.damping(1, 1);
    Matrix6c base = (-omega_e * omega_e * (equations.mass_matrix + r.added_mass) + equations.restoring + external.stiffness).cast<complex>() +
                    imaginary_unit * omega_e * (r.damping + external.damping).cast<complex>();
    if (!equations.include_surge) {
      base.row(0).setZero();
      base.col(0).setZero();
      base(0, 0) = 1.0;
    }
    const auto solve_with = [&](double roll_amplitude) {
      ShipRollDamping viscous;
      if (equations.roll_damping) viscous = equations.roll_damping(roll_amplitude, std::abs(omega_e), speed, b44_about_g);
      Matrix6c system = base;
      system(3, 3) += imaginary_unit * omega_e * viscous.added();
      const Eigen::PartialPivLU<Matrix6c> lu(system);
      Vector6c x = lu.solve(r.excitation);
      if (!x.allFinite()) {
        throw NumericalError(fmt::format(
            "strip: the equations of motion are singular at omega = {:g} rad/s (omega_e = {:g}), U = {:g} m/s, "
            "heading {:g} deg; an undamped resonance without restoring? add damping or exclude surge",
            r.condition.omega, omega_e, speed, r.condition.heading_deg));
      }
      return std::pair{x, viscous};
    };
    double amplitude = linearisation.roll_amplitudes.empty() ? linearisation.roll_amplitude : linearisation.roll_amplitudes[c];
    auto [motions, viscous] = solve_with(amplitude);
    int iterations = 1;
    if (linearisation.wave_amplitude > 0.0 && equations.amplitude_dependent_roll_damping) {
      const double zeta = linearisation.wave_amplitude;
      const double floor = 1e-5;
      const auto residual = [&](double phi) {
        ++iterations;
        return zeta * std::abs(solve_with(phi).first(3)) - phi;
      };
      const double upper = zeta * std::abs(solve_with(floor).first(3));
      if (upper <= floor) {
        amplitude = floor;
      } else {
        std::uintmax_t max_iterations = 60;
        const auto tolerance = [](double lo, double hi) { return std::abs(hi - lo) <= 1e-8 * std::max(hi, 1e-6); };
        const auto bracket = boost::math::tools::toms748_solve(residual, floor, upper, tolerance, max_iterations);
        amplitude = 0.5 * (bracket.first + bracket.second);
        if (!tolerance(bracket.first, bracket.second)) {
          throw NumericalError(fmt::format(
              "strip: the roll-damping iteration did not converge at omega = {:g} rad/s, heading {:g} deg "
              "(roll between {:.4g} and {:.4g} rad); linearise at a fixed roll amplitude instead",
              r.condition.omega, r.condition.heading_deg, bracket.first, bracket.second));
        }
      }
      std::tie(motions, viscous) = solve_with(amplitude);
    }
    r.roll_damping = viscous;
    r.roll_amplitude = amplitude;
    r.roll_iterations = iterations;
    record_motions(r, motions, g_position, points);
  });
}

std::vector<ConditionResult> solve_conditions(const ShipModel& ship, const std::vector<WaveCondition>& conditions,
                                              const ShipRollDampingModel& roll_model,
                                              const RollLinearisation& linearisation, const ExternalTerms& external,
                                              const std::vector<MotionPoint>& points,
                                              const std::function<void(std::size_t, std::size_t)>& progress,
                                              const SectionOutputs& outputs, HydrodynamicsStore* store) {
  roll_model.validate();
  auto results = compute_hydrodynamics(ship, conditions, progress, outputs, store);
  solve_motions(ship, results, roll_model, linearisation, external, points);
  return results;
}

std::vector<GlobalCoefficients> radiation_coefficients(const ShipModel& ship, const std::vector<double>& encounter_frequencies,
                                                       double speed) {
  {
    IssueList issues;
    for (double w : encounter_frequencies) {
      if (!(w > 0.0) || !std::isfinite(w)) issues.add({"radiation coefficients", 0, "omega_e", fmt::format("{}", w), "must be > 0"});
    }
    if (!(speed >= 0.0) || !std::isfinite(speed)) issues.add({"radiation coefficients", 0, "speed", fmt::format("{}", speed), "must be >= 0"});
    issues.throw_if_any();
  }
  const auto& stations = ship.stations();
  const std::size_t n_omega = encounter_frequencies.size();
  std::vector<std::vector<bem2d::Matrix3>> a(n_omega, std::vector<bem2d::Matrix3>(stations.size()));
  auto b = a;
  parallel_for(stations.size(), [&](std::size_t s) {
    bem2d::FrequencyRequest request;
    request.headings_deg.clear();  // radiation only
    request.far_fields = false;
    bem2d::FrequencyResult r;
    for (std::size_t i = 0; i < n_omega; ++i) {
      request.omega = encounter_frequencies[i];
      stations[s].solver->solve(request, r);
      a[i][s] = r.added_mass;
      b[i][s] = r.damping;
    }
  });
  std::vector<GlobalCoefficients> out;
  for (std::size_t i = 0; i < n_omega; ++i) out.push_back(strip_coefficients(ship, a[i], b[i], encounter_frequencies[i], speed));
  return out;
}

InfiniteFrequencyTerms infinite_frequency_terms(const ShipModel& ship, double speed) {
  // The operator form of strip_coefficients with m = a_inf (b = 0): the omega^2 part is A_inf,
  // the omega^1 part B_inf(U), the omega^0 part C'(U) (with the sign of a restoring force).
  const auto& stations = ship.stations();
  const Matrix36 slope = section_motion_slope();
  InfiniteFrequencyTerms t;
  const auto add = [&](const Matrix36& p, const Eigen::Matrix3d& a_inf, double weight) {
    t.added_mass += weight * p.transpose() * a_inf * p;
    t.damping += -weight * speed * (p.transpose() * a_inf * slope - slope.transpose() * a_inf * p);
    t.stiffness += -weight * speed * speed * slope.transpose() * a_inf * slope;
  };
  std::vector<Eigen::Matrix3d> a_inf(stations.size());
  parallel_for(stations.size(), [&](std::size_t s) { a_inf[s] = stations[s].solver->infinite_frequency_added_mass(); });
  for (std::size_t s = 0; s < stations.size(); ++s) add(section_motion_map(stations[s].x), a_inf[s], stations[s].weight);
  if (ship.options().transom_terms && !stations.empty()) {
    // Boundary term -U P_A^T m_A V_A with m_A = a_inf,A: B += U P^T a P (omega^1), C' += -U^2 P^T a P'.
    const Matrix36 p = section_motion_map(stations.front().x);
    t.damping += speed * p.transpose() * a_inf.front() * p;
    t.stiffness += -speed * speed * p.transpose() * a_inf.front() * slope;
  }
  return t;
}

}  // namespace seastrip::strip
