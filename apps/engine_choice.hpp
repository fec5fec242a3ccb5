#pragma once
// `mvlsim run --engine scalar|parallel|auto` (issue 6, items 2-3): which engine runs the tacts.
// The scalar engine (engine/simulate) is the reference for every domain and every diagnostic; the
// pattern-parallel engine (engine/parallel) runs binary and 0/1/X/Z networks 64 x L patterns at
// a time. `auto` takes the parallel engine when it gives the same result with nothing lost:
//   1. every variable is supported (parallel_unsupported() is empty),
//   2. the network has no cyclic core (each tact is one sweep: no iteration, hence no
//      oscillation, no --limit and no per-tact iteration diagnostics, which only scalar gives),
//   3. --method is the default or an event-driven trace (event, levelized); another trace asked
//      for by name is a scalar request,
//   4. nothing asks for per-tact detail only the scalar engine records (`scalar_only` below:
//      e.g. a waveform dump),
// and the scalar engine otherwise. `--engine parallel` on a network it cannot take is an error
// (exit 1, E011) naming the first node or domain it cannot take.
#include <cstdint>
#include <optional>
#include <string>

#include "apps/output.hpp"
#include "engine/network.hpp"

namespace CLI {  // NOLINT(readability-identifier-naming): CLI11's namespace
class App;
}

namespace mvl {
class Stimulus;
}

namespace mvl::cli {

enum class EngineKind { scalar, parallel, automatic };

struct EngineRequest {
  EngineKind engine = EngineKind::scalar;
  std::size_t streams = 1;   // --streams: independent stimulus blocks (parallel engine)
  std::uint64_t passes = 1;  // --passes: repeat the run from reset (timing), first pass's results
};

// Adds --engine, --streams and --passes.
void add_engine_options(CLI::App& app, EngineRequest& request);

// CPU seconds of this process (CLOCK_PROCESS_CPUTIME_ID): both engines' sim_cpu_s is the
// difference around their tact loop, so that benchmarks time the vectors without the process
// start-up, as the peers' Verilator driver does.
double cpu_seconds();

// What else the run asked for.
struct RunSettings {
  bool checksum = false;
  bool zero_registers = false;
  bool default_method = true;  // --method not given (or its default)
  std::uint32_t sweep_limit = 1000;
  bool tacts_given = false;  // --tacts N: per stream with --streams
  std::string scalar_only;   // non-empty: an option only the scalar engine serves (named)
};

// "parallel" or "scalar": what `request` picks for this network (after the checks of the rules
// above); an error in diags (E011) and nullopt when the request cannot be served.
std::optional<EngineKind> choose_engine(const EngineRequest& request, const RunSettings& settings,
                                        const Network& net, Diagnostics& diags);

// Runs the tacts with the parallel engine when `request` picks it and prints what `mvlsim run`
// prints; nullopt when the scalar engine is to run (the caller goes on), else the exit code.
std::optional<int> run_with_chosen_engine(const EngineRequest& request, const RunSettings& settings,
                                          const Network& net, const Stimulus* stim,
                                          std::uint64_t tacts, Reporter& rep);

}  // namespace mvl::cli
