// `seastrip simulate` as a C++ program: the main example (examples/s175/simulate_irregular.toml)
// in code: the S-175 at Fn 0.2 in irregular head seas (JONSWAP Hs 4 m, Tp 10 s, 100 components),
// non-linear hydrostatics and Froude-Krylov forces over the exact wetted hull, loads at three cuts.
// Usage: simulate EXAMPLES_DIR OUTPUT_DIR
#include <seastrip/io/dataset.hpp>
#include <seastrip/io/ship_simulation_output.hpp>

#include <cstdio>

#include "s175_loading.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path examples = argc > 1 ? argv[1] : "examples", out = argc > 2 ? argv[2] : ".";
  try {
    using namespace seastrip;
    scenario::ShipScenario s = s175(examples);
    s.hull.deck_height = 15.4;  // the offsets stop at 11 m: extend them wall-sided to the depth
    auto& sea = s.sea_states.emplace_back();
    sea.name = "head_sea_Hs4";
    sea.spectrum = waves::SeaSpectrum::Kind::jonswap;
    sea.hs = 4.0;   // [m]
    sea.tp = 10.0;  // [s]
    sea.gamma = 3.3;
    auto& sim = s.simulation.emplace();
    sim.froude_number = 0.2;
    sim.force_model = timedomain::ShipForceModel::nonlinear_hydrostatics_fk;
    sim.wave = scenario::WaveKind::irregular;
    sim.sea_state = "head_sea_Hs4";
    sim.components = 100;
    sim.seed = 2026;
    sim.duration = 300.0;  // [s]; time step T_p,e / 100 and ramp 5 T_p,e by default
    s.loads = scenario::ShipLoads{{{"aft_quarter", -43.75}, {"midship", 0.0}, {"fore_quarter", 43.75}}, {}};

    const auto prepared = scenario::prepare_simulation(s, [](const scenario::ProgressReport& p) {
      if (p.done == p.total) std::fprintf(stderr, "%s: %g %s done\n", p.stage, p.total, p.unit);
    });
    const auto result = scenario::simulate(prepared);
    for (const auto& row : result.summary) {
      if (row.quantity == "midship_moment") {
        std::printf("midship bending moment: hogging %.4g, sagging %.4g N m (significant)\n",
                    row.statistics.positive_significant, row.statistics.negative_significant);
      }
    }
    io::write_ship_timeseries_csv(out / "ts_main.csv", result);
    io::write_ship_summary_csv(io::ship_summary_csv_path(out / "ts_main.csv"), result);
    io::write_ship_peaks_csv(io::ship_peaks_csv_path(out / "ts_main.csv"), result);
    io::write_netcdf(out / "ts_main.nc", io::ship_simulation_dataset(result));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
