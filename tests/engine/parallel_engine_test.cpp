// The pattern-parallel engine (engine/parallel) against the scalar reference (Simulator with the
// event trace), tact by tact and output by output: random acyclic binary networks (consecutive
// mode, 1..700 vectors so that partial words and several frames occur), random Verilog
// four-state networks with x and z on the inputs, random DFF circuits run as independent streams
// (each stream's outputs equal the scalar engine's on its block of the stimulus alone), an SR
// latch built of NAND gates (feedback swept to a fixed point, holding its value across tacts),
// the checksum (equal to OutputChecksum over the scalar outputs), the bit transpose, and the
// messages for what the engine cannot take.
#include "engine/parallel/parallel_engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "engine/iterate/trace.hpp"
#include "engine/parallel/parallel_program.hpp"
#include "engine/simulate/output_checksum.hpp"
#include "engine/simulate/simulator.hpp"
#include "engine/simulate/stimulus.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

std::string outputs(const Network& net, std::span<const Value> codes) {
  std::string s;
  for (std::size_t j = 0; j < net.outputs().size(); ++j)
    s += net.format(net.outputs()[j], codes[j]);
  return s;
}

// Scalar reference: every tact's output string, one stream from reset over rows [begin, end).
std::vector<std::string> scalar_run(const Network& net, const Stimulus& stim, std::size_t begin,
                                    std::size_t end) {
  Simulator sim(net, Trace::event(net));
  std::vector<std::string> out;
  std::vector<Value> codes(net.outputs().size());
  for (std::size_t t = begin; t < end; ++t) {
    const auto& r = sim.settle(stim.tact(t));
    EXPECT_EQ(r.status, IterationStatus::solved) << "tact " << t;
    for (std::size_t j = 0; j < codes.size(); ++j) codes[j] = sim.state()[net.outputs()[j].index()];
    out.push_back(outputs(net, codes));
    EXPECT_TRUE(sim.clock());
  }
  return out;
}

struct ParallelResult {
  std::vector<std::vector<std::string>> per_stream;  // outputs of every tact
  std::vector<std::uint64_t> checksums;
  bool consecutive = false;
};

ParallelResult parallel_run(const Network& net, const Stimulus& stim, std::uint64_t tacts,
                            std::size_t streams) {
  Diagnostics diags;
  auto program = compile_parallel(net, diags);
  EXPECT_TRUE(program) << diags.to_string();
  ParallelResult res;
  if (!program) return res;
  ParallelEngine engine(net, std::move(*program));
  ParallelOptions options;
  options.streams = streams;
  EXPECT_TRUE(engine.load(&stim, tacts, options, diags)) << diags.to_string();
  res.per_stream.assign(streams, std::vector<std::string>(tacts));
  std::vector<std::uint64_t> seen(streams, 0);
  ParallelOutputSink sink = [&](std::size_t s, std::uint64_t t, std::span<const Value> c) {
    ASSERT_LT(s, streams);
    ASSERT_LT(t, tacts);
    res.per_stream[s][t] = outputs(net, c);
    ++seen[s];
  };
  EXPECT_TRUE(engine.run(&sink, diags)) << diags.to_string();
  for (std::size_t s = 0; s < streams; ++s) EXPECT_EQ(seen[s], tacts) << "stream " << s;
  res.checksums.assign(engine.checksums().begin(), engine.checksums().end());
  res.consecutive = engine.consecutive();
  return res;
}

// A stimulus of these values, `width` per tact.
Stimulus stimulus_of(std::size_t width, const std::vector<Value>& values) {
  Stimulus s(width);
  for (std::size_t at = 0; at < values.size(); at += width)
    s.append(std::span<const Value>(values.data() + at, width));
  return s;
}

Stimulus random_stimulus(const Network& net, std::size_t tacts, std::mt19937_64& rng) {
  Stimulus s(net.inputs().size(), Stimulus::fits_bytes(net));
  std::vector<Value> row;
  for (std::size_t t = 0; t < tacts; ++t) {
    row.clear();
    for (VarId in : net.inputs()) row.push_back(rng() % net.domain(in).size());
    s.append(row);
  }
  return s;
}

