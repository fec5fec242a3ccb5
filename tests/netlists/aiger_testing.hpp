#pragma once
// Test-side AIGER tools, written independently of netlists/aiger/: a decoder of both forms into
// plain literal arrays (istringstream and a hand-written varint loop, no shared code), a binary
// encoder that turns an ascii file in binary order into its .aig bytes, and a bit-parallel
// evaluator that computes 64 vectors at once straight from the literals; and the EPFL check that
// the reader test and the slow test share.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/iterate/trace.hpp"
#include "engine/simulate/simulator.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/rng.hpp"
#include "support/test_paths.hpp"

namespace mvl::test {

struct RawAig {
  std::uint32_t m = 0, i = 0, l = 0, o = 0, a = 0;
  std::vector<std::uint32_t> inputs;                  // literals
  std::vector<std::array<std::uint32_t, 3>> latches;  // lit, next, reset
  std::vector<std::uint32_t> outputs;                 // literals
  std::vector<std::array<std::uint32_t, 3>> ands;     // lhs, rhs0, rhs1
  std::string tail;                                   // symbol table and comments, verbatim
};

// Decodes a well-formed file (the tests' own or EPFL's); throws on anything unexpected.
inline RawAig decode_aiger(const std::string& bytes) {
  RawAig r;
  const std::size_t eol = bytes.find('\n');
  std::istringstream header(bytes.substr(0, eol));
  std::string magic;
  header >> magic >> r.m >> r.i >> r.l >> r.o >> r.a;
  if (!header || (magic != "aag" && magic != "aig")) throw std::runtime_error("bad header");
  const bool binary = magic == "aig";
  std::size_t pos = eol + 1;
  auto line = [&]() {
    const std::size_t e = bytes.find('\n', pos);
    if (e == std::string::npos) throw std::runtime_error("missing line");
    std::string s = bytes.substr(pos, e - pos);
    pos = e + 1;
    return s;
  };
  for (std::uint32_t k = 0; k < r.i; ++k)
    r.inputs.push_back(binary ? 2 * (k + 1) : static_cast<std::uint32_t>(std::stoul(line())));
  for (std::uint32_t k = 0; k < r.l; ++k) {
    std::istringstream s(line());
    std::array<std::uint32_t, 3> latch{binary ? 2 * (r.i + k + 1) : 0, 0, 0};
    if (!binary) s >> latch[0];
    s >> latch[1];
    if (!(s >> latch[2])) latch[2] = 0;
    r.latches.push_back(latch);
  }
  for (std::uint32_t k = 0; k < r.o; ++k)
    r.outputs.push_back(static_cast<std::uint32_t>(std::stoul(line())));
  for (std::uint32_t k = 0; k < r.a; ++k) {
    if (!binary) {
      std::istringstream s(line());
      std::array<std::uint32_t, 3> g{};
      s >> g[0] >> g[1] >> g[2];
      r.ands.push_back(g);
      continue;
    }
    std::uint32_t delta[2];
    for (auto& d : delta) {
      d = 0;
      for (unsigned shift = 0;; shift += 7) {
        if (pos >= bytes.size()) throw std::runtime_error("truncated");
        const auto byte = static_cast<unsigned char>(bytes[pos++]);
        d |= static_cast<std::uint32_t>(byte & 0x7f) << shift;
        if (!(byte & 0x80)) break;
      }
    }
    const std::uint32_t lhs = 2 * (r.i + r.l + k + 1);
    r.ands.push_back({lhs, lhs - delta[0], lhs - delta[0] - delta[1]});
  }
  r.tail = bytes.substr(pos);
  return r;
}

inline void put_varint(std::string& out, std::uint32_t x) {
  while (x & ~0x7fu) {
    out.push_back(static_cast<char>((x & 0x7f) | 0x80));
    x >>= 7;
  }
  out.push_back(static_cast<char>(x));
}

// The binary form of an ascii file whose inputs, latches and AND gates are numbered as the binary
// format requires (inputs 2..2I, latches next, ANDs in increasing lhs with lhs > rhs).
inline std::string encode_binary(const std::string& aag) {
  const RawAig r = decode_aiger(aag);
  std::string out = "aig " + std::to_string(r.m) + " " + std::to_string(r.i) + " " +
                    std::to_string(r.l) + " " + std::to_string(r.o) + " " + std::to_string(r.a) +
                    "\n";
  for (std::uint32_t k = 0; k < r.i; ++k)
    if (r.inputs[k] != 2 * (k + 1)) throw std::runtime_error("inputs not in binary order");
  for (std::uint32_t k = 0; k < r.l; ++k) {
    const auto& latch = r.latches[k];
    if (latch[0] != 2 * (r.i + k + 1)) throw std::runtime_error("latches not in binary order");
    out += std::to_string(latch[1]);
    if (latch[2] != 0) out += " " + std::to_string(latch[2]);
    out += "\n";
  }
  for (std::uint32_t lit : r.outputs) out += std::to_string(lit) + "\n";
  for (std::uint32_t k = 0; k < r.a; ++k) {
    std::uint32_t lhs = r.ands[k][0], x = r.ands[k][1], y = r.ands[k][2];
    if (x < y) std::swap(x, y);
    if (lhs != 2 * (r.i + r.l + k + 1) || x >= lhs) throw std::runtime_error("ANDs not in order");
    put_varint(out, lhs - x);
    put_varint(out, x - y);
  }
  return out + r.tail;
}

// 64 evaluations at once: bit j of every word is vector j. Ascii ANDs may come in any order, so
// the gates are evaluated until nothing changes (acyclic files settle in depth+1 passes).
struct Eval64 {
  std::vector<std::uint64_t> outputs, next_latches;
};
inline Eval64 eval64(const RawAig& r, const std::vector<std::uint64_t>& inputs,
                     const std::vector<std::uint64_t>& latches) {
  std::vector<std::uint64_t> var(r.m + 1, 0);
  auto lit = [&](std::uint32_t x) { return (x & 1) ? ~var[x >> 1] : var[x >> 1]; };
  for (std::uint32_t k = 0; k < r.i; ++k) var[r.inputs[k] >> 1] = inputs[k];
  for (std::uint32_t k = 0; k < r.l; ++k) var[r.latches[k][0] >> 1] = latches[k];
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& g : r.ands) {
      const std::uint64_t v = lit(g[1]) & lit(g[2]);
      if (var[g[0] >> 1] != v) changed = true;
      var[g[0] >> 1] = v;
    }
  }
  Eval64 e;
  for (std::uint32_t x : r.outputs) e.outputs.push_back(lit(x));
  for (const auto& latch : r.latches) e.next_latches.push_back(lit(latch[1]));
  return e;
}

