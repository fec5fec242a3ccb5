// The pattern-parallel engine's tact loop (issue 6, item 2; spec "The simulation algorithm" run
// on 64 x L patterns at once). Each variable owns L consecutive words per bit plane (flat arrays
// by slot), so one instruction is a fixed-width loop over L words that the compiler
// vectorizes. Outputs go to the peers' checksum (../shared/peers/README.md) through 64 x 64 bit
// transposes: one transpose turns 64 outputs x 64 patterns into the 64-bit chunk words of 64
// patterns, folded in vector order (consecutive mode) or into one checksum per stream.
#include "engine/parallel/parallel_engine.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "engine/parallel/binary_runs.hpp"
#include "engine/simulate/stimulus.hpp"

namespace mvl {
namespace {

constexpr std::uint64_t kChecksumInit = 0xCBF29CE484222325ull;
constexpr std::uint64_t kChecksumMul = 0x9E3779B97F4A7C15ull;
constexpr std::uint64_t kOnes = ~std::uint64_t{0};

inline std::uint64_t fold(std::uint64_t h, std::uint64_t w) {
  h = (h ^ w) * kChecksumMul;
  return h ^ (h >> 29);
}

// One instruction over L words: reads the argument planes, writes r0/r1 (plane 1 only for the
// four-state ops).
template <int L>
inline void eval(const WordInstr& in, const std::uint32_t* args, const std::uint64_t* p0,
                 const std::uint64_t* p1, std::uint64_t* r0, std::uint64_t* r1) {
  const std::uint32_t* a = args + in.arg_begin;
  const std::uint32_t n = in.arg_end - in.arg_begin;
  switch (in.op) {
    case WordOp::buf:
    case WordOp::inv: {
      const std::uint64_t* x = p0 + std::size_t{a[0]} * L;
      const std::uint64_t flip = in.op == WordOp::inv ? kOnes : 0;
      for (int w = 0; w < L; ++w) r0[w] = x[w] ^ flip;
      return;
    }
    case WordOp::and_:
    case WordOp::nand: {
      std::uint64_t acc[L];
      for (int w = 0; w < L; ++w) acc[w] = kOnes;
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint64_t* x = p0 + std::size_t{a[i]} * L;
        for (int w = 0; w < L; ++w) acc[w] &= x[w];
      }
      const std::uint64_t flip = in.op == WordOp::nand ? kOnes : 0;
      for (int w = 0; w < L; ++w) r0[w] = acc[w] ^ flip;
      return;
    }
    case WordOp::or_:
    case WordOp::nor: {
      std::uint64_t acc[L] = {};
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint64_t* x = p0 + std::size_t{a[i]} * L;
        for (int w = 0; w < L; ++w) acc[w] |= x[w];
      }
      const std::uint64_t flip = in.op == WordOp::nor ? kOnes : 0;
      for (int w = 0; w < L; ++w) r0[w] = acc[w] ^ flip;
      return;
    }
    case WordOp::xor_:
    case WordOp::xnor: {
      std::uint64_t acc[L] = {};
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint64_t* x = p0 + std::size_t{a[i]} * L;
        for (int w = 0; w < L; ++w) acc[w] ^= x[w];
      }
      const std::uint64_t flip = in.op == WordOp::xnor ? kOnes : 0;
      for (int w = 0; w < L; ++w) r0[w] = acc[w] ^ flip;
      return;
    }
    // Four-state (codes 0 = 00, 1 = 01, X = 10, Z = 11 as plane1 plane0): a plane-1 bit is an
    // unknown argument; the Kleene extension decides wherever the known arguments do.
    case WordOp::buf4:
    case WordOp::inv4: {
      const std::uint64_t* x0 = p0 + std::size_t{a[0]} * L;
      const std::uint64_t* x1 = p1 + std::size_t{a[0]} * L;
      const std::uint64_t flip = in.op == WordOp::inv4 ? kOnes : 0;
      for (int w = 0; w < L; ++w) {
        r0[w] = (x0[w] ^ flip) & ~x1[w];
        r1[w] = x1[w];
      }
      return;
    }
    case WordOp::and4:
    case WordOp::nand4:
    case WordOp::or4:
    case WordOp::nor4: {
      // and: a known 0 decides (dominant), all known 1 give 1; or: the same with 0 and 1 swapped.
      const bool is_or = in.op == WordOp::or4 || in.op == WordOp::nor4;
      const std::uint64_t sense = is_or ? kOnes : 0;  // plane-0 value that dominates, negated
      std::uint64_t dom[L] = {}, all[L];
      for (int w = 0; w < L; ++w) all[w] = kOnes;
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint64_t* x0 = p0 + std::size_t{a[i]} * L;
        const std::uint64_t* x1 = p1 + std::size_t{a[i]} * L;
        for (int w = 0; w < L; ++w) {
          const std::uint64_t v = x0[w] ^ sense;  // and: v = x0; or: v = !x0
          dom[w] |= ~v & ~x1[w];
          all[w] &= v & ~x1[w];
        }
      }
      // and: out 0 where dom, 1 where all; or: out 1 where dom, 0 where all.
      const bool invert = in.op == WordOp::nand4 || in.op == WordOp::nor4;
      for (int w = 0; w < L; ++w) {
        const std::uint64_t one = is_or != invert ? dom[w] : all[w];
        r0[w] = one;
        r1[w] = ~(dom[w] | all[w]);
      }
      return;
    }
    case WordOp::xor4:
    case WordOp::xnor4: {
      std::uint64_t par[L] = {}, unk[L] = {};
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint64_t* x0 = p0 + std::size_t{a[i]} * L;
        const std::uint64_t* x1 = p1 + std::size_t{a[i]} * L;
        for (int w = 0; w < L; ++w) {
          par[w] ^= x0[w];
          unk[w] |= x1[w];
        }
      }
      const std::uint64_t flip = in.op == WordOp::xnor4 ? kOnes : 0;
      for (int w = 0; w < L; ++w) {
        r0[w] = (par[w] ^ flip) & ~unk[w];
        r1[w] = unk[w];
      }
      return;
    }
  }
}

