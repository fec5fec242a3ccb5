#pragma once
// The binary sweep of an acyclic program (ParallelProgram::runs): one loop per run of
// instructions of one operation and arity, so no branch per gate and a fixed number of argument
// loads the compiler unrolls, L words per slot (plane 0 only). Used by parallel_engine.cpp.
#include <cstdint>

#include "engine/compiled/bool_folds.hpp"
#include "engine/parallel/parallel_program.hpp"

namespace mvl::parallel_detail {

// `count` instructions of arity N (N == 0: `arity`, any number); the result is complemented
// by `flip` (nand, nor, xnor, inv). The whole result is computed before it is stored, so the
// loads of one instruction need not wait for its stores.
template <int L, int N, class Op>
inline void run_gates(const std::uint32_t* a, std::uint32_t arity, std::uint32_t count,
                      std::uint64_t* out, const std::uint64_t* s, std::uint64_t flip) {
  const std::uint32_t n = N == 0 ? arity : N;
  for (std::uint32_t k = 0; k < count; ++k, a += n, out += L) {
    std::uint64_t acc[L];
    for (int w = 0; w < L; ++w) acc[w] = Op::kUnit;
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint64_t* x = s + std::size_t{a[i]} * L;
      for (int w = 0; w < L; ++w) acc[w] = Op::apply(acc[w], x[w]);
    }
    for (int w = 0; w < L; ++w) out[w] = acc[w] ^ flip;
  }
}

template <int L, class Op>
inline void run_family(const WordRun& r, const std::uint32_t* args, std::uint64_t* s,
                       std::uint64_t flip) {
  const std::uint32_t* a = args + r.arg_begin;
  std::uint64_t* out = s + std::size_t{r.out} * L;
  switch (r.arity) {
    case 1:
      return run_gates<L, 1, Op>(a, 1, r.count, out, s, flip);
    case 2:
      return run_gates<L, 2, Op>(a, 2, r.count, out, s, flip);
    case 3:
      return run_gates<L, 3, Op>(a, 3, r.count, out, s, flip);
    case 4:
      return run_gates<L, 4, Op>(a, 4, r.count, out, s, flip);
    default:
      return run_gates<L, 0, Op>(a, r.arity, r.count, out, s, flip);
  }
}

// One sweep of a binary acyclic program over plane 0 (`s`, L words per slot).
template <int L>
void sweep_runs(const ParallelProgram& p, std::uint64_t* s) {
  constexpr std::uint64_t kOnes = ~std::uint64_t{0};
  const std::uint32_t* args = p.args.data();
  for (const WordRun& r : p.runs) {
    switch (r.op) {
      case WordOp::and_:
        run_family<L, AndFold>(r, args, s, 0);
        break;
      case WordOp::nand:
        run_family<L, AndFold>(r, args, s, kOnes);
        break;
      case WordOp::or_:
        run_family<L, OrFold>(r, args, s, 0);
        break;
      case WordOp::nor:
        run_family<L, OrFold>(r, args, s, kOnes);
        break;
      case WordOp::buf:
      case WordOp::xor_:
        run_family<L, XorFold>(r, args, s, 0);
        break;
      case WordOp::inv:
      case WordOp::xnor:
        run_family<L, XorFold>(r, args, s, kOnes);
        break;
      default:  // four-state operations: never in a binary program
        break;
    }
  }
}

}  // namespace mvl::parallel_detail
