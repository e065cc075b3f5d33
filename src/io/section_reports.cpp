// The terminal reports of the section commands (io/reports.hpp).
#include <cmath>

#include "report_format.hpp"
#include "seastrip/io/reports.hpp"

namespace seastrip::io {

using detail::put;
using detail::water_depth_text;

std::string hydro2d_report(const scenario::SectionHydrodynamicsResult& run) {
  std::string out;
  const auto& p = run.properties;
  put(out, "seastrip hydro2d — Frank close-fit, {} (per unit length, e^(+i omega t))\n", water_depth_text(run.water_depth));
  put(out, "section     {}{}\n", run.section_source, run.symmetric ? " (symmetric half-section)" : " (full contour)");
  put(out, "            beam {:.4g} m, draft {:.4g} m, area {:.4g} m^2, area coefficient {:.4f}, centroid z {:.4g} m\n",
      p.waterline_beam, p.draft, p.area, p.area_coefficient, p.centroid_z);
  put(out, "panels      {} hull{}, {}; {}\n", run.hull_panels, run.symmetric ? " (half)" : "",
      run.lid_panels > 0 ? fmt::format("{} lid (irregular frequencies removed)", run.lid_panels)
                         : std::string("no lid (irregular frequencies NOT removed)"),
      run.coarse_hull_panels > 0 ? fmt::format("Richardson extrapolation with the {}-panel mesh", run.coarse_hull_panels)
                                 : std::string("no Richardson extrapolation"));
  put(out, "reference   roll and moments about (y, z) = ({:g}, {:g}) m; rho = {:g} kg/m^3, g = {:g} m/s^2; heading {:g} deg\n",
      run.reference_point.y, run.reference_point.z, run.water_density, run.gravity, run.heading_deg);
  std::string irregular;
  for (double w : run.irregular_frequencies) irregular += fmt::format(" {:.4g}", w);
  put(out, "irregular   estimated irregular frequencies (rad/s):{}{}\n", irregular,
      run.lid_panels > 0 ? " (suppressed by the lid)" : "");
  const auto& a = run.infinite_frequency_added_mass;
  put(out, "a_inf       a22 = {:.6g}  a33 = {:.6g}  a44 = {:.6g}  a24 = {:.6g}  a23 = {:.6g}  a34 = {:.6g}\n", a(0, 0),
      a(1, 1), a(2, 2), a(0, 2), a(0, 1), a(1, 2));
  put(out, "\n{:>8} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "omega", "a22", "b22", "a33", "b33",
      "a44", "b44", "|F2|", "|F3|", "|F4|");
  for (const auto& r : run.results) {
    const auto& f = r.excitation.front().total;
    put(out, "{:8.4f} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e}\n", r.omega,
        r.added_mass(0, 0), r.damping(0, 0), r.added_mass(1, 1), r.damping(1, 1), r.added_mass(2, 2), r.damping(2, 2),
        std::abs(f(0)), std::abs(f(1)), std::abs(f(2)));
  }
  return out;
}

std::string motions2d_report(const scenario::SectionMotionsResult& run) {
  std::string out;
  const auto& p = run.properties;
  const auto& b = run.body;
  put(out, "seastrip motions2d — sway, heave and roll in regular waves (frequency domain, e^(+i omega t))\n");
  put(out, "case        {}\n", run.case_source);
  put(out, "section     {}: beam {:.4g} m, draft {:.4g} m, area {:.4g} m^2, area coefficient {:.4f}\n", run.section_source,
      p.waterline_beam, p.draft, p.area, p.area_coefficient);
  put(out, "body        per metre: mass {:.5g} kg/m, z_G {:.4g} m, I_xx(G) {:.5g} kg m^2/m; GM {:.4g} m (inputs for {:g} m of body)\n",
      b.mass, b.centre_of_gravity.z, b.roll_inertia_about_g, run.metacentric_height, run.body_length);
  put(out, "natural     heave {:.4g} rad/s ({:.4g} s), roll {:.4g} rad/s ({:.4g} s), undamped, with A(omega_n)\n",
      run.natural.heave, 2.0 * pi / run.natural.heave, run.natural.roll, 2.0 * pi / run.natural.roll);
  put(out, "waves       heading {:g} deg, rho {:g} kg/m^3, g {:g} m/s^2, {}; roll damping: {}\n", run.heading_deg,
      run.water_density, run.gravity, water_depth_text(run.water_depth), to_string(run.roll_damping_model));
  for (std::size_t a = 0; a < run.wave_amplitudes.size(); ++a) {
    put(out, "\nwave amplitude {:g} m (motions of G per unit wave amplitude; roll per wave slope k zeta)\n", run.wave_amplitudes[a]);
    put(out, "{:>8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10} {:>5}\n", "omega", "|sway|", "|heave|",
        "heave_deg", "roll/kz", "roll_deg", "phi_a_deg", "B44_wave", "B44_visc", "B44_total", "iter");
    for (const auto& r : run.results[a]) {
      const Eigen::Vector3cd x = motions2d::motion_of_point(r.rao, run.reference_point, run.body.centre_of_gravity);
      put(out, "{:8.4f} {:9.4f} {:9.4f} {:9.2f} {:9.4f} {:9.2f} {:9.3f} {:9.4g} {:10.4g} {:10.4g} {:5d}\n", r.omega,
          std::abs(x(0)), std::abs(x(1)), std::arg(x(1)) * 180.0 / pi, std::abs(x(2)) / r.wave_number,
          std::arg(x(2)) * 180.0 / pi, r.roll_amplitude * 180.0 / pi, r.roll_damping.wave, r.roll_damping.viscous(),
          r.roll_damping.total(), r.iterations);
    }
  }
  return out;
}

std::string simulate2d_report(const scenario::SectionSimulationResult& run) {
  std::string out;
  const auto& o = run.options;
  put(out, "seastrip simulate2d — Cummins equations, {} radiation, {} restoring{}\n",
      o.engine == timedomain::RadiationEngine::convolution ? "convolution" : "state-space",
      o.restoring == timedomain::RestoringModel::linear ? "linear" : "non-linear",
      o.nonlinear_froude_krylov ? ", non-linear Froude-Krylov" : "");
  put(out, "case        {}\n", run.case_source);
  put(out, "memory      K(t) cut-off {:.3g} s, {} BEM frequencies to {:.4g} rad/s, {}\n", run.memory_cutoff,
      run.memory_frequencies, run.memory_highest_frequency, water_depth_text(run.water_depth));
  put(out, "time        {} steps of {:.4g} s to {:.4g} s\n", run.series.steps, run.time_step, run.duration);
  for (const auto& e : run.memory_quality) {
    std::string fit;
    if (e.has_state_space) {
      fit = fmt::format("; state space order {}, fit error {:.2f} %{}", e.state_space_order, 100.0 * e.state_space_fit_error,
                        e.state_space_stable ? "" : " UNSTABLE");
    }
    put(out, "K{}{}         Kramers-Kronig: a rebuilt to {:.2f} %, b to {:.2f} %{}\n", e.k + 2, e.j + 2,
        100.0 * e.added_mass_error, 100.0 * e.damping_error, fit);
  }
  for (const auto& n : run.notes) put(out, "note        {}\n", n);
  put(out, "\n{} amplitudes{}:\n", run.irregular ? "significant (mean of the highest third of the peaks)" : "steady",
      run.irregular ? fmt::format(" after {:.3g} s", run.statistics_from)
                    : fmt::format(" over the last periods of {:.4g} s", run.period));
  put(out, "{:>8} {:>5} {:>12} {:>12} {:>12} {:>12} {:>12}\n", "quantity", "unit", "positive", "negative", "mean",
      run.irregular ? "std" : "1st harm.", run.irregular ? "" : "drift/s");
  for (const auto& r : run.summary) {
    put(out, "{:>8} {:>5} {:12.5g} {:12.5g} {:12.4g} {:12.5g} {:12.3g}\n", r.quantity, r.unit, r.positive, r.negative, r.mean,
        run.irregular ? r.standard_deviation : r.first_harmonic, run.irregular ? 0.0 : r.drift_velocity);
  }
  return out;
}

}  // namespace seastrip::io
