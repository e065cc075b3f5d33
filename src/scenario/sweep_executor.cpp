// Running a sweep's units: on a thread pool, or over MPI ranks (every rank asks rank 0 for its
// next unit, so the ranks balance themselves), with the finished units kept
// in the store; the units' text form for the store and the transfers between ranks.
#include <fmt/format.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <list>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "seastrip/scenario/sweep.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef SEASTRIP_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only: no deprecated C++ bindings
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace seastrip::scenario {
namespace {

std::string join_doubles(const std::vector<double>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) out += ';';
    out += fmt::format("{}", v[i]);
  }
  return out;
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.emplace_back();
  return fields;
}

struct LineReader {
  const std::string& source;
  int line = 0;
  [[noreturn]] void fail(const std::string& rule) const { throw InputError({{source, line, "sweep unit", "", rule}}); }
  double number(const std::string& text) const {
    double v = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (error != std::errc() || end != text.data() + text.size()) fail(fmt::format("'{}' is not a number", text));
    return v;
  }
  std::uint64_t index(const std::string& text) const {
    std::uint64_t v = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (error != std::errc() || end != text.data() + text.size()) fail(fmt::format("'{}' is not an index", text));
    return v;
  }
  std::vector<double> numbers(const std::string& text) const {
    std::vector<double> v;
    if (text.empty()) return v;
    for (const auto& f : split(text, ';')) v.push_back(number(f));
    return v;
  }
};

}  // namespace

std::string serialize_sweep_results(const std::vector<SweepCaseResult>& results) {
  std::string out;
  for (const auto& c : results) {
    const auto& k = c.key;
    out += fmt::format("case,{},{},{},{},{},{},{},{},{},{},{},{}\n", k.speed, k.heading, k.hs, k.period, k.seed, c.hs, c.period, c.peak_period,
                       c.heading_deg, c.speed, c.probability, c.seed);
    if (c.mean_loads) {
      const auto& m = *c.mean_loads;
      out += fmt::format("mean_loads,{},{},{}\n", m.added_resistance, m.drift_force_y_reflection, m.drift_moment_z_reflection);
    }
    for (const auto& r : c.responses) {
      out += fmt::format("response,{},{},{},{},{},{},{},{},{},{},{}\n", r.quantity, r.unit, r.sigma, r.upcrossing_rate, r.mean, r.positive_scale,
                         r.positive_shape, r.negative_scale, r.negative_shape, r.maximum, r.minimum);
      if (!r.positive_peaks.empty() || !r.negative_peaks.empty()) {
        out += fmt::format("peaks,{},{}\n", join_doubles(r.positive_peaks), join_doubles(r.negative_peaks));
      }
    }
  }
  return out;
}

std::vector<SweepCaseResult> parse_sweep_results(const std::string& text, const std::string& source) {
  std::vector<SweepCaseResult> results;
  LineReader in{source};
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    ++in.line;
    if (line.empty() || line[0] == '#') continue;
    const auto f = split(line, ',');
    if (f[0] == "case" && f.size() == 13) {
      SweepCaseResult c;
      c.key = {in.index(f[1]), in.index(f[2]), in.index(f[3]), in.index(f[4]), in.index(f[5])};
      c.hs = in.number(f[6]), c.period = in.number(f[7]), c.peak_period = in.number(f[8]);
      c.heading_deg = in.number(f[9]), c.speed = in.number(f[10]), c.probability = in.number(f[11]);
      c.seed = in.index(f[12]);
      results.push_back(std::move(c));
    } else if (f[0] == "response" && f.size() == 12 && !results.empty()) {
      SweepResponse r;
      r.quantity = f[1], r.unit = f[2];
      r.sigma = in.number(f[3]), r.upcrossing_rate = in.number(f[4]), r.mean = in.number(f[5]);
      r.positive_scale = in.number(f[6]), r.positive_shape = in.number(f[7]);
      r.negative_scale = in.number(f[8]), r.negative_shape = in.number(f[9]);
      r.maximum = in.number(f[10]), r.minimum = in.number(f[11]);
      results.back().responses.push_back(std::move(r));
    } else if (f[0] == "mean_loads" && f.size() == 4 && !results.empty()) {
      results.back().mean_loads = SweepMeanLoads{in.number(f[1]), in.number(f[2]), in.number(f[3])};
    } else if (f[0] == "peaks" && f.size() == 3 && !results.empty() && !results.back().responses.empty()) {
      results.back().responses.back().positive_peaks = in.numbers(f[1]);
      results.back().responses.back().negative_peaks = in.numbers(f[2]);
    } else {
      in.fail("expected a case, mean_loads, response or peaks line of a seastrip sweep unit");
    }
  }
  if (results.empty()) in.fail("no case in the unit");
  return results;
}

bool sweep_has_mpi() {
#ifdef SEASTRIP_HAVE_MPI
  return true;
#else
  return false;
#endif
}

namespace {

#ifdef SEASTRIP_HAVE_MPI
void ensure_mpi() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  std::atexit([] {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
  });
}
#endif