const char* const kGates[] = {"and", "or", "nand", "nor", "xor", "xnor", "not", "buf"};

// A random gate network in the native format: `inputs` inputs, `nodes` gates reading earlier
// variables (acyclic) with 1..max_arity arguments (not, buf: 1), `regs` registers (buf of a
// random gate, read by later gates), 1..6 outputs. `domain` is bit or verilog4.
std::string random_text(std::mt19937_64& rng, int inputs, int nodes, int regs,
                        const std::string& domain, int max_arity = 4) {
  std::string text;
  std::vector<std::string> vars;
  for (int i = 0; i < inputs; ++i) {
    text += "input i" + std::to_string(i) + " : " + domain + "\n";
    vars.push_back("i" + std::to_string(i));
  }
  for (int r = 0; r < regs; ++r) vars.push_back("q" + std::to_string(r));
  for (int n = 0; n < nodes; ++n) {
    const std::string kind = kGates[rng() % 8];
    const int arity =
        (kind == "not" || kind == "buf") ? 1 : 1 + static_cast<int>(rng() % max_arity);
    std::string args;
    for (int a = 0; a < arity; ++a) args += (a ? ", " : "") + vars[rng() % vars.size()];
    text += "node x" + std::to_string(n) + " : " + domain + " = " + kind + "(" + args + ")\n";
    vars.push_back("x" + std::to_string(n));
  }
  for (int r = 0; r < regs; ++r)
    text += "register q" + std::to_string(r) + " : " + domain + " = buf(x" +
            std::to_string(rng() % nodes) + ")" + (rng() % 2 ? " init 0" : "") + "\n";
  const int outs = 1 + static_cast<int>(rng() % 6);
  std::string list;
  for (int o = 0; o < outs; ++o) list += (o ? ", " : "") + vars[inputs + regs + rng() % nodes];
  text += "output " + list + "\n";
  return text;
}

TEST(ParallelEngine, TransposeMatchesTheDefinition) {
  std::mt19937_64 rng(7);
  std::uint64_t a[64], b[64];
  for (auto& w : a) w = rng();
  std::copy(a, a + 64, b);
  transpose64(b);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) ASSERT_EQ((b[c] >> r) & 1, (a[r] >> c) & 1) << r << "," << c;
}

TEST(ParallelEngine, RandomBinaryNetworksEqualTheScalarEngineVectorByVector) {
  std::mt19937_64 rng(1);
  for (int round = 0; round < 40; ++round) {
    const std::string text = random_text(rng, 1 + rng() % 8, 1 + rng() % 40, 0, "bit");
    const Network net = test::parse_or_fail(text);
    const std::size_t tacts = 1 + rng() % 700;
    const Stimulus stim = random_stimulus(net, tacts, rng);
    const auto want = scalar_run(net, stim, 0, tacts);
    const auto got = parallel_run(net, stim, tacts, 1);
    ASSERT_TRUE(got.consecutive) << text;
    ASSERT_EQ(got.per_stream.at(0), want) << text;
    OutputChecksum sum;
    for (const auto& po : want) sum.add(po);
    EXPECT_EQ(got.checksums.at(0), sum.value()) << text;
  }
}

TEST(ParallelEngine, RandomFourStateNetworksWithXAndZ) {
  std::mt19937_64 rng(2);
  int with_x = 0;
  for (int round = 0; round < 40; ++round) {
    const std::string text = random_text(rng, 1 + rng() % 6, 1 + rng() % 30, 0, "verilog4");
    const Network net = test::parse_or_fail(text);
    const std::size_t tacts = 1 + rng() % 300;
    const Stimulus stim = random_stimulus(net, tacts, rng);  // codes 0 1 x z
    const auto want = scalar_run(net, stim, 0, tacts);
    const auto got = parallel_run(net, stim, tacts, 1);
    ASSERT_EQ(got.per_stream.at(0), want) << text;
    for (const auto& po : want) with_x += po.find('x') != std::string::npos;
    OutputChecksum sum;
    for (const auto& po : want) sum.add(po);
    EXPECT_EQ(got.checksums.at(0), sum.value()) << text;
  }
  EXPECT_GT(with_x, 100);  // the unknowns really reach the outputs
}