inline std::size_t count_kind(const Network& net, std::string_view kind) {
  std::size_t n = 0;
  for (VarId v : net.nodes()) n += net.block_kind(v) == kind;
  return n;
}

// Loads the file, checks its counts against the header and, for 64 random vectors, every output
// against the bit-parallel evaluation of the file's own literals.
inline void check_epfl(const std::string& name, bool evaluate) {
  SCOPED_TRACE(name);
  const std::string path = shared_dir() + "/netlists/epfl/aiger/" + name + ".aig";
  const RawAig raw = decode_aiger(slurp_file(path));
  Diagnostics diags;
  auto net = load_netlist(path, diags);
  ASSERT_TRUE(net.has_value()) << diags.to_string();
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  EXPECT_EQ(net->inputs().size(), raw.i);
  EXPECT_EQ(net->outputs().size(), raw.o);
  EXPECT_EQ(net->registers().size(), raw.l);
  EXPECT_EQ(count_kind(*net, "and"), raw.a);
  if (!evaluate) return;
  std::uint64_t seed = 0x5eed0000 + raw.a;
  std::vector<std::uint64_t> words(raw.i);
  for (auto& w : words) w = splitmix(seed);
  const Eval64 expected = eval64(raw, words, {});
  // Seidel in the order of declaration, which is topological for a binary file: every tact is one
  // sweep that computes everything and one that confirms it. (The event trace solves the small
  // circuits too, but on the deep ones - hyp, sqrt, log2 - glitches make nodes change more often
  // than the default change limit of 1000 allows, and it is much slower there.)
  Simulator sim(*net, Trace::seidel(*net));
  std::vector<Value> inputs(raw.i);
  std::size_t mismatches = 0;
  for (unsigned j = 0; j < 64; ++j) {
    for (std::size_t k = 0; k < raw.i; ++k) inputs[k] = (words[k] >> j) & 1;
    const IterationResult& r = sim.settle(inputs);
    ASSERT_EQ(r.status, IterationStatus::solved);
    for (std::size_t k = 0; k < raw.o; ++k)
      mismatches += r.state[net->outputs()[k].index()] != ((expected.outputs[k] >> j) & 1);
  }
  EXPECT_EQ(mismatches, 0u);
}

}  // namespace mvl::test
