#include "seastrip/core/limits.hpp"

#include <fmt/format.h>

#include <cmath>

namespace seastrip::limits {

void check_run_size(IssueList& issues, const std::string& source, const std::string& prefix, double duration, double time_step,
                    double bytes_per_step) {
  if (!(duration > 0.0) || !(time_step > 0.0) || !std::isfinite(duration) || !std::isfinite(time_step)) return;  // checked elsewhere
  if (time_step > duration) {
    issues.add({source, 0, prefix + "time_step", fmt::format("{:g}", time_step), fmt::format("must not exceed the duration ({:g} s)", duration)});
    return;
  }
  const double steps = duration / time_step;
  if (steps > time_steps) {
    issues.add({source, 0, prefix + "time_step", fmt::format("{:g}", time_step),
                fmt::format("gives {:.3g} steps for the duration {:g} s; at most {:.0e} (a time step of at least {:.3g} s)", steps,
                            duration, time_steps, duration / time_steps)});
    return;
  }
  if (steps * bytes_per_step > record_bytes) {
    issues.add({source, 0, prefix + "duration", fmt::format("{:g}", duration),
                fmt::format("the run would store {:.3g} GB (at most {:.3g} GB): shorten the duration or lengthen the time step",
                            steps * bytes_per_step * 1e-9, record_bytes * 1e-9)});
  }
}

}  // namespace seastrip::limits