// Runs the pending units on `threads` threads; `next` hands out unit numbers (or -1 when none
// is left); finished units are saved, reported and collected.
struct UnitRunner {
  const ShipScenario& scenario;
  const SweepSpec& spec;
  const SweepPlan& plan;
  SweepStore& store;
  std::vector<std::vector<SweepCaseResult>> results;  // per unit
  std::unique_ptr<SweepShared> shared{};
  std::mutex mutex{};
  std::condition_variable finished{};
  std::size_t done = 0;
  std::exception_ptr error{};

  void worker(const std::function<long()>& next, bool single_threaded_inside) {
#ifdef _OPENMP
    if (single_threaded_inside) omp_set_num_threads(1);  // the pool is the parallelism
#else
    (void)single_threaded_inside;
#endif
    for (long u = next(); u >= 0; u = next()) {
      try {
        auto unit_results = run_sweep_unit(scenario, spec, plan, plan.units[static_cast<std::size_t>(u)], shared.get());
        std::lock_guard lock(mutex);
        store.save(plan.units[static_cast<std::size_t>(u)], unit_results);
        results[static_cast<std::size_t>(u)] = std::move(unit_results);
        ++done;
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        ++done;
      }
      finished.notify_one();
      if (error) return;
    }
  }

  // Starts the threads and reports progress from this thread until `expected` units are done.
  void run(int threads, const std::function<long()>& next, std::size_t expected, const Progress& progress, std::size_t offset,
           std::size_t total) {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back([&, threads] { worker(next, threads > 1); });
    {
      std::unique_lock lock(mutex);
      while (done < expected && !error) {
        finished.wait_for(lock, std::chrono::milliseconds(200));
        if (progress) progress({"running", static_cast<double>(offset + done), static_cast<double>(total), "units"});
      }
    }
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
  }
};

}  // namespace

namespace {
#ifdef SEASTRIP_HAVE_MPI
constexpr int request_tag = 1, work_tag = 2;

[[noreturn]] void abort_ranks(int rank, const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error on MPI rank {}: {}\n", rank, e.what());
  } catch (...) {
    fmt::print(stderr, "error on MPI rank {}\n", rank);
  }
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();
}

// Hands out the pending units to ranks, each preferring the speeds it has the hydrodynamics of
// (frequency domain: a rank computes a speed's shared pass once, SweepShared), then a speed no
// rank has begun, then any. Called by rank 0's two threads.
class UnitDispatcher {
 public:
  UnitDispatcher(const SweepPlan& plan, const std::vector<long>& pending, int ranks)
      : plan_(plan), pending_(pending.begin(), pending.end()), speeds_(static_cast<std::size_t>(ranks)) {}
  long next(int rank) {
    std::lock_guard lock(mutex_);
    auto& mine = speeds_[static_cast<std::size_t>(rank)];
    const auto speed = [&](long u) { return plan_.units[static_cast<std::size_t>(u)].cases.front().speed; };
    const auto take = [&](const auto& wanted) {
      for (auto it = pending_.begin(); it != pending_.end(); ++it) {
        if (!wanted(*it)) continue;
        const long u = *it;
        pending_.erase(it);
        mine.insert(speed(u)), begun_.insert(speed(u));
        return u;
      }
      return -1L;
    };
    long u = take([&](long v) { return mine.count(speed(v)) > 0; });
    if (u < 0) u = take([&](long v) { return begun_.count(speed(v)) == 0; });
    if (u < 0) u = take([](long) { return true; });
    if (u >= 0) ++handed_;
    return u;
  }
  [[nodiscard]] std::size_t handed() {
    std::lock_guard lock(mutex_);
    return handed_;
  }

 private:
  const SweepPlan& plan_;
  std::list<long> pending_;
  std::vector<std::set<std::size_t>> speeds_;
  std::set<std::size_t> begun_;
  std::size_t handed_ = 0;
  std::mutex mutex_;
};

