#include "seastrip/motions2d/section_body.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>

#include "seastrip/core/error.hpp"

namespace seastrip::motions2d {

SectionBody SectionBody::freely_floating(const geometry::SectionProperties& properties, double water_density,
                                         double z_g, double roll_radius_of_gyration) {
  SectionBody body;
  body.mass = water_density * properties.area;
  body.centre_of_gravity = {properties.centroid_y, z_g};  // equilibrium: G above B
  body.roll_inertia_about_g = body.mass * roll_radius_of_gyration * roll_radius_of_gyration;
  return body;
}

Eigen::Matrix3d mass_matrix(const SectionBody& body, Point2 reference) {
  const double dy = body.centre_of_gravity.y - reference.y;
  const double dz = body.centre_of_gravity.z - reference.z;
  const double m = body.mass;
  Eigen::Matrix3d mass;
  // Displacement of G under (x2, x3, x4) of the reference point: (x2 - dz x4, x3 + dy x4).
  mass << m, 0.0, -m * dz,  //
      0.0, m, m * dy,       //
      -m * dz, m * dy, body.roll_inertia_about_g + m * (dy * dy + dz * dz);
  return mass;
}

Eigen::Matrix3d hydrostatic_restoring(const geometry::SectionProperties& properties, const SectionBody& body,
                                      double water_density, double gravity, Point2 reference) {
  const double rho_g = water_density * gravity;
  const double beam = properties.waterline_beam;
  const double waterline_centre = 0.5 * (properties.starboard_waterline_y + properties.port_waterline_y);
  const double offset = waterline_centre - reference.y;
  const double waterplane_inertia = beam * beam * beam / 12.0 + beam * offset * offset;
  Eigen::Matrix3d restoring = Eigen::Matrix3d::Zero();
  restoring(1, 1) = rho_g * beam;
  restoring(1, 2) = rho_g * beam * offset;
  restoring(2, 1) = rho_g * beam * offset;
  restoring(2, 2) = rho_g * (waterplane_inertia + properties.area * (properties.centroid_z - reference.z)) -
                    body.mass * gravity * (body.centre_of_gravity.z - reference.z);
  return restoring;
}

double metacentric_height(const geometry::SectionProperties& properties, double z_g) {
  const double beam = properties.waterline_beam;
  return properties.centroid_z + beam * beam * beam / (12.0 * properties.area) - z_g;
}

Response solve_response(const bem2d::FrequencyResult& hydrodynamics, std::size_t heading_index,
                        const Eigen::Matrix3d& mass, const Eigen::Matrix3d& restoring,
                        const Eigen::Matrix3d& additional_damping, const Eigen::Matrix3d& additional_restoring) {
  const double omega = hydrodynamics.omega;
  const std::complex<double> i_omega(0.0, omega);
  const Eigen::Matrix3cd system = (-omega * omega * (mass + hydrodynamics.added_mass)).cast<std::complex<double>>() +
                                  i_omega * (hydrodynamics.damping + additional_damping).cast<std::complex<double>>() +
                                  (restoring + additional_restoring).cast<std::complex<double>>();
  const Eigen::PartialPivLU<Eigen::Matrix3cd> lu(system);
  Response response;
  response.omega = omega;
  response.motion = lu.solve(hydrodynamics.excitation.at(heading_index).total);
  if (!response.motion.allFinite()) {
    throw NumericalError(fmt::format(
        "motions2d: singular equations of motion at omega = {:g} rad/s (undamped resonance or a mode without "
        "restoring at zero frequency); add damping or restoring",
        omega));
  }
  return response;
}

}  // namespace seastrip::motions2d
