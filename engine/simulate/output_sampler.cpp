// Output sampling for the tact loop (spec "The simulation algorithm": the outputs are sampled
// between settling and the clock). Value names of small domains are formatted once; per tact the
// text is built in one reused string, so sampling allocates nothing once the string has grown.
// The checksum fold (../shared/peers/README.md, "Checksum") reads each one-character name as one
// bit ('1' = 1), 64 outputs per chunk, first output = MSB, a short last chunk padded with 0s.
#include "engine/simulate/output_sampler.hpp"

namespace mvl {

namespace {
constexpr std::uint32_t kNone = UINT32_MAX;
}

OutputSampler::OutputSampler(const Network& net) : net_(net) {
  for (VarId o : net.outputs()) {
    out_.push_back(o.index());
    const std::uint64_t k = net.domain(o).size();
    if (k == 0 || k > kMaxNamed) {
      names_begin_.push_back(kNone);
      foldable_ = false;
      plain_bits_ = false;
      continue;
    }
    names_begin_.push_back(static_cast<std::uint32_t>(names_.size()));
    for (Value v = 0; v < k; ++v) {
      names_.push_back(net.format(o, v));
      one_.push_back(names_.back() == "1" ? 1 : 0);
      foldable_ = foldable_ && names_.back().size() == 1;
      plain_bits_ = plain_bits_ && one_.back() == v;
    }
  }
}

const std::string& OutputSampler::sample(const State& state) {
  text_.clear();
  bool single = true;
  for (std::size_t i = 0; i < out_.size() && single; ++i) {
    const Value v = state[out_[i]];
    single = names_begin_[i] != kNone ? names_[names_begin_[i] + v].size() == 1
                                      : net_.format(VarId(out_[i]), v).size() == 1;
  }
  for (std::size_t i = 0; i < out_.size(); ++i) {
    const Value v = state[out_[i]];
    if (!single && i != 0) text_ += ' ';
    if (names_begin_[i] != kNone)
      text_ += names_[names_begin_[i] + v];
    else
      text_ += net_.format(VarId(out_[i]), v);
  }
  return text_;
}

void OutputSampler::fold(const State& state, OutputChecksum& sum) const {
  const std::size_t n = out_.size();
  for (std::size_t begin = 0; begin < n; begin += 64) {
    const std::size_t end = begin + 64 < n ? begin + 64 : n;
    std::uint64_t w = 0;
    if (plain_bits_)
      for (std::size_t i = begin; i < end; ++i) w = (w << 1) | state[out_[i]];
    else
      for (std::size_t i = begin; i < end; ++i)
        w = (w << 1) | one_[names_begin_[i] + state[out_[i]]];
    w <<= 64 - (end - begin);  // 1..64 outputs in this chunk: the shift is 0..63
    sum.add_chunk(w);
  }
}

}  // namespace mvl
