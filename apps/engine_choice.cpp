// `mvlsim run --engine`: the choice between the scalar and the pattern-parallel engine (rules in
// engine_choice.hpp) and the parallel tact loop's output, identical to the scalar loop's in
// apps/run.cpp: "t outputs" lines, or the peers' checksum (../shared/peers/README.md), or the
// same as JSON, with the CPU time of the loop over every --passes (sim_cpu_s).
#include "apps/engine_choice.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <ctime>
#include <map>
#include <ostream>

#include "engine/parallel/parallel_engine.hpp"
#include "engine/parallel/parallel_program.hpp"
#include "engine/simulate/output_checksum.hpp"
#include "engine/simulate/stimulus.hpp"

namespace mvl::cli {
namespace {

// run.cpp's output_string over output codes: one character per output when every value name is
// one character, else the names separated by spaces.
std::string output_string(const Network& net, std::span<const Value> codes) {
  const auto outs = net.outputs();
  bool single = true;
  for (std::size_t j = 0; j < outs.size(); ++j)
    single = single && net.format(outs[j], codes[j]).size() == 1;
  std::string s;
  for (std::size_t j = 0; j < outs.size(); ++j) {
    if (!single && !s.empty()) s += ' ';
    s += net.format(outs[j], codes[j]);
  }
  return s;
}

}  // namespace

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void add_engine_options(CLI::App& app, EngineRequest& request) {
  app.add_option("--engine", request.engine,
                 "scalar (every domain and diagnostic), parallel (binary and 0/1/X/Z networks, "
                 "64 patterns per word) or auto (parallel where the result is the same)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, EngineKind>{{"scalar", EngineKind::scalar},
                                            {"parallel", EngineKind::parallel},
                                            {"auto", EngineKind::automatic}},
          CLI::ignore_case))
      ->type_name("scalar|parallel|auto");
  app.add_option("--streams", request.streams,
                 "Parallel engine: split the stimulus into S consecutive blocks, each an "
                 "independent run from reset (one checksum each)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 20))
      ->type_name("S");
  app.add_option("--passes", request.passes,
                 "Repeat the run K times from reset (for timing; results of the first pass, "
                 "sim_cpu_s of all in --json)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 32))
      ->type_name("K");
}

std::optional<EngineKind> choose_engine(const EngineRequest& request, const RunSettings& settings,
                                        const Network& net, Diagnostics& diags) {
  const bool parallel_only = request.streams > 1;
  if (request.engine == EngineKind::scalar) {
    if (parallel_only) {
      diags.error(codes::kUnsupported, {},
                  "--streams needs the parallel engine (--engine parallel or auto)");
      return std::nullopt;
    }
    return EngineKind::scalar;
  }
  const std::optional<std::string> why = parallel_unsupported(net);
  if (request.engine == EngineKind::parallel) {
    std::string reason;
    if (why)
      reason = *why;
    else if (!settings.scalar_only.empty())
      reason = settings.scalar_only + " needs the scalar engine";
    if (!reason.empty()) {
      diags.error(codes::kUnsupported, {}, "the parallel engine cannot run this: " + reason,
                  {"--engine scalar (or auto) runs every domain, block and option"});
      return std::nullopt;
    }
    return EngineKind::parallel;
  }
  // auto
  bool cyclic = false;
  if (!why) {
    Diagnostics scratch;
    auto program = compile_parallel(net, scratch);
    cyclic = !program || program->cyclic;
  }
  const bool parallel = !why && !cyclic && settings.default_method && settings.scalar_only.empty();
  if (!parallel && parallel_only) {
    diags.error(codes::kUnsupported, {},
                "--streams needs the parallel engine, and auto chose scalar: " +
                    (why                             ? *why
                     : cyclic                        ? std::string("the network has a cyclic core")
                     : !settings.scalar_only.empty() ? settings.scalar_only + " was given"
                                                     : std::string("--method was given")));
    return std::nullopt;
  }
  return parallel ? EngineKind::parallel : EngineKind::scalar;
}

std::optional<int> run_with_chosen_engine(const EngineRequest& request, const RunSettings& settings,
                                          const Network& net, const Stimulus* stim,
                                          std::uint64_t tacts, Reporter& rep) {
  const auto kind = choose_engine(request, settings, net, rep.diags());
  if (!kind) return rep.fail();
  if (*kind == EngineKind::scalar) return std::nullopt;
  auto program = compile_parallel(net, rep.diags());
  if (!program) return rep.fail();
  const std::size_t streams = request.streams;
  // Without --tacts, the stimulus lines are shared out among the streams.
  const std::uint64_t per_stream = settings.tacts_given || streams == 1 ? tacts : tacts / streams;
  ParallelEngine engine(net, std::move(*program));
  ParallelOptions options;
  options.streams = streams;
  options.zero_registers = settings.zero_registers;
  options.sweep_limit = settings.sweep_limit;
  if (!engine.load(stim, per_stream, options, rep.diags())) return rep.fail();

  // The sink: text or JSON outputs, or the checksum when some value name is longer than 1.
  const bool need_sink = !settings.checksum || !engine.checksum_available();
  std::vector<OutputChecksum> sums(settings.checksum && need_sink ? streams : 0);
  std::vector<Json> outputs(settings.checksum ? 0 : streams, Json::array());
  std::vector<std::string> lines(settings.checksum || rep.json() ? 0 : streams);
  const ParallelOutputSink sink = [&](std::size_t s, std::uint64_t t, std::span<const Value> c) {
    const std::string po = output_string(net, c);
    if (settings.checksum)
      sums[s].add(po);
    else if (rep.json())
      outputs[s].push_back(po);
    else if (streams == 1)
      rep.out() << t << " " << po << "\n";
    else
      lines[s] += fmt::format("{} {} {}\n", s, t, po);
  };
  const double start = cpu_seconds();
  for (std::uint64_t pass = 0; pass < request.passes; ++pass) {
    // The sink sees the first pass only: later passes just repeat it, for timing.
    if (!engine.run(pass == 0 && need_sink ? &sink : nullptr, rep.diags())) return rep.fail();
  }
  const double cpu = cpu_seconds() - start;

  std::vector<std::string> hex(settings.checksum ? streams : 0);
  for (std::size_t s = 0; s < hex.size(); ++s)
    hex[s] = need_sink ? sums[s].hex() : fmt::format("{:016x}", engine.checksums()[s]);
  if (rep.json()) {
    Json j;
    j["status"] = "ok";
    j["engine"] = "parallel";
    j["tacts"] = per_stream;
    if (streams > 1) j["streams"] = streams;
    if (settings.checksum && streams == 1)
      j["checksum"] = hex[0];
    else if (settings.checksum)
      j["checksums"] = hex;
    else if (streams == 1)
      j["outputs"] = std::move(outputs[0]);
    else
      j["outputs"] = std::move(outputs);
    j["oscillations"] = 0;
    j["mode"] = engine.consecutive() ? "consecutive" : "streams";
    j["patterns_per_sweep"] = 64 * engine.words_per_sweep();
    j["sweeps"] = engine.sweeps();
    j["passes"] = request.passes;
    j["sim_cpu_s"] = cpu;
    rep.print(j);
  } else if (settings.checksum) {
    for (const auto& h : hex) rep.out() << h << "\n";
  } else {
    for (const auto& l : lines) rep.out() << l;
  }
  return kExitOk;
}

}  // namespace mvl::cli