inline bool is_four(WordOp op) { return op >= WordOp::buf4; }

// One sweep of the node equations in program order, in place. With Track, returns whether any
// pattern of `mask` changed.
template <int L, bool Track>
bool sweep(const ParallelProgram& p, std::uint64_t* s0, std::uint64_t* s1,
           const std::uint64_t* mask) {
  const std::uint32_t* args = p.args.data();
  std::uint64_t diff = 0;
  for (const WordInstr& in : p.comb) {
    std::uint64_t* o0 = s0 + std::size_t{in.out} * L;
    if constexpr (!Track) {
      if (!is_four(in.op)) {
        std::uint64_t r0[L] = {};
        eval<L>(in, args, s0, s1, r0, nullptr);
        for (int w = 0; w < L; ++w) o0[w] = r0[w];
        continue;
      }
    }
    std::uint64_t r0[L] = {}, r1[L] = {};
    eval<L>(in, args, s0, s1, r0, r1);
    if (is_four(in.op)) {
      std::uint64_t* o1 = s1 + std::size_t{in.out} * L;
      for (int w = 0; w < L; ++w) {
        if constexpr (Track) diff |= ((o0[w] ^ r0[w]) | (o1[w] ^ r1[w])) & mask[w];
        o0[w] = r0[w];
        o1[w] = r1[w];
      }
    } else {
      for (int w = 0; w < L; ++w) {
        if constexpr (Track) diff |= (o0[w] ^ r0[w]) & mask[w];
        o0[w] = r0[w];
      }
    }
  }
  return diff != 0;
}

// One stage of the transpose: in every block of 2J rows, swaps the upper J x J sub-block of the
// first J rows with the lower one of the next J (m selects a J-bit column block). A constant J
// lets the compiler unroll and vectorize the loops.
template <int J>
inline void transpose_stage(std::uint64_t a[64], std::uint64_t m) {
  for (int base = 0; base < 64; base += 2 * J)
    for (int k = base; k < base + J; ++k) {
      const std::uint64_t t = ((a[k] >> J) ^ a[k + J]) & m;
      a[k] ^= t << J;
      a[k + J] ^= t;
    }
}

}  // namespace

void transpose64(std::uint64_t a[64]) {
  transpose_stage<32>(a, 0x00000000FFFFFFFFull);
  transpose_stage<16>(a, 0x0000FFFF0000FFFFull);
  transpose_stage<8>(a, 0x00FF00FF00FF00FFull);
  transpose_stage<4>(a, 0x0F0F0F0F0F0F0F0Full);
  transpose_stage<2>(a, 0x3333333333333333ull);
  transpose_stage<1>(a, 0x5555555555555555ull);
}

ParallelEngine::ParallelEngine(const Network& net, ParallelProgram program)
    : net_(net), prog_(std::move(program)) {
  for (VarId o : net_.outputs()) {
    const Domain& d = net_.domain(o);
    std::uint8_t mask = 0;
    for (Value c = 0; c < d.size(); ++c) {
      const std::string name = d.format(c);
      if (name.size() != 1) fast_checksum_ = false;
      if (name == "1") mask |= static_cast<std::uint8_t>(1u << c);
    }
    one_mask_.push_back(mask);
  }
  codes_.resize(one_mask_.size());
}

