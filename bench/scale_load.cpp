// Scale benchmark (issue 6, item 4), one netlist per run: load time of a .bench file (parse and
// build the Network, wall clock and CPU time of the process, which a shared machine does not
// inflate; reading the file is read_s), the memory the Network holds per gate (resident set after
// loading, the file text freed, minus before; nets counted in, since every net is a variable),
// and the vectors per second of the scalar engine (event trace) and of the parallel engine on
// random vectors. The resident set is taken twice: as it is (bytes_per_gate), and after
// malloc_trim hands the builder's freed temporaries back to the system (network_bytes_per_gate:
// what the Network itself holds; glibc keeps freed heap pages resident). Prints one JSON object;
// bench/bench_scale.py runs it over generated netlists.
//   usage: scale_load FILE.bench [--vectors N] [--scalar-vectors N]
#include <fmt/format.h>

#include <malloc.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "engine/iterate/trace.hpp"
#include "engine/parallel/parallel_engine.hpp"
#include "engine/parallel/parallel_program.hpp"
#include "engine/simulate/simulator.hpp"
#include "engine/simulate/stimulus.hpp"
#include "netlists/netlist_reader.hpp"

namespace {

// VmRSS or VmHWM of this process, in bytes.
long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::strlen(key) + 1));
  return -1;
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
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const double t_read = now() - t0;
  t0 = now();
  const double c0 = cpu_now();
  auto net = mvl::parse_netlist(text, path, "bench", diags);
  const double t_parse = now() - t0, t_parse_cpu = cpu_now() - c0;
  if (!net) {
    std::fprintf(stderr, "%s", diags.to_string().c_str());
    return 1;
  }
  std::string().swap(text);
  const long rss1 = status_kb("VmRSS:"), hwm = status_kb("VmHWM:");
  malloc_trim(0);
  const long rss_trimmed = status_kb("VmRSS:");
  std::size_t gates = net->nodes().size(), flops = net->registers().size();

  // Random 0/1 vectors.
  std::mt19937_64 rng(1);
  mvl::Stimulus stim(net->inputs().size());
  const std::size_t total = std::max(vectors, scalar_vectors);
  std::vector<mvl::Value> row(stim.width());
  for (std::size_t t = 0; t < total; ++t) {
    for (auto& v : row) v = rng() & 1;
    stim.append(row);
  }

  // Scalar engine, event trace.
  double scalar_vps = 0;
  {
    mvl::Simulator sim(*net, mvl::Trace::event(*net));
    t0 = now();
    for (std::size_t t = 0; t < scalar_vectors; ++t) {
      sim.settle(stim.tact(t));
      sim.clock();
    }
    scalar_vps = static_cast<double>(scalar_vectors) / (now() - t0);
  }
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
      "{\"file\": \"%s\", \"gates\": %zu, \"flops\": %zu, \"vars\": %zu, \"read_s\": %.6f, "
      "\"load_s\": %.6f, \"gates_per_s\": %.4g, \"load_cpu_s\": %.6f, \"gates_per_cpu_s\": %.4g, "
      "\"rss_before_kb\": %ld, \"rss_after_kb\": %ld, \"peak_kb\": %ld, \"bytes_per_gate\": %.1f, "
      "\"network_bytes_per_gate\": %.1f, \"parallel_program_bytes\": %zu, "
      "\"scalar_vec_per_s\": %.4g, \"parallel_vec_per_s\": %.4g}\n",
      path.c_str(), gates, flops, net->var_count(), t_read, t_parse,
      static_cast<double>(gates) / t_parse, t_parse_cpu, static_cast<double>(gates) / t_parse_cpu,
      rss0, rss1, hwm, 1024.0 * static_cast<double>(rss1 - rss0) / static_cast<double>(gates),
      1024.0 * static_cast<double>(rss_trimmed - rss0) / static_cast<double>(gates), program_bytes,
      scalar_vps, parallel_vps);
  return 0;
}
