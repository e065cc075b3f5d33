#pragma once
/// \file
/// The time integrators of the time-domain core (timedomain/rigid_body.hpp), shared by the
/// section and the ship simulators.

#include <array>

#include "seastrip/core/enum_names.hpp"

namespace seastrip::timedomain {

/// Time integration of the equations of motion (and of the force models' internal states):
/// - `rk4`: the classical fourth-order Runge-Kutta method (four force evaluations per step, at
///   t_n, t_n + h/2 twice and t_n + h).
/// - `abm4`: the fourth-order Adams-Bashforth-Moulton predictor-corrector in PECE form (two
///   evaluations per step, both at t_n + h; started by three RK4 steps; one of the methods
///   OpenFAST's ElastoDyn offers). At h = T/100 its phase and amplitude errors are below 1e-6 per
///   period. It is stable for eigenvalues lambda of the linearised system with |lambda| h < 0.9
///   off the imaginary axis and grows by 1e-8 per step at lambda h = 0.063 i (undamped
///   oscillation, 100 steps per period), which any hydrodynamic damping outweighs; the core
///   checks |lambda| h <= 0.8 for the mechanical system and the models' internal states and
///   refuses larger steps.
/// - `adaptive`: Boost.Odeint's Dormand-Prince 5(4) with step-size control (relative tolerance
///   of the options, absolute 1e-9), recorded at the multiples of the time step. It evaluates
///   at times off the step grid, so models that integrate a stored history on that grid
///   (convolutions) refuse it; use the state-space radiation engine.
enum class Integrator { rk4, abm4, adaptive };

}  // namespace seastrip::timedomain

// Names as case files and outputs spell them (core/enum_names.hpp).
template <>
struct seastrip::EnumNames<seastrip::timedomain::Integrator> {
  using E = timedomain::Integrator;
  static constexpr std::array<EnumName<E>, 3> table{{{E::rk4, "rk4"}, {E::abm4, "abm4"}, {E::adaptive, "adaptive"}}};
};
