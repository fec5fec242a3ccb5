#pragma once
// What a node's equation calls: a block model, a program f(args) -> value. Blocks are pure: they
// read their arguments and return the output; the engine owns commit and scheduling.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/value.hpp"

namespace mvl {

class Domain;

// Fast evaluators (compiled tables, bit-parallel words) need no virtual call for a block that
// computes a plain Boolean function. The engine knows these functions, not the gates: a model
// says which one it computes and over which encoding of its domains.
enum class BoolOp : std::uint8_t { none, buf, inv, and_, nand, or_, nor, xor_, xnor };
enum class BoolEncoding : std::uint8_t {
  binary,      // every domain 2-valued, code 0 = false, 1 = true; xor = odd parity
  four_state,  // codes 0 false, 1 true, 2 unknown, 3 high impedance read as unknown: the Kleene
               // extension of the function (IEEE 1364 gate tables); the result is never 3
};
struct BoolForm {
  BoolOp op = BoolOp::none;
  BoolEncoding encoding = BoolEncoding::binary;
};

class Block {
 public:
  virtual ~Block() = default;
  // args[i] is a code of the block's i-th argument domain; the result is a code of its output
  // domain.
  virtual Value eval(std::span<const Value> args) const = 0;
  // A block that may refuse some arguments (a forbidden input combination, spec algorithm step 3;
  // a conflict of a node's drivers, step 5) says so here, and the engine then asks failure()
  // after each of its evaluations. Other blocks cost nothing.
  virtual bool may_fail() const { return false; }
  // Why these arguments are not allowed ("S and R both 1"), or nullopt when they are.
  virtual std::optional<std::string> failure(std::span<const Value> args) const {
    return std::nullopt;
  }
  // The Boolean function this block computes, when it is one (op none otherwise).
  virtual BoolForm bool_form() const { return {}; }
  // The block depends on nothing but its kind, parameters and argument and output domains (not on
  // table rows, files or the node), so the builder gives one object to every node with the same:
  // a million gates of a few kinds hold a few blocks.
  virtual bool shareable() const { return false; }

  // Memory: internal state R_i beyond one value (a RAM's words), spec "The simulation
  // algorithm". Only the next-state equation of a register may have memory (the builder checks
  // it). The simulator owns the words: it fills them with initial_memory() at reset and changes
  // them only at the tact boundary, through clock_memory(), which also gives the register its
  // next value (a synchronous read port: within a tact the register and the words are fixed, so
  // the iteration never sees the words). A user of the network that keeps no memory (analyses,
  // other engines) gets eval(), which must compute the next value from the initial contents.
  virtual std::size_t memory_words() const { return 0; }
  virtual void initial_memory(std::span<Value> /*words*/) const {}
  // At the tact boundary, from the settled arguments and the words: why this clock is refused (a
  // forbidden combination: a write to an unknown address), or nullopt. Checked for every memory
  // before anything changes.
  virtual std::optional<std::string> memory_failure(std::span<const Value> /*args*/,
                                                    std::span<const Value> /*words*/) const {
    return std::nullopt;
  }
  // At the tact boundary, once every check passed: updates the words and returns the register's
  // next value.
  virtual Value clock_memory(std::span<const Value> args, std::span<Value> /*words*/) const {
    return eval(args);
  }

  // Activity (spec "Choice of method", point 3): the arguments the output depends on for these
  // argument values. active[i] = 0 says that, with the other arguments as they are, no value of
  // argument i changes the output (the data of a disabled tri-state driver, the unselected data
  // of a multiplexer), so the edge from it is not in the active structural graph of this state.
  // A block that may say 0 returns true from conditional_args(); others are always all-active
  // and cost nothing.
  virtual bool conditional_args() const { return false; }
  virtual void active_args(std::span<const Value> args, std::span<std::uint8_t> active) const {
    for (std::size_t i = 0; i < args.size() && i < active.size(); ++i) active[i] = 1;
  }
};

// A parameter as written in the netlist (a number, a value name); the factory interprets it.
struct BlockParam {
  std::string text;
  SourceLoc loc;
};

// One row of a truth table: one cell per argument, then the output. A cell "-" matches any value.
struct TableRow {
  std::vector<std::string> cells;
  SourceLoc loc;
};

// Everything a factory needs to build a block for one node.
struct BlockSpec {
  std::string kind;
  std::vector<BlockParam> params;
  std::vector<TableRow> rows;
  std::vector<const Domain*> arg_domains;
  const Domain* out_domain = nullptr;
  std::string node;  // the node being defined, for messages
  SourceLoc loc;
};

}  // namespace mvl