bool ParallelEngine::load(const Stimulus* stim, std::uint64_t tacts, const ParallelOptions& options,
                          Diagnostics& diags) {
  options_ = options;
  options_.streams = std::max<std::size_t>(options.streams, 1);
  const std::size_t streams = options_.streams;
  consecutive_ = !prog_.cyclic && prog_.registers.empty() && streams == 1;
  tacts_ = tacts;
  patterns_ = consecutive_ ? tacts : streams;
  if (consecutive_) {
    words_ = 4;
  } else {
    const std::size_t need = (streams + 63) / 64;
    words_ = need <= 1 ? 1 : need <= 2 ? 2 : need <= 4 ? 4 : 8;
  }
  const std::size_t lanes = 64 * words_;
  const std::size_t groups = consecutive_ ? 1 : (streams + lanes - 1) / lanes;
  frames_ = consecutive_ ? (tacts + lanes - 1) / lanes : groups * tacts;
  const std::size_t ni = prog_.inputs.size();
  const std::size_t width = stim ? stim->width() : 0;
  if (ni != 0 && (width != ni || stim->tacts() < streams * tacts)) {
    diags.error(
        codes::kLimit, {},
        fmt::format("{} stream{} of {} tacts need {} stimulus lines, the stimulus has {}", streams,
                    streams == 1 ? "" : "s", tacts, streams * tacts, stim ? stim->tacts() : 0));
    return false;
  }
  in0_.assign(frames_ * ni * words_, 0);
  in1_.assign(prog_.four_state ? frames_ * ni * words_ : 0, 0);
  auto put = [&](std::uint64_t frame, std::size_t q, std::size_t row) {
    const std::size_t w = q / 64;
    const std::uint64_t bit = std::uint64_t{1} << (q % 64);
    for (std::size_t i = 0; i < ni; ++i) {
      const std::size_t at = (frame * ni + i) * words_ + w;
      const Value v = stim->value(row, i);
      if (v & 1) in0_[at] |= bit;
      if ((v & 2) && !in1_.empty()) in1_[at] |= bit;
    }
  };
  if (ni != 0) {
    if (consecutive_) {
      for (std::uint64_t t = 0; t < tacts; ++t) put(t / lanes, t % lanes, t);
    } else {
      for (std::size_t s = 0; s < streams; ++s)
        for (std::uint64_t t = 0; t < tacts; ++t)
          put((s / lanes) * tacts + t, s % lanes, s * tacts + t);
    }
  }
  reg_init_.clear();
  for (VarId reg : net_.registers()) {
    reg_init_.push_back(
        options_.zero_registers && !net_.initial_given(reg) ? 0 : net_.initial_value(reg));
  }
  return true;
}

bool ParallelEngine::run(const ParallelOutputSink* sink, Diagnostics& diags) {
  switch (words_) {
    case 1:
      return run_words<1>(sink, diags);
    case 2:
      return run_words<2>(sink, diags);
    case 4:
      return run_words<4>(sink, diags);
    default:
      return run_words<8>(sink, diags);
  }
}