// Rank 0 dispatches: its main thread answers the other ranks' requests for work with the next
// pending unit for them (or -1 when none is left) while a second thread of its own computes units
// from the same dispatcher; the other ranks ask, compute and save until told -1. Only main threads call
// MPI (MPI_THREAD_FUNNELED). Then every rank's results go to every rank in their exact text form.
void run_on_ranks(UnitRunner& runner, const std::vector<long>& pending, int rank, int ranks, const Progress& progress) {
#ifdef _OPENMP
  if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(1);  // the ranks are the parallelism
#endif
  const auto compute = [&](long u) {
    auto unit_results = run_sweep_unit(runner.scenario, runner.spec, runner.plan, runner.plan.units[static_cast<std::size_t>(u)], runner.shared.get());
    std::lock_guard lock(runner.mutex);
    runner.store.save(runner.plan.units[static_cast<std::size_t>(u)], unit_results);
    runner.results[static_cast<std::size_t>(u)] = std::move(unit_results);
    ++runner.done;
  };
  if (rank == 0) {
    UnitDispatcher dispatcher(runner.plan, pending, ranks);
    std::atomic<bool> failed{false};
    std::thread local([&] {
#ifdef _OPENMP
      if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(1);
#endif
      try {
        for (long u = dispatcher.next(0); u >= 0; u = dispatcher.next(0)) compute(u);
      } catch (...) {
        std::lock_guard lock(runner.mutex);
        runner.error = std::current_exception();
        failed = true;
      }
    });
    int finished_ranks = 0;
    while (finished_ranks < ranks - 1) {
      int ignored = 0, arrived = 0;
      MPI_Status status;
      // Polled with a pause: a blocking receive spins (Open MPI) and would take the core the
      // local thread computes on.
      while (MPI_Iprobe(MPI_ANY_SOURCE, request_tag, MPI_COMM_WORLD, &arrived, &status), !arrived) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      MPI_Recv(&ignored, 1, MPI_INT, status.MPI_SOURCE, request_tag, MPI_COMM_WORLD, &status);
      if (failed) {
        local.join();
        abort_ranks(0, runner.error);
      }
      const long u = dispatcher.next(status.MPI_SOURCE);
      MPI_Send(&u, 1, MPI_LONG, status.MPI_SOURCE, work_tag, MPI_COMM_WORLD);
      if (u < 0) ++finished_ranks;
      // Units handed out so far (the local thread's included): an estimate of the progress.
      if (progress) progress({"running", static_cast<double>(dispatcher.handed()), static_cast<double>(pending.size()), "units"});
    }
    local.join();
    if (runner.error) abort_ranks(0, runner.error);
  } else {
    for (;;) {
      const int request = 0;
      long u = -1;
      MPI_Send(&request, 1, MPI_INT, 0, request_tag, MPI_COMM_WORLD);
      MPI_Recv(&u, 1, MPI_LONG, 0, work_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (u < 0) break;
      try {
        compute(u);
      } catch (...) {
        abort_ranks(rank, std::current_exception());
      }
    }
  }
  std::string mine;
  for (const auto& unit : runner.results) {
    if (!unit.empty()) mine += serialize_sweep_results(unit);
  }
  int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks), 0);
  MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (std::size_t r = 1; r < lengths.size(); ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
  std::string all(static_cast<std::size_t>(offsets.back() + lengths.back()), '\0');
  MPI_Allgatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
  runner.results.assign(1, all.empty() ? std::vector<SweepCaseResult>{} : parse_sweep_results(all, "MPI transfer"));
  if (progress && rank == 0) progress({"running", static_cast<double>(pending.size()), static_cast<double>(pending.size()), "units"});
}
#endif
}  // namespace

void sweep_initialise_mpi() {
#ifdef SEASTRIP_HAVE_MPI
  ensure_mpi();
#endif
}

std::pair<int, int> sweep_mpi_rank() {
#ifdef SEASTRIP_HAVE_MPI
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) return {0, 1};
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return {rank, size};
#else
  return {0, 1};
#endif
}

SweepResult run_sweep(const ShipScenario& scenario, const SweepSpec& spec, SweepStore& store, const SweepExecution& execution,
                      const Progress& progress) {
  SweepResult result;
  result.case_source = scenario.source;
  result.mode = spec.mode;
  result.plan = plan_sweep(scenario, spec);
  const auto& plan = result.plan;
  UnitRunner runner{scenario, spec, plan, store, std::vector<std::vector<SweepCaseResult>>(plan.units.size())};
  if (execution.mpi && !sweep_has_mpi()) throw InputError({{"sweep execution", 0, "mpi", "", "this seastrip was built without MPI"}});
  int rank = 0;
  [[maybe_unused]] int ranks = 1;
#ifdef SEASTRIP_HAVE_MPI
  if (execution.mpi) {
    ensure_mpi();
    std::tie(rank, ranks) = sweep_mpi_rank();
  }
#endif
  // Rank 0 decides which units are still to run (and hands them out under MPI).
  std::vector<long> pending;
  if (rank == 0) {
    for (std::size_t u = 0; u < plan.units.size(); ++u) {
      if (auto stored = store.load(plan.units[u])) {
        runner.results[u] = std::move(*stored);
        ++result.units_reused;
      } else {
        pending.push_back(static_cast<long>(u));
      }
    }
  }
  const int threads = execution.threads > 0 ? execution.threads
                                            : (execution.mpi ? 1 : std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  // What the units share takes the pool's threads while the units waiting for it idle (under
  // MPI each rank computes its own with the rank's threads).
  runner.shared = std::make_unique<SweepShared>(execution.mpi ? 0 : threads, execution.hydrodynamics_store, execution.radiation_store);
  if (!execution.mpi) {
    std::atomic<std::size_t> counter{0};
    const auto next = [&]() -> long { const auto i = counter++; return i < pending.size() ? pending[i] : -1; };
    runner.run(std::min<int>(threads, static_cast<int>(std::max<std::size_t>(pending.size(), 1))), next, pending.size(), progress, 0,
               pending.size());
  }
#ifdef SEASTRIP_HAVE_MPI
  else {
    run_on_ranks(runner, pending, rank, ranks, progress);
  }
#endif
  result.units_computed = pending.size();
  for (auto& unit : runner.results) {
    for (auto& c : unit) result.cases.push_back(std::move(c));
  }
  assemble_sweep(spec, result);
  return result;
}

}  // namespace seastrip::scenario
