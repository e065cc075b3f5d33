#pragma once
// A strip::HydrodynamicsStore in memory for tests: it keeps what it is given, counts its saves and
// the loads it could serve, and lets a test doctor what it keeps. Thread-safe, as the interface
// requires (a sweep's units call it from several threads).
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/strip/hydrodynamics_store.hpp"

namespace seastrip::testing {

class MemoryHydrodynamicsStore final : public strip::HydrodynamicsStore {
 public:
  std::optional<std::vector<strip::ConditionResult>> load(const std::string& key) override {
    const std::lock_guard lock(mutex);
    const auto it = kept.find(key);
    if (it == kept.end()) return std::nullopt;
    ++loads;
    return it->second;
  }
  void save(const std::string& key, const std::vector<strip::ConditionResult>& results) override {
    const std::lock_guard lock(mutex);
    ++saves;
    kept[key] = results;
  }
  std::mutex mutex;
  std::map<std::string, std::vector<strip::ConditionResult>> kept;
  int loads = 0, saves = 0;  ///< loads served from `kept`, saves received
};

}  // namespace seastrip::testing
