#pragma once
/// \file
/// The waves far from a section in beam seas and the mean (second-order) drift force they carry.
///
/// A wave of unit amplitude meets the section in beam seas (heading 90 deg: travelling towards
/// +y, port; 270 deg: towards -y). Far away on the up-wave side the reflected wave R travels back,
/// on the down-wave side the transmitted wave T (incident included) travels on. The balance of
/// the waves' momentum flux, (rho g / 4) (2 c_g / c) a^2 each ((rho g / 4) a^2 in deep water;
/// Longuet-Higgins & Stewart 1964), gives the mean force along the direction of travel (Maruo 1960),
///
///   F = (rho g / 4) (2 c_g / c) (1 + |R|^2 - |T|^2)   per unit length and squared incident amplitude,
///
/// 2 c_g / c = 1 + 2kh / sinh(2kh) in depth h, 1 in deep water. That is (rho g / 2) |R|^2 (2 c_g / c)
/// when no energy is lost (|R|^2 + |T|^2 = 1; a fixed section or a
/// floating one without viscous damping): at most rho g / 2, the full reflection of a wall. The
/// near-field counterpart, the direct pressure integration of the fixed section, is
/// `WaveExcitation::mean_drift_fixed`.

#include <complex>
#include <cstddef>

#include "seastrip/bem2d/section_solver.hpp"

namespace seastrip::bem2d {

/// Far-field wave amplitudes per unit incident amplitude (e^{+i omega t}).
struct BeamSeaWaves {
  std::complex<double> reflected = 0.0;    ///< going back up-wave
  std::complex<double> transmitted = 1.0;  ///< beyond the section, incident wave included
  double direction = 1.0;                  ///< +1: the incident wave travels towards +y (90 deg), -1 towards -y (270 deg)
  double group_to_phase_velocity = 0.5;    ///< c_g / c of the waves (1/2 in deep water)
};

/// True for 90 and 270 deg (modulo 360, within 1e-9 deg): the headings with a section drift force.
[[nodiscard]] bool is_beam_sea_heading(double heading_deg);

/// R and T of the fixed section for heading `heading` of `result`, which must be 90 or 270 deg
/// (beam seas, within 1e-9 deg); InputError otherwise.
[[nodiscard]] BeamSeaWaves fixed_section_waves(const FrequencyResult& result, std::size_t heading);

/// R and T of the section moving with `motions` (sway, heave, roll per unit wave amplitude about
/// the solver's reference point, e^{+i omega t}, as motions2d gives them): the scattered waves
/// plus the radiated ones, sum_j xi_j A_j.
[[nodiscard]] BeamSeaWaves floating_section_waves(const FrequencyResult& result, std::size_t heading, const ComplexVector3& motions);

/// Maruo's far-field mean drift force (rho g / 4)(2 c_g / c)(1 + |R|^2 - |T|^2) per unit length and squared
/// incident amplitude [N/m per m^2], along the incident wave's direction of travel (so the sway
/// force is `direction` times it).
[[nodiscard]] double far_field_drift_force(const BeamSeaWaves& waves, double rho, double g);

}  // namespace seastrip::bem2d
