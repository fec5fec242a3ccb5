#pragma once
// The sampled outputs of one tact as text, without formatting a value per output per tact: the
// value names of every output domain of at most kMaxNamed values are formatted once, at
// construction. The text is that of `mvlsim run` (apps/run.cpp): one character per output when
// every sampled value name is one character (the peers' PO strings), else the names separated by
// single spaces. When every value of every output domain is named by one character, the peers'
// checksum of that text is folded straight from the codes (fold), with no text at all.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/network.hpp"
#include "engine/simulate/output_checksum.hpp"
#include "engine/value.hpp"

namespace mvl {

class OutputSampler {
 public:
  static constexpr std::uint64_t kMaxNamed = 256;
  explicit OutputSampler(const Network& net);
  // The text of the outputs in `state`; the reference stays valid until the next call.
  const std::string& sample(const State& state);
  // Every output's every value has a one-character name: the text is always one character per
  // output, and fold() gives the same checksum as sum.add(sample(state)).
  bool foldable() const { return foldable_; }
  // Precondition: foldable().
  void fold(const State& state, OutputChecksum& sum) const;

 private:
  const Network& net_;
  std::vector<std::uint32_t> out_;          // output VarId indices
  std::vector<std::uint32_t> names_begin_;  // per output: first name in names_, or kNone
  std::vector<std::string> names_;          // value names of the named output domains
  std::vector<std::uint8_t> one_;           // per entry of names_: the name is "1"
  bool foldable_ = true;
  // Every output's domain has no value but 0 and 1, and only 1 is named "1": the bit is the value
  // itself, which fold() reads without the names (per tact, cachegrind, s13207: 22,335
  // instructions to 21,862).
  bool plain_bits_ = true;
  std::string text_;
};

}  // namespace mvl
