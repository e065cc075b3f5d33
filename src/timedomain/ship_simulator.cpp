// The ship's time domain on the rigid-body core: the force models it composes, and the record
// (timedomain/ship_simulation.hpp).
#include <fmt/format.h>

#include <memory>

#include "heading.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/timedomain/forces/linear_excitation.hpp"
#include "seastrip/timedomain/forces/linear_spring_damper.hpp"
#include "seastrip/timedomain/forces/radiation_convolution.hpp"
#include "seastrip/timedomain/forces/radiation_state_space.hpp"
#include "seastrip/timedomain/forces/viscous_roll_damping.hpp"
#include "seastrip/timedomain/forces/wetted_hull.hpp"
#include "seastrip/timedomain/physics_checks.hpp"
#include "seastrip/timedomain/rigid_body.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"
#include "vertical_load_observer.hpp"

namespace seastrip::timedomain {
namespace {

using Models = std::vector<std::shared_ptr<const ForceModel>>;

void check_options(const memory::StripMemory& memory, const ShipSimulationOptions& options, double water_depth, bool loads) {
  IssueList issues;
  issues.collect([&] { options.validate(); });  // every problem at once: the options' own and the cross-checks
  if (loads && options.integrator == Integrator::adaptive) {
    issues.add({"ship simulation", 0, "integrator", "adaptive",
                "the vertical loads' radiation memory is a convolution over the history on the time-step grid: use rk4 or abm4 "
                "with loads"});
  }
  if (water_depth < waves::deep_water && memory.speed() > 0.0) {  // ill-posed with speed (see the message)
    issues.add({"ship simulation", 0, "speed", fmt::format("{:g} m/s", memory.speed()),
                fmt::format("in water {:g} m deep the time domain runs at zero speed only: there the damping does not "
                            "vanish as omega -> 0, and STF's U^2/omega_e^2 B33 pitch damping becomes a moment "
                            "U^2 b33(0) int eta5 dt that grows without bound (docs/theory/timedomain.md, \"Finite "
                            "depth\"); use rao / sea at speed",
                            water_depth)});
  }
  if (std::abs(memory.time_step() - 0.5 * options.time_step) > 1e-9 * options.time_step) {
    issues.add({"ship simulation", 0, "time_step", fmt::format("{:g}", options.time_step),
                fmt::format("the memory kernels must be sampled at half the time step ({:g} s), not {:g} s", 0.5 * options.time_step,
                            memory.time_step())});
  }
  if (options.diffraction_elevation && options.force_model == ShipForceModel::linear) {
    issues.add({"ship simulation", 0, "diffraction_elevation", "true",
                "applies to the non-linear force models only (the linear model has no wetted surface)"});
  }
  issues.throw_if_any();
}

// The diffracted elevation beside every station per component, for the wetted hull's clipping
// (needs omega_e > 0: head to beam seas, or waves not overtaking).
std::vector<std::vector<std::array<std::complex<double>, 2>>> side_diffraction(const strip::ShipModel& ship,
                                                                               const std::vector<ShipWave>& waves,
                                                                               const std::vector<strip::ConditionResult>& hydro) {
  std::vector<std::vector<std::array<std::complex<double>, 2>>> side(waves.size());
  for (std::size_t c = 0; c < hydro.size(); ++c) {
    const auto& r = hydro[c];
    if (r.section_side_diffracted_elevation.size() != ship.stations().size()) {
      throw InputError({{"ship simulation", 0, "diffraction_elevation", "true",
                         fmt::format("wave component {} (omega {:.4g} rad/s, heading {:g} deg) overtakes the ship (omega_e = {:.4g} "
                                     "rad/s): the diffracted elevation is only available for omega_e > 0",
                                     c + 1, waves[c].omega, waves[c].heading_deg, r.encounter_frequency)}});
    }
    side[c].assign(ship.hull().stations().size(), {std::complex<double>(0.0), std::complex<double>(0.0)});
    for (std::size_t s = 0; s < ship.stations().size(); ++s) side[c][ship.stations()[s].hull_index] = r.section_side_diffracted_elevation[s];
  }
  return side;
}

}  // namespace

ShipSimulator::ShipSimulator(const strip::ShipModel& ship, const memory::StripMemory& memory, std::vector<ShipWave> waves,
                             const ShipSimulationOptions& options, const strip::VerticalLoadModel* loads,
                             strip::HydrodynamicsStore* hydrodynamics_store)
    : ship_(ship), memory_(memory), waves_(std::move(waves)), options_(options), loads_(loads) {
  check_options(memory, options_, ship.options().water_depth, loads != nullptr);
  std::vector<strip::WaveCondition> conditions;
  for (const auto& w : waves_) conditions.push_back({memory.speed(), w.heading_deg, w.omega});
  const auto hydrodynamics =
      strip::compute_hydrodynamics(ship, conditions, {}, {.side_elevations = options_.diffraction_elevation}, hydrodynamics_store);
  for (const auto& r : hydrodynamics) {
    if (!r.valid) throw InputError({{"ship simulation", 0, "waves", "", r.message}});
    encounter_.push_back(r.encounter_frequency);
  }
  compose_models(hydrodynamics);
  check_memory_kramers_kronig(memory.section_kramers_kronig_damping(), setup_);
  if (loads_) prepare_loads(hydrodynamics);
}

void ShipSimulator::compose_models(const std::vector<strip::ConditionResult>& hydrodynamics) {
  const bool exact_fk = options_.force_model == ShipForceModel::nonlinear_hydrostatics_fk;
  // The linear exciting force that stays linear: all of it, or without its Froude-Krylov part
  // (except in surge, which the strips do not carry) when the wetted hull integrates it.
  std::vector<ExcitationComponent> excitation;
  for (std::size_t c = 0; c < waves_.size(); ++c) {
    strip::Vector6c force = hydrodynamics[c].excitation;
    if (exact_fk) force.tail<5>() -= hydrodynamics[c].froude_krylov.tail<5>();
    excitation.push_back({waves_[c].amplitude, encounter_[c], waves_[c].phase, force});
  }
  excitation_ = std::make_shared<LinearExcitation>(std::move(excitation), options_.ramp_time);
  Models models{excitation_};
  if (options_.force_model == ShipForceModel::linear) {
    models.push_back(std::make_shared<LinearSpringDamper>("linear restoring", ship_.restoring()));
  } else {
    wetted_hull_ = std::make_shared<ShipWettedHull>(ship_);
    std::vector<HullWave> hull_waves;
    std::vector<IncidentComponent> components;
    for (std::size_t c = 0; c < waves_.size(); ++c) {
      const double k = hydrodynamics[c].wave_number;
      hull_waves.push_back({waves_[c].amplitude, k, encounter_[c], waves_[c].phase, waves_[c].heading_deg});
      const auto [cos_heading, sin_heading] = detail::heading_direction(waves_[c].heading_deg);
      components.push_back({waves_[c].amplitude, k, cos_heading, sin_heading, waves_[c].phase});
    }
    // Many long-crested components: tabulated depth profiles; a few: every vertex exactly, which is then cheaper.
    if (components.size() >= 8) wetted_hull_->prepare_waves(components);
    if (options_.diffraction_elevation) wetted_hull_->set_side_diffraction(side_diffraction(ship_, waves_, hydrodynamics));
    wetted_hull_model_ = models.size();
    models.push_back(std::make_shared<WettedHull>(wetted_hull_, std::move(hull_waves), options_.ramp_time, exact_fk,
                                                  ship_.restoring(), loads_ != nullptr));
  }
  // The sections' memory: K_v, K_d, A_inf, B_inf(U), C'(U), held by memory_ (kept by reference).
  const std::shared_ptr<const memory::RadiationKernels> kernels(std::shared_ptr<const memory::StripMemory>(), &memory_.kernels());
  if (options_.engine == RadiationEngine::state_space) {
    models.push_back(std::make_shared<RadiationStateSpace>(std::make_shared<const memory::ShipStateSpace>(memory_, options_.state_space)));
  } else {
    models.push_back(std::make_shared<RadiationConvolution>(kernels));
  }
  if (options_.roll_linear_damping > 0.0 || options_.roll_quadratic_damping > 0.0) {
    models.push_back(std::make_shared<ViscousRollDamping>(options_.roll_linear_damping, options_.roll_quadratic_damping));
  }
  if (!options_.external.stiffness.isZero(0.0) || !options_.external.damping.isZero(0.0)) {
    models.push_back(std::make_shared<LinearSpringDamper>("external", options_.external.stiffness, options_.external.damping));
  }
  // Surge: a fraction of the mass as added mass when the strips carry it, else held at zero.
  Matrix6 mass = ship_.mass_matrix();
  RigidBodyOptions rigid;
  rigid.time_step = options_.time_step;
  rigid.duration = options_.duration;
  rigid.integrator = options_.integrator;
  rigid.relative_tolerance = options_.relative_tolerance;
  rigid.record_every = options_.record_every;
  rigid.initial_motions = options_.initial_motions;
  if (ship_.options().include_surge) {
    mass(0, 0) += ship_.options().surge_added_mass_fraction * ship_.mass().mass;
  } else {
    rigid.held[0] = true;
  }
  core_ = std::make_shared<const RigidBodySimulator>(mass, std::move(models), rigid);
}

void ShipSimulator::prepare_loads(const std::vector<strip::ConditionResult>& hydrodynamics) {
  load_radiation_ = memory_.vertical_load_radiation(*loads_);
  // Linear wave forces of the forward part of each cut (strip/loads.hpp): the Froude-Krylov
  // force unless it is integrated over the exact wetted hull, and the diffraction force with
  // its speed terms U / (i omega_e) h(x_c) and U / (i omega_e) int h.
  const bool linear_froude_krylov = options_.force_model != ShipForceModel::nonlinear_hydrostatics_fk;
  const auto& stations = ship_.stations();
  for (const auto& r : hydrodynamics) {
    const std::complex<double> speed_factor = memory_.speed() / std::complex<double>(0.0, r.encounter_frequency);
    std::vector<std::complex<double>> shear, moment;
    for (const auto& cut : loads_->cuts()) {
      std::complex<double> v = 0.0, m = 0.0, diffraction_at_cut = 0.0, diffraction_forward = 0.0;
      for (std::size_t s = 0; s < stations.size(); ++s) {
        const std::size_t h = stations[s].hull_index;
        const std::complex<double> diffraction = r.section_diffraction[s](1);
        const std::complex<double> f = diffraction + (linear_froude_krylov ? r.section_froude_krylov[s](1) : 0.0);
        v += cut.shear_weights[h] * f;
        m += cut.moment_weights[h] * f;
        diffraction_at_cut += cut.boundary_weights[h] * diffraction;
        diffraction_forward += cut.shear_weights[h] * diffraction;
      }
      shear.push_back(v + speed_factor * diffraction_at_cut);
      moment.push_back(m + speed_factor * diffraction_forward);
    }
    wave_shear_.push_back(std::move(shear));
    wave_moment_.push_back(std::move(moment));
  }
}

ShipTimeSeries ShipSimulator::run(const std::function<void(double, double)>& progress) const {
  ShipTimeSeries out;
  std::function<void(const Observation&)> observer;
  detail::WaveLoads wave_loads{wave_shear_, wave_moment_, encounter_, {}, {}, options_.ramp_time};
  for (const auto& w : waves_) {
    wave_loads.phases.push_back(w.phase);
    wave_loads.amplitudes.push_back(w.amplitude);
  }
  const auto steps = static_cast<std::size_t>(std::ceil(options_.duration / options_.time_step - 1e-9));
  std::unique_ptr<detail::VerticalLoadObserver> load_observer;
  if (loads_) {
    load_observer = std::make_unique<detail::VerticalLoadObserver>(ship_, *loads_, load_radiation_, wave_loads, wetted_hull_.get(),
                                                                   wetted_hull_model_, ship_.options().gravity, options_.time_step,
                                                                   steps, out);
    observer = [&](const Observation& o) { (*load_observer)(o); };
  }
  auto record = core_->run(progress, observer);
  out.time = std::move(record.time);
  out.motions = std::move(record.motions);
  out.diagnostics = setup_;
  out.diagnostics.append(record.diagnostics);
  out.wave.reserve(out.time.size());
  for (double t : out.time) out.wave.push_back(excitation_->elevation(t));  // ramped, as the forces see it
  return out;
}

}  // namespace seastrip::timedomain