TEST(ParallelProgram, AcyclicNetworksAreLaidOutByLevelsInRunsOfOneOperationAndArity) {
  // Levels: x y z 1, u v 2. Level 1 is grouped and(x z), or(y); level 2 and(v), nand(u).
  const Network net = test::parse_or_fail(
      "input a\ninput b\ninput c\nnode x = and(a, b)\nnode y = or(b, c)\nnode z = and(b, c)\n"
      "node u = nand(x, y)\nnode v = and(z, a)\noutput u, v\n");
  Diagnostics diags;
  const auto p = compile_parallel(net, diags);
  ASSERT_TRUE(p) << diags.to_string();
  EXPECT_FALSE(p->cyclic);
  // VarIds a b c x y z u v (declaration order) -> slots a b c, then x z y v u.
  EXPECT_EQ(p->slot, (std::vector<std::uint32_t>{0, 1, 2, 3, 5, 4, 7, 6}));
  EXPECT_EQ(p->inputs, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(p->outputs, (std::vector<std::uint32_t>{7, 6}));
  EXPECT_EQ(p->args, (std::vector<std::uint32_t>{0, 1, 1, 2, 1, 2, 4, 0, 3, 5}));
  ASSERT_EQ(p->runs.size(), 4u);
  const WordOp ops[] = {WordOp::and_, WordOp::or_, WordOp::and_, WordOp::nand};
  const std::uint32_t counts[] = {2, 1, 1, 1}, outs[] = {3, 5, 6, 7}, begins[] = {0, 4, 6, 8};
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(p->runs[r].op, ops[r]) << r;
    EXPECT_EQ(p->runs[r].arity, 2u) << r;
    EXPECT_EQ(p->runs[r].count, counts[r]) << r;
    EXPECT_EQ(p->runs[r].out, outs[r]) << r;
    EXPECT_EQ(p->runs[r].arg_begin, begins[r]) << r;
  }
}

TEST(ParallelProgram, RunsCoverTheNodesInAnEvaluationOrderOfSlots) {
  std::mt19937_64 rng(4);
  for (int round = 0; round < 30; ++round) {
    const std::string text =
        random_text(rng, 1 + rng() % 8, 1 + rng() % 200, rng() % 4, "bit", 1 + rng() % 9);
    const Network net = test::parse_or_fail(text);
    Diagnostics diags;
    const auto p = compile_parallel(net, diags);
    ASSERT_TRUE(p) << diags.to_string();
    std::vector<std::uint32_t> sorted = p->slot;
    std::sort(sorted.begin(), sorted.end());
    for (std::uint32_t v = 0; v < p->var_count; ++v) ASSERT_EQ(sorted[v], v) << text;
    const std::uint32_t sources =
        static_cast<std::uint32_t>(p->inputs.size() + p->registers.size());
    for (std::uint32_t i = 0; i < p->inputs.size(); ++i) EXPECT_EQ(p->inputs[i], i);
    for (std::uint32_t r = 0; r < p->registers.size(); ++r)
      EXPECT_EQ(p->registers[r], p->inputs.size() + r);
    std::size_t i = 0;
    for (std::size_t r = 0; r < p->runs.size(); ++r) {
      const WordRun& run = p->runs[r];
      if (r > 0) {
        EXPECT_TRUE(run.op != p->runs[r - 1].op || run.arity != p->runs[r - 1].arity);
      }
      for (std::uint32_t k = 0; k < run.count; ++k, ++i) {
        const WordInstr& in = p->comb.at(i);
        EXPECT_EQ(in.op, run.op);
        EXPECT_EQ(in.out, sources + i);
        EXPECT_EQ(in.out, run.out + k);
        EXPECT_EQ(in.arg_begin, run.arg_begin + k * run.arity);
        EXPECT_EQ(in.arg_end - in.arg_begin, run.arity);
        for (std::uint32_t a = in.arg_begin; a < in.arg_end; ++a)
          EXPECT_LT(p->args[a], in.out) << text;  // computed before it is read
      }
    }
    EXPECT_EQ(i, p->comb.size()) << text;
  }
}

