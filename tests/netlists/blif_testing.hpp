#pragma once
// Test helpers shared by the BLIF tests: reading files, a platform-independent random generator,
// the outputs of a network under the tact simulator, and a reference evaluator of flat BLIF
// written independently of netlists/blif (it splits lines itself, compiles each .names into its
// cubes and evaluates them in a topological order it finds by itself), so that the reader is
// checked against the file text and not against itself.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/iterate/trace.hpp"
#include "engine/network.hpp"
#include "engine/simulate/simulator.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/rng.hpp"
#include "support/test_paths.hpp"

namespace mvl::blif_test {

using test::slurp_file;
inline std::string slurp(const std::string& path) { return slurp_file(path); }

inline std::string example_path(const std::string& name) { return test::example("blif/" + name); }

inline std::string epfl_blif_dir() { return test::shared_dir() + "/netlists/epfl/blif"; }

using test::Rng;

// Settles the network under `inputs` (one tact, no clock) and returns the outputs.
inline std::vector<Value> settle_outputs(Simulator& sim, const std::vector<Value>& inputs) {
  const IterationResult& r = sim.settle(inputs);
  EXPECT_EQ(r.status, IterationStatus::solved);
  std::vector<Value> out;
  for (VarId o : sim.network().outputs()) out.push_back(r.state[o.index()]);
  return out;
}

// A flat BLIF file (.inputs, .outputs, .names only) read line by line.
struct RefBlif {
  struct Cover {
    std::vector<std::size_t> ins;  // net indices
    std::size_t out = 0;
    std::vector<std::string> planes;
    int value = 1;  // of every row
  };
  std::vector<std::string> net_names;
  std::vector<std::size_t> inputs, outputs;
  std::vector<Cover> covers;
  std::vector<std::size_t> order;  // covers in a topological order
  std::size_t names_lines = 0;     // lines starting with ".names"
};

inline std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream s(line);
  for (std::string w; s >> w;) words.push_back(w);
  return words;
}

inline RefBlif read_ref_blif(const std::string& text) {
  // Logical lines: comments removed, a line ending in '\' joined with the next.
  std::vector<std::string> lines;
  std::string pending;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty() && line.back() == '\\') {
      line.pop_back();
      pending += line + " ";
      continue;
    }
    lines.push_back(pending + line);
    pending.clear();
  }
  if (!pending.empty()) lines.push_back(pending);

  RefBlif ref;
  std::unordered_map<std::string, std::size_t> index;
  auto net = [&](const std::string& name) {
    auto [it, fresh] = index.emplace(name, ref.net_names.size());
    if (fresh) ref.net_names.push_back(name);
    return it->second;
  };
  RefBlif::Cover* cover = nullptr;
  for (const std::string& line : lines) {
    auto w = split_words(line);
    if (w.empty()) continue;
    if (w[0] == ".inputs" || w[0] == ".outputs") {
      for (std::size_t i = 1; i < w.size(); ++i)
        (w[0] == ".inputs" ? ref.inputs : ref.outputs).push_back(net(w[i]));
      cover = nullptr;
    } else if (w[0] == ".names") {
      ++ref.names_lines;
      ref.covers.emplace_back();
      cover = &ref.covers.back();
      for (std::size_t i = 1; i + 1 < w.size(); ++i) cover->ins.push_back(net(w[i]));
      cover->out = net(w.back());
    } else if (w[0][0] == '.') {
      cover = nullptr;
    } else if (cover) {
      cover->planes.push_back(w.size() == 2 ? w[0] : "");
      cover->value = w.back() == "1" ? 1 : 0;
    }
  }
  // Topological order of the covers by depth-first search from every cover (iterative).
  std::vector<std::size_t> driver(ref.net_names.size(), SIZE_MAX);
  for (std::size_t c = 0; c < ref.covers.size(); ++c) driver[ref.covers[c].out] = c;
  std::vector<std::uint8_t> done(ref.covers.size(), 0);
  for (std::size_t root = 0; root < ref.covers.size(); ++root) {
    std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
    while (!stack.empty()) {
      auto& [c, next] = stack.back();
      if (done[c] == 2) {
        stack.pop_back();
        continue;
      }
      done[c] = 1;
      if (next < ref.covers[c].ins.size()) {
        const std::size_t d = driver[ref.covers[c].ins[next++]];
        if (d != SIZE_MAX && done[d] == 0) stack.push_back({d, 0});
        if (d != SIZE_MAX && done[d] == 1) throw std::runtime_error("combinational loop");
        continue;
      }
      done[c] = 2;
      ref.order.push_back(c);
      stack.pop_back();
    }
  }
  return ref;
}

// The outputs of the reference for one input vector (by .inputs order).
inline std::vector<Value> ref_eval(const RefBlif& ref, const std::vector<Value>& inputs) {
  std::vector<Value> v(ref.net_names.size(), 0);
  for (std::size_t i = 0; i < ref.inputs.size(); ++i) v[ref.inputs[i]] = inputs[i];
  for (std::size_t c : ref.order) {
    const RefBlif::Cover& cv = ref.covers[c];
    bool any = false;
    for (const std::string& plane : cv.planes) {
      bool match = true;
      for (std::size_t i = 0; i < cv.ins.size() && match; ++i)
        match = plane[i] == '-' || static_cast<Value>(plane[i] - '0') == v[cv.ins[i]];
      any = any || match;
    }
    v[cv.out] = any ? cv.value : 1 - cv.value;
  }
  std::vector<Value> out;
  for (std::size_t o : ref.outputs) out.push_back(v[o]);
  return out;
}