template <int L>
bool ParallelEngine::run_words(const ParallelOutputSink* sink, Diagnostics& diags) {
  const ParallelProgram& p = prog_;
  const std::size_t lanes = 64 * L;
  const std::size_t ni = p.inputs.size(), no = p.outputs.size(), nr = p.registers.size();
  const bool four = p.four_state;
  std::vector<std::uint64_t> s0(std::size_t{p.var_count} * L, 0);
  std::vector<std::uint64_t> s1(four ? s0.size() : L, 0);  // never read when !four
  std::vector<std::uint64_t> n0(nr * L), n1(nr * L);
  const std::size_t chunks = (no + 63) / 64;
  std::vector<std::uint64_t> rows(chunks * L * 64);
  checksums_.assign(consecutive_ ? 1 : patterns_, kChecksumInit);
  std::uint64_t mask[L];

  for (std::uint64_t f = 0; f < frames_; ++f) {
    const std::uint64_t group = consecutive_ ? f : f / tacts_;
    const std::uint64_t tact = consecutive_ ? 0 : f % tacts_;
    const std::uint64_t base = group * lanes;  // first pattern of this frame
    const std::size_t valid =
        static_cast<std::size_t>(std::min<std::uint64_t>(lanes, patterns_ - base));
    for (int w = 0; w < L; ++w) {
      const std::size_t lo = static_cast<std::size_t>(w) * 64;
      mask[w] = valid >= lo + 64 ? kOnes : valid <= lo ? 0 : (std::uint64_t{1} << (valid - lo)) - 1;
    }
    if (!consecutive_ && tact == 0) {  // a new group of streams starts from reset
      std::fill(s0.begin(), s0.end(), 0);
      std::fill(s1.begin(), s1.end(), 0);
      for (std::size_t r = 0; r < nr; ++r)
        for (int w = 0; w < L; ++w) {
          s0[std::size_t{p.registers[r]} * L + w] = (reg_init_[r] & 1) ? kOnes : 0;
          if (four) s1[std::size_t{p.registers[r]} * L + w] = (reg_init_[r] & 2) ? kOnes : 0;
        }
    }
    // 1. Inputs.
    for (std::size_t i = 0; i < ni; ++i) {
      const std::uint64_t* src = in0_.data() + (f * ni + i) * L;
      std::copy(src, src + L, s0.data() + std::size_t{p.inputs[i]} * L);
      if (four) {
        const std::uint64_t* src1 = in1_.data() + (f * ni + i) * L;
        std::copy(src1, src1 + L, s1.data() + std::size_t{p.inputs[i]} * L);
      }
    }
    // 2. Settle: one sweep in topological order, or sweeps of the cut's ranks to a fixed point.
    if (!p.cyclic) {
      if (four)
        sweep<L, false>(p, s0.data(), s1.data(), mask);
      else
        parallel_detail::sweep_runs<L>(p, s0.data());
      ++sweeps_;
    } else {
      std::uint32_t k = 0;
      for (; k < options_.sweep_limit; ++k) {
        ++sweeps_;
        if (!sweep<L, true>(p, s0.data(), s1.data(), mask)) break;
      }
      if (k == options_.sweep_limit) {
        diags.error(codes::kOscillation, {},
                    fmt::format("tact {} (streams {} to {}): no fixed point after {} sweeps of the "
                                "cut's ranks (parallel engine)",
                                tact, base, base + valid - 1, options_.sweep_limit),
                    {"--engine scalar reports which nodes oscillate"});
        return false;
      }
    }
    // 3. Sample: checksum chunk words by transposing 64 outputs x 64 patterns at a time.
    if (fast_checksum_ && no != 0) {
      for (std::size_t c = 0; c < chunks; ++c)
        for (int w = 0; w < L; ++w) {
          std::uint64_t* a = rows.data() + (c * L + static_cast<std::size_t>(w)) * 64;
          const std::size_t n = std::min<std::size_t>(64, no - c * 64);
          std::fill(a, a + 64 - n, 0);
          for (std::size_t j = 0; j < n; ++j) {
            const std::size_t o = std::size_t{p.outputs[c * 64 + j]} * L + w;
            const std::uint8_t m = one_mask_[c * 64 + j];
            const std::uint64_t x0 = s0[o], x1 = four ? s1[o] : 0;
            std::uint64_t bit = 0;
            if (m & 1) bit |= ~x0 & ~x1;
            if (m & 2) bit |= x0 & ~x1;
            if (m & 4) bit |= ~x0 & x1;
            if (m & 8) bit |= x0 & x1;
            a[63 - j] = bit;  // output j is the chunk's bit 63 - j (first character = MSB)
          }
          transpose64(a);
        }
      for (std::size_t q = 0; q < valid; ++q) {
        std::uint64_t& h = checksums_[consecutive_ ? 0 : base + q];
        const std::size_t w = q / 64, b = q % 64;
        for (std::size_t c = 0; c < chunks; ++c) h = fold(h, rows[(c * L + w) * 64 + b]);
      }
    }
    if (sink) {
      for (std::size_t q = 0; q < valid; ++q) {
        const std::size_t w = q / 64, b = q % 64;
        for (std::size_t j = 0; j < no; ++j) {
          const std::size_t o = std::size_t{p.outputs[j]} * L + w;
          codes_[j] = ((s0[o] >> b) & 1) | (four ? ((s1[o] >> b) & 1) << 1 : 0);
        }
        if (consecutive_)
          (*sink)(0, base + q, codes_);
        else
          (*sink)(base + q, tact, codes_);
      }
    }
    // 4. Clock: every register takes its next-state value, all at once.
    if (nr != 0) {
      for (std::size_t r = 0; r < nr; ++r)
        eval<L>(p.next[r], p.args.data(), s0.data(), s1.data(), n0.data() + r * L,
                n1.data() + r * L);
      for (std::size_t r = 0; r < nr; ++r) {
        const std::size_t at = std::size_t{p.registers[r]} * L;
        std::copy(n0.data() + r * L, n0.data() + r * L + L, s0.data() + at);
        if (four) {
          if (is_four(p.next[r].op))
            std::copy(n1.data() + r * L, n1.data() + r * L + L, s1.data() + at);
          else
            std::fill(s1.data() + at, s1.data() + at + L, 0);
        }
      }
    }
  }
  return true;
}

}  // namespace mvl