TEST(ParallelEngine, BinaryRunsEqualTheFourStateProgramOnBinaryVectors) {
  // The same random networks (gates of up to 9 arguments, several frames of 256 patterns) in
  // the bit domain (binary runs) and in verilog4 (the dual-rail program) on 0/1 stimuli: the same
  // outputs vector by vector, equal to the scalar engine's, and the same checksum.
  for (int round = 0; round < 12; ++round) {
    std::mt19937_64 rng(100 + round);
    const int inputs = 1 + static_cast<int>(rng() % 12), nodes = 1 + static_cast<int>(rng() % 300);
    std::mt19937_64 rng_bit = rng, rng_four = rng;
    const Network bit = test::parse_or_fail(random_text(rng_bit, inputs, nodes, 0, "bit", 9));
    const std::string text = random_text(rng_four, inputs, nodes, 0, "verilog4", 9);
    const Network four = test::parse_or_fail(text);
    const std::size_t tacts = 1 + rng() % 1200;
    const Stimulus stim = random_stimulus(bit, tacts, rng);  // codes 0 and 1
    const auto got_bit = parallel_run(bit, stim, tacts, 1);
    const auto got_four = parallel_run(four, stim, tacts, 1);
    ASSERT_TRUE(got_bit.consecutive);
    ASSERT_EQ(got_bit.per_stream.at(0), got_four.per_stream.at(0)) << text;
    ASSERT_EQ(got_bit.per_stream.at(0), scalar_run(bit, stim, 0, tacts)) << text;
    EXPECT_EQ(got_bit.checksums.at(0), got_four.checksums.at(0)) << text;
  }
}

TEST(ParallelEngine, RegistersRunAsIndependentStreams) {
  std::mt19937_64 rng(3);
  for (int round = 0; round < 16; ++round) {
    const bool four = round % 4 == 3;
    const std::string text =
        random_text(rng, 1 + rng() % 5, 2 + rng() % 30, 1 + rng() % 6, four ? "verilog4" : "bit");
    const Network net = test::parse_or_fail(text);
    const std::size_t streams = round < 8 ? 1 + rng() % 70 : 60 + rng() % 200;
    const std::size_t tacts = 1 + rng() % 25;
    const Stimulus stim = random_stimulus(net, streams * tacts, rng);
    const auto got = parallel_run(net, stim, tacts, streams);
    ASSERT_FALSE(got.consecutive);
    for (std::size_t s = 0; s < streams; ++s) {
      const auto want = scalar_run(net, stim, s * tacts, (s + 1) * tacts);
      ASSERT_EQ(got.per_stream.at(s), want) << text << "stream " << s;
      OutputChecksum sum;
      for (const auto& po : want) sum.add(po);
      EXPECT_EQ(got.checksums.at(s), sum.value()) << "stream " << s;
    }
  }
}

TEST(ParallelEngine, BenchCounterStartsAtZero) {
  // A 2-bit counter with enable: q0' = q0 xor en, q1' = q1 xor (q0 and en).
  const Network net = test::parse_or_fail(
      "INPUT(en)\nOUTPUT(q1)\nOUTPUT(q0)\nq0 = DFF(d0)\nq1 = DFF(d1)\nd0 = XOR(q0, en)\n"
      "c = AND(q0, en)\nd1 = XOR(q1, c)\n",
      "bench");
  Stimulus stim = stimulus_of(1, {1, 1, 1, 0, 1, 1});
  const auto got = parallel_run(net, stim, 6, 1);
  EXPECT_EQ(got.per_stream.at(0), (std::vector<std::string>{"00", "01", "10", "11", "11", "00"}));
}