// The EPFL suite in ../shared/netlists/epfl/blif (hyp has no BLIF there).
inline constexpr const char* kEpflSmaller[] = {
    "adder",     "arbiter", "bar",      "cavlc",  "ctrl", "dec",  "i2c",
    "int2float", "max",     "priority", "router", "sin",  "voter"};
inline constexpr const char* kEpflLarge[] = {"div",        "log2", "mem_ctrl",
                                             "multiplier", "sqrt", "square"};

// FNV-1a over the output bits of every vector: the recorded outputs.
inline std::uint64_t fnv(std::uint64_t h, Value v) { return (h ^ v) * 0x100000001b3ull; }

struct EpflRun {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  int mismatches = 0;
  std::set<std::vector<Value>> distinct;  // output vectors seen
};

// Random vectors through the simulator (Seidel in the order of the file, which ABC writes
// topologically) and through the reference evaluator.
inline EpflRun run_epfl(const Network& net, const RefBlif& ref, std::uint64_t seed,
                        int vectors = 64) {
  EpflRun run;
  Simulator sim(net, Trace::seidel(net));
  Rng rng{seed};
  for (int vec = 0; vec < vectors; ++vec) {
    std::vector<Value> in(net.inputs().size());
    for (Value& v : in) v = rng.next() & 1;
    const auto got = settle_outputs(sim, in);
    const auto want = ref_eval(ref, in);
    if (got != want) ++run.mismatches;
    run.distinct.insert(got);
    for (Value v : got) run.hash = fnv(run.hash, v);
  }
  return run;
}

// Loads ../shared/netlists/epfl/blif/NAME.blif: no diagnostic, the inputs (by name and order),
// outputs and gates counted from the text by the reference reader, no registers, and `vectors`
// random vectors agreeing with the reference evaluator.
inline void check_epfl_blif(const std::string& name, int vectors) {
  const std::string text = slurp(epfl_blif_dir() + "/" + name + ".blif");
  const RefBlif ref = read_ref_blif(text);
  Diagnostics diags;
  auto net = parse_netlist(text, name + ".blif", "blif", diags);
  ASSERT_TRUE(net.has_value()) << diags.to_string();
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  ASSERT_EQ(net->inputs().size(), ref.inputs.size());
  for (std::size_t i = 0; i < ref.inputs.size(); ++i)
    EXPECT_EQ(net->name(net->inputs()[i]), ref.net_names[ref.inputs[i]]);
  EXPECT_EQ(net->outputs().size(), ref.outputs.size());
  EXPECT_EQ(net->nodes().size(), ref.names_lines);
  EXPECT_TRUE(net->registers().empty());
  const EpflRun run = run_epfl(*net, ref, 99, vectors);
  EXPECT_EQ(run.mismatches, 0);
  EXPECT_GE(run.distinct.size(), 2u);
}

// The same EPFL circuit read from ../shared/netlists/epfl/aiger/NAME.aig and .../blif/NAME.blif:
// the same inputs and outputs (names, in order), and the same outputs on 64 random vectors.
// Seidel in the order of declaration: both files list their gates in a topological order, so a
// tact is one sweep that computes everything and one that confirms it.
inline void compare_aiger_blif(const std::string& name) {
  SCOPED_TRACE(name);
  const std::string epfl = test::shared_dir() + "/netlists/epfl/";
  Diagnostics diags;
  auto aig = load_netlist(epfl + "aiger/" + name + ".aig", diags);
  auto blif = load_netlist(epfl + "blif/" + name + ".blif", diags);
  ASSERT_TRUE(aig.has_value() && blif.has_value()) << diags.to_string();
  auto names = [](const Network& net, std::span<const VarId> ids) {
    std::vector<std::string> out;
    for (VarId v : ids) out.emplace_back(net.name(v));
    return out;
  };
  ASSERT_EQ(names(*aig, aig->inputs()), names(*blif, blif->inputs()));
  ASSERT_EQ(names(*aig, aig->outputs()), names(*blif, blif->outputs()));
  Simulator sim_aig(*aig, Trace::seidel(*aig)), sim_blif(*blif, Trace::seidel(*blif));
  Rng rng{0xa16e7b1full};
  std::vector<Value> in(aig->inputs().size());
  std::size_t mismatches = 0, ones = 0, bits = 0;
  for (int vec = 0; vec < 64; ++vec) {
    for (Value& v : in) v = rng.next() & 1;
    const auto a = settle_outputs(sim_aig, in);
    const auto b = settle_outputs(sim_blif, in);
    for (std::size_t k = 0; k < a.size(); ++k) {
      mismatches += a[k] != b[k];
      ones += b[k];
      ++bits;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(ones, 0u);  // not all zero (an empty network would agree with itself)
  EXPECT_LT(ones, bits);
}

}  // namespace mvl::blif_test
