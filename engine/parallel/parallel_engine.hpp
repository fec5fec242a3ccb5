#pragma once
// The pattern-parallel engine (issue 6, item 2): runs a ParallelProgram over many patterns at
// once, one pattern per bit of a 64-bit word, 64 x L patterns per sweep. Two ways of filling the
// patterns, both giving exactly the scalar engine's tact results:
//   - consecutive: a combinational, acyclic network (no registers, no cyclic core), where a
//     tact's outputs depend on its inputs alone: pattern p of the run is stimulus vector p, and
//     the outputs are folded into one checksum in vector order;
//   - streams: any other network (registers, feedback), and any network with streams > 1: the
//     stimulus's tacts are split into S consecutive blocks of T = tacts / S lines, stream s is
//     block s (lines s*T .. s*T+T-1), started from reset, clocked tact by tact; one checksum
//     per stream, each equal to the scalar engine's on that block alone.
// A tact of a network with a cyclic core sweeps the cut's rank order until no pattern changes
// (a fixed point), at most sweep_limit times (then run() fails with E032).
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/network.hpp"
#include "engine/parallel/parallel_program.hpp"
#include "engine/value.hpp"

namespace mvl {

class Stimulus;

struct ParallelOptions {
  std::size_t streams = 1;           // independent stimulus blocks (see above)
  bool zero_registers = false;       // registers without an initial value start at 0, not X
  std::uint32_t sweep_limit = 1000;  // sweeps of one tact of a cyclic network
};

// Called once per (stream, tact) with the output codes in declaration order: in vector order in
// the consecutive mode, and tact by tact (the streams of one group in order) in the stream mode.
using ParallelOutputSink =
    std::function<void(std::size_t stream, std::uint64_t tact, std::span<const Value> outputs)>;

class ParallelEngine {
 public:
  ParallelEngine(const Network& net, ParallelProgram program);

  // Packs `tacts` tacts per stream of the stimulus (nullptr for a network without inputs) into
  // bit planes. false with an E023 error when the stimulus has fewer than streams x tacts lines.
  bool load(const Stimulus* stim, std::uint64_t tacts, const ParallelOptions& options,
            Diagnostics& diags);
  // Runs every loaded tact: the peers' checksum of every stream (checksums()), and the sink,
  // if given, for every sampled tact. false with an E032 error when a tact of a cyclic network
  // reaches no fixed point within the sweep limit.
  bool run(const ParallelOutputSink* sink, Diagnostics& diags);

  // The checksum of each stream (one in the consecutive mode), as OutputChecksum::value().
  // Computed only when every output value prints as one character; else use the sink.
  bool checksum_available() const { return fast_checksum_; }
  std::span<const std::uint64_t> checksums() const { return checksums_; }
  bool consecutive() const { return consecutive_; }
  std::size_t lanes_per_word() const { return 64; }
  std::size_t words_per_sweep() const { return words_; }
  // Word operations run so far (one per instruction, per L words, per sweep).
  std::uint64_t sweeps() const { return sweeps_; }
  const ParallelProgram& program() const { return prog_; }

 private:
  template <int L>
  bool run_words(const ParallelOutputSink* sink, Diagnostics& diags);

  const Network& net_;
  ParallelProgram prog_;
  ParallelOptions options_;
  bool consecutive_ = true;
  bool fast_checksum_ = true;
  std::size_t words_ = 4;                 // L: words per variable and plane in one sweep
  std::uint64_t tacts_ = 0;               // per stream (consecutive: vectors)
  std::uint64_t frames_ = 0;              // sweeps' worth of input: blocks, or groups x tacts
  std::uint64_t patterns_ = 0;            // vectors (consecutive) or streams
  std::vector<std::uint64_t> in0_, in1_;  // frames x inputs x L, planes 0 and 1
  std::vector<std::uint8_t> one_mask_;    // by output: bit c set when code c prints as "1"
  std::vector<Value> reg_init_;           // by register
  std::vector<Value> codes_;              // by output: what the sink is given
  std::vector<std::uint64_t> checksums_;
  std::uint64_t sweeps_ = 0;
};

// The 64 x 64 bit transpose: afterwards bit c of a[r] is what bit r of a[c] was.
void transpose64(std::uint64_t a[64]);

}  // namespace mvl
