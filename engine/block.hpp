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
