#pragma once
// The pattern-parallel engine's program: a network's equations compiled into a flat list of
// Boolean word operations (Block::bool_form), in an evaluation order of the cut graph, over bit
// planes indexed by slot (one per variable, `slot` below). Plane 0 holds bit 0 of every
// variable's code, plane 1 bit 1, so a binary variable uses plane 0 alone and a 0/1/X/Z variable
// (codes 0 1 2 3) both; one bit of a plane word is one pattern. Built once per network; the
// engine (parallel_engine.hpp) runs it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/ids.hpp"
#include "engine/network.hpp"

namespace mvl {

// One word operation. The binary ops read and write plane 0; the four-state ones (suffix 4) read
// both planes of their arguments (an argument of a 2-valued domain has plane 1 at 0) and write
// both planes of their output, never code 3 (IEEE 1364 gates turn z into x).
enum class WordOp : std::uint8_t {
  buf,
  inv,
  and_,
  nand,
  or_,
  nor,
  xor_,
  xnor,
  buf4,
  inv4,
  and4,
  nand4,
  or4,
  nor4,
  xor4,
  xnor4,
};

struct WordInstr {
  WordOp op;
  std::uint32_t out;        // slot written (for a register's next state: its register index)
  std::uint32_t arg_begin;  // into ParallelProgram::args
  std::uint32_t arg_end;
};

// Consecutive instructions of `comb` with one operation and one arity, writing consecutive
// slots: the engine runs each as one loop without a branch per gate.
struct WordRun {
  WordOp op;
  std::uint32_t arity;
  std::uint32_t count;      // instructions
  std::uint32_t out;        // slot of the first; instruction k writes out + k
  std::uint32_t arg_begin;  // into ParallelProgram::args, arity slots per instruction
};

// Slots: an acyclic network's variables are numbered in evaluation order (inputs, registers,
// then the nodes as `comb` computes them), so that a sweep writes its planes front to back and
// reads mostly what it wrote shortly before; `comb` is by levels (longest path from the inputs
// and registers), each level's instructions grouped by operation and arity into `runs`. A
// network with a cyclic core keeps slot = VarId index and the cut's rank order.
struct ParallelProgram {
  std::uint32_t var_count = 0;
  bool four_state = false;               // some variable has more than 2 values: plane 1 in use
  std::vector<WordInstr> comb;           // node equations, in evaluation order
  std::vector<WordInstr> next;           // register next-state equations; out = register index
  std::vector<WordRun> runs;             // `comb` in runs (acyclic networks; else empty)
  std::vector<std::uint32_t> args;       // slots
  std::vector<std::uint32_t> slot;       // by VarId index
  std::vector<std::uint32_t> inputs;     // slots, declaration order
  std::vector<std::uint32_t> registers;  // slots, declaration order
  std::vector<std::uint32_t> outputs;    // slots, declaration order
  // The network has a cyclic core: `comb` is in the ranks of the feedback cut and one sweep is
  // repeated until nothing changes (a fixed point) in every pattern.
  bool cyclic = false;
  std::uint64_t word_ops_per_sweep() const { return comb.size(); }
};

// Why the parallel engine cannot take the network: the first variable (in VarId order) whose
// domain has more than 4 values or whose equation has no Boolean form of a matching encoding,
// as a message naming it; nullopt when it can.
std::optional<std::string> parallel_unsupported(const Network& net);

// Compiles the network; nullopt with an E011 error (the message of parallel_unsupported) when
// the engine cannot take it.
std::optional<ParallelProgram> compile_parallel(const Network& net, Diagnostics& diags);

}  // namespace mvl
