// Scale benchmark (issue 6, item 4), one netlist per run: how long loading a .bench file takes
// (load_netlist: map or read it, parse it and build the Network; wall clock and CPU time of the
// process, which a shared machine does not inflate), the memory per gate
// (resident set, nets counted in: every net is a variable), and the vectors per second of the
// scalar engine (levelized trace, mvlsim run's default) and of the parallel engine on random
// vectors. The resident set is taken three times, each minus the one before loading:
//   bytes_per_gate          after loading, the file unmapped: what a process that loaded the
//                           netlist holds, whatever glibc kept of the builder's freed temporaries;
//   scalar_bytes_per_gate   bytes_per_gate plus what the resident set grew by when the scalar
//                           Simulator was built and run (structure, trace, state): the network
//                           and the scalar engine together;
//   network_bytes_per_gate  after loading and malloc_trim, which hands freed heap pages back to
//                           the system: what the Network itself holds.
// scalar_engine_heap_bytes_per_gate is what the scalar engine alone allocates over the network
// (glibc's heap in use, mallinfo2, with the Simulator alive minus before it), which freed pages
// kept resident do not blur. The random stimulus is made before either engine and counted in none.
// Prints one JSON object; bench/bench_scale.py runs it over generated netlists.
//   usage: scale_load FILE.bench [--vectors N] [--scalar-vectors N]
#include <fmt/format.h>

#include <malloc.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "engine/iterate/trace.hpp"
#include "engine/parallel/parallel_engine.hpp"
#include "engine/parallel/parallel_program.hpp"
#include "engine/simulate/simulator.hpp"
#include "engine/simulate/stimulus.hpp"
#include "netlists/netlist_reader.hpp"

namespace {

// VmRSS or VmHWM of this process, in kB.
long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::strlen(key) + 1));
  return -1;
}

// Bytes glibc's allocator has handed out and not had back.
std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: scale_load FILE.bench [--vectors N] [--scalar-vectors N]\n");
    return 2;
  }
  std::string path = argv[1];
  std::size_t vectors = 1024, scalar_vectors = 16;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--vectors") vectors = std::stoul(argv[i + 1]);
    if (std::string(argv[i]) == "--scalar-vectors") scalar_vectors = std::stoul(argv[i + 1]);
  }
  const long rss0 = status_kb("VmRSS:");
  mvl::Diagnostics diags;
  double t0 = now();
  const double c0 = cpu_now();
  const std::optional<mvl::Network> net = mvl::load_netlist(path, diags, "bench");
  const double t_load = now() - t0, t_load_cpu = cpu_now() - c0;
  if (!net) {
    std::fprintf(stderr, "%s", diags.to_string().c_str());
    return 1;
  }
  const long rss_loaded = status_kb("VmRSS:"), peak_loaded = status_kb("VmHWM:");
  malloc_trim(0);
  const long rss_trimmed = status_kb("VmRSS:");
  const std::size_t gates = net->nodes().size(), flops = net->registers().size();

  // Random 0/1 vectors.
  std::mt19937_64 rng(1);
  mvl::Stimulus stim(net->inputs().size());
  const std::size_t total = std::max(vectors, scalar_vectors);
  std::vector<mvl::Value> row(stim.width());
  for (std::size_t t = 0; t < total; ++t) {
    for (auto& v : row) v = rng() & 1;
    stim.append(row);
  }
  // The engine's memory is counted from here: the stimulus is not the engine's.
  const long rss_stim = status_kb("VmRSS:");
  const std::size_t heap_stim = heap_in_use();

  // Scalar engine, levelized trace (its structure computed as mvlsim run does).
  double scalar_vps = 0, scalar_setup_s = 0;
  long rss_scalar = 0;
  std::size_t heap_scalar = 0;
  {
    t0 = now();
    auto trace = mvl::Trace::parse("levelized", *net, nullptr, diags);
    if (!trace) {
      std::fprintf(stderr, "%s", diags.to_string().c_str());
      return 1;
    }
    mvl::IterationOptions options;
    options.defer_internal = true;  // as mvlsim run has it
    mvl::Simulator sim(*net, std::move(*trace), options);
    scalar_setup_s = now() - t0;
    t0 = now();
    for (std::size_t t = 0; t < scalar_vectors; ++t) {
      sim.settle(stim.tact(t));
      sim.clock();
    }
    scalar_vps = static_cast<double>(scalar_vectors) / (now() - t0);
    rss_scalar = status_kb("VmRSS:");
    heap_scalar = heap_in_use();
  }
  auto per_gate = [&](long kb) {
    return 1024.0 * static_cast<double>(kb - rss0) / static_cast<double>(gates);
  };
  // Parallel engine.
  double parallel_vps = 0;
  std::size_t program_bytes = 0;
  {
    auto program = mvl::compile_parallel(*net, diags);
    if (program) {
      program_bytes = program->comb.size() * sizeof(mvl::WordInstr) +
                      program->args.size() * sizeof(std::uint32_t);
      mvl::ParallelEngine engine(*net, std::move(*program));
      mvl::ParallelOptions options;
      options.streams = flops ? 64 : 1;
      const std::size_t tacts = flops ? std::max<std::size_t>(vectors / 64, 1) : vectors;
      engine.load(&stim, tacts, options, diags);
      t0 = now();
      engine.run(nullptr, diags);
      parallel_vps = static_cast<double>(tacts * options.streams) / (now() - t0);
    }
  }
  std::printf(
      "{\"file\": \"%s\", \"gates\": %zu, \"flops\": %zu, \"vars\": %zu, "
      "\"load_s\": %.6f, \"gates_per_s\": %.4g, \"load_cpu_s\": %.6f, \"gates_per_cpu_s\": %.4g, "
      "\"rss_before_kb\": %ld, \"rss_after_kb\": %ld, \"peak_kb\": %ld, \"bytes_per_gate\": %.1f, "
      "\"scalar_bytes_per_gate\": %.1f, \"network_bytes_per_gate\": %.1f, "
      "\"scalar_engine_heap_bytes_per_gate\": %.1f, "
      "\"parallel_program_bytes\": %zu, \"scalar_setup_s\": %.4f, \"scalar_vec_per_s\": %.4g, "
      "\"parallel_vec_per_s\": %.4g}\n",
      path.c_str(), gates, flops, net->var_count(), t_load, static_cast<double>(gates) / t_load,
      t_load_cpu, static_cast<double>(gates) / t_load_cpu, rss0, rss_loaded, peak_loaded,
      per_gate(rss_loaded), per_gate(rss_loaded + rss_scalar - rss_stim), per_gate(rss_trimmed),
      (static_cast<double>(heap_scalar) - static_cast<double>(heap_stim)) /
          static_cast<double>(gates),
      program_bytes, scalar_setup_s, scalar_vps, parallel_vps);
  return 0;
}
