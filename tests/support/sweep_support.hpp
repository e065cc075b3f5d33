#pragma once
// What the sweep tests share: an in-memory store of finished units, and Journee's (1992) Wigley III
// model (21 stations, fresh water, a point at the bow) as a ship scenario.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/geometry/hull.hpp"
#include "seastrip/scenario/sweep.hpp"

namespace seastrip::testing {

class MemorySweepStore : public scenario::SweepStore {
 public:
  [[nodiscard]] std::optional<std::vector<scenario::SweepCaseResult>> load(const scenario::SweepUnit& unit) const override {
    const auto it = units_.find(unit.name);
    if (it == units_.end()) return std::nullopt;
    return it->second;
  }
  void save(const scenario::SweepUnit& unit, const std::vector<scenario::SweepCaseResult>& results) override { units_[unit.name] = results; }

 private:
  std::map<std::string, std::vector<scenario::SweepCaseResult>> units_;
};

inline scenario::ShipScenario wigley3_with_bow_point(const std::string& source) {
  scenario::ShipScenario s;
  s.source = source;
  s.hull.offsets = geometry::Hull::wigley_model("III", 21).input();
  s.loading.draft = 0.1875;
  s.loading.kg = 0.12;
  s.loading.roll_gyradius = 0.105;
  s.loading.pitch_gyradius = 0.75;
  s.environment.water_density = 1000.0;
  s.points.push_back({"bow", strip::Vector3(1.5, 0.0, 0.0)});
  return s;
}

}  // namespace seastrip::testing