TEST(ParallelEngine, LatchFeedbackIsSweptToAFixedPointAndHolds) {
  // SR latch of NANDs with active-low set s and reset r: q = nand(s, qn), qn = nand(r, q).
  const Network net = test::parse_or_fail(
      "INPUT(s)\nINPUT(r)\nOUTPUT(q)\nOUTPUT(qn)\nq = NAND(s, qn)\nqn = NAND(r, q)\n", "bench");
  Diagnostics diags;
  auto program = compile_parallel(net, diags);
  ASSERT_TRUE(program);
  EXPECT_TRUE(program->cyclic);
  // set, hold, hold, reset, hold, set, hold
  Stimulus stim = stimulus_of(2, {0, 1, 1, 1, 1, 1, 1, 0, 1, 1, 0, 1, 1, 1});
  const auto want = scalar_run(net, stim, 0, 7);
  EXPECT_EQ(want, (std::vector<std::string>{"10", "10", "10", "01", "01", "10", "10"}));
  const auto got = parallel_run(net, stim, 7, 1);
  EXPECT_FALSE(got.consecutive);  // feedback keeps state from tact to tact
  EXPECT_EQ(got.per_stream.at(0), want);
}

TEST(ParallelEngine, RingOscillatorIsReportedNotHidden) {
  const Network net =
      test::parse_or_fail("INPUT(e)\nOUTPUT(a)\na = NAND(e, c)\nb = NOT(a)\nc = NOT(b)\n", "bench");
  Diagnostics diags;
  auto program = compile_parallel(net, diags);
  ASSERT_TRUE(program);
  ParallelEngine engine(net, std::move(*program));
  Stimulus stim = stimulus_of(1, {0, 1});
  ParallelOptions options;
  options.sweep_limit = 50;
  ASSERT_TRUE(engine.load(&stim, 2, options, diags));
  EXPECT_FALSE(engine.run(nullptr, diags));
  ASSERT_TRUE(diags.has_errors());
  EXPECT_EQ(diags.items().back().code, std::string(codes::kOscillation));
  EXPECT_NE(diags.items().back().message.find("tact 1"), std::string::npos)
      << diags.items().back().message;
}

TEST(ParallelEngine, UnsupportedNetworksNameTheFirstVariable) {
  const Network k3 = test::parse_or_fail(
      "domain k5 = 5\ninput a : k5\ninput b\nnode n = not(b)\nnode y : k5 = max(a, a)\n"
      "output y, n\n");
  const auto why = parallel_unsupported(k3);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("input 'a'"), std::string::npos) << *why;
  EXPECT_NE(why->find("5 values"), std::string::npos) << *why;
  const Network table = test::parse_or_fail(
      "input a\nnode y = table(a) {\n 0 : 1\n 1 : 0\n}\nnode z = min(a, y)\noutput z\n");
  const auto why2 = parallel_unsupported(table);
  // A truth table declares no Boolean form (even one that spells out NOT): the first in VarId
  // order is named.
  ASSERT_TRUE(why2);
  EXPECT_EQ(*why2, "node 'y' ('table') computes no Boolean function the parallel engine knows");
  Diagnostics diags;
  EXPECT_FALSE(compile_parallel(table, diags));
  ASSERT_TRUE(diags.has_errors());
  EXPECT_EQ(diags.items()[0].code, std::string(codes::kUnsupported));
  EXPECT_FALSE(parallel_unsupported(test::parse_or_fail("input a\nnode y = not(a)\noutput y\n")));
}

TEST(ParallelEngine, TooShortAStimulusIsAnError) {
  const Network net = test::parse_or_fail("input a\nregister q = buf(a)\noutput q\n");
  Diagnostics diags;
  auto program = compile_parallel(net, diags);
  ASSERT_TRUE(program);
  ParallelEngine engine(net, std::move(*program));
  Stimulus stim = stimulus_of(1, {0, 1, 0});
  ParallelOptions options;
  options.streams = 2;
  EXPECT_FALSE(engine.load(&stim, 2, options, diags));
  EXPECT_EQ(diags.items().at(0).code, std::string(codes::kLimit));
}

}  // namespace
}  // namespace mvl
