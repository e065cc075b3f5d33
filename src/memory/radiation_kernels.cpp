#include "seastrip/memory/radiation_kernels.hpp"

#include <cmath>

#include "kernel_transforms.hpp"

namespace seastrip::memory {

strip::Matrix6c RadiationKernels::response(double omega) const {
  using complex = std::complex<double>;
  const complex i_omega(0.0, omega);
  strip::Matrix6c h = (omega * omega * infinite.added_mass - infinite.stiffness).cast<complex>() -
                      i_omega * infinite.damping.cast<complex>();
  std::vector<double> series(samples());
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 6; ++j) {
      for (int which = 0; which < (has_displacement_kernel() ? 2 : 1); ++which) {
        const auto& kernel = which == 0 ? velocity : displacement;
        double scale = 0.0;
        for (std::size_t n = 0; n < kernel.size(); ++n) {
          series[n] = kernel[n](k, j);
          scale = std::max(scale, std::abs(series[n]));
        }
        if (scale == 0.0) continue;
        const auto [c, s] = detail::fourier_of_samples(series, time_step, omega);
        const complex transform(c, -s);  // int K e^{-i omega t} dt
        h(k, j) -= (which == 0 ? i_omega : complex(1.0, 0.0)) * transform;
      }
    }
  }
  return h;
}

strip::Matrix6 RadiationKernels::model_added_mass(double omega) const { return response(omega).real() / (omega * omega); }

strip::Matrix6 RadiationKernels::model_damping(double omega) const { return -response(omega).imag() / omega; }

}  // namespace seastrip::memory
