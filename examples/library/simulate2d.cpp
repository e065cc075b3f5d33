// `seastrip simulate2d` as a C++ program: examples/triangle-cylinder/simulate.toml in code, the
// non-linear time domain of the triangular cylinder in 3 cm waves through the scenario API.
// Usage: simulate2d OUTPUT_DIR
#include <seastrip/io/dataset.hpp>
#include <seastrip/io/simulate2d_output.hpp>
#include <seastrip/scenario/section.hpp>

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path out = argc > 1 ? argv[1] : ".";
  try {
    using namespace seastrip;
    scenario::SectionScenario s;
    s.section.points = {{0.1465, 0.0}, {0.0, -0.1465}};
    s.section.symmetric_half = true;
    s.section.source = "triangle";
    s.body = scenario::SectionBody{};
    s.body->length = 1.5;
    s.body->z_g = -0.040;
    s.body->roll_inertia = 0.79;
    s.waves.type = scenario::WaveKind::regular;
    s.waves.amplitudes = {0.03};  // [m]
    s.waves.omega = 6.3;          // [rad/s], above the roll resonance
    s.roll_damping.model = scenario::SectionRollDampingModel::ikeda;  // amplitude-dependent Ikeda damping
    s.sway_stiffness = 60.0;      // [N] over the model length: soft mooring lines
    s.environment.water_density = 1000.0;
    auto& sim = s.simulation.emplace();
    sim.restoring = timedomain::RestoringModel::nonlinear;
    sim.nonlinear_froude_krylov = true;
    sim.free_surface = timedomain::FreeSurfaceModel::full;
    sim.duration = 40.0;  // [s]; time step and ramp automatic
    const auto result = scenario::simulate(s);

    for (const auto& row : result.summary) {
      std::printf("%-6s +%.4g / -%.4g %s\n", row.quantity.c_str(), row.positive, row.negative, row.unit.c_str());
    }
    io::write_timeseries_csv(out / "triangle_ts.csv", result.series);
    io::write_summary_csv(out / "triangle_ts_summary.csv", result.summary);
    io::write_netcdf(out / "triangle_ts.nc", io::section_simulation_dataset(result));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
