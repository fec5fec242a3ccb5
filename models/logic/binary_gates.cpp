// The gates buf, not, and, or, nand, nor, xor, xnor of any arity, in two forms.
// Binary (every argument and the output 2-valued, code 0 = false, 1 = true; xor = odd parity,
// xnor = even): one block type with the operation in a switch, a tight loop with no virtual call
// per argument. Over a registered logic system (logic_system.hpp: Kleene, Verilog, IEEE 1164),
// when every argument and the output are domains of the same system: the system's k x k table is
// folded over the arguments (one argument: op(identity, x)), nand/nor/xnor apply the NOT table to
// the and/or/xor fold (as IEEE 1164 defines them), not and buf are k-entry maps. Anything else is
// an E007 naming the systems that are supported.
#include <memory>

#include <fmt/format.h>

#include "engine/block_library.hpp"
#include "engine/domain.hpp"
#include "models/logic/block_checks.hpp"
#include "models/logic/logic_system.hpp"
#include "models/logic/table_blocks.hpp"

namespace mvl::logic {
namespace {

enum class GateOp { buf, inv, and_, or_, nand, nor, xor_, xnor };

BoolOp bool_op(GateOp op) {
  switch (op) {
    case GateOp::buf:
      return BoolOp::buf;
    case GateOp::inv:
      return BoolOp::inv;
    case GateOp::and_:
      return BoolOp::and_;
    case GateOp::or_:
      return BoolOp::or_;
    case GateOp::nand:
      return BoolOp::nand;
    case GateOp::nor:
      return BoolOp::nor;
    case GateOp::xor_:
      return BoolOp::xor_;
    case GateOp::xnor:
      return BoolOp::xnor;
  }
  return BoolOp::none;
}

class BinaryGate final : public Block {
 public:
  explicit BinaryGate(GateOp op) : op_(op) {}
  Value eval(std::span<const Value> a) const override {
    switch (op_) {
      case GateOp::buf:
        return a[0];
      case GateOp::inv:
        return a[0] ^ 1;
      case GateOp::and_:
        return all(a);
      case GateOp::nand:
        return all(a) ^ 1;
      case GateOp::or_:
        return any(a);
      case GateOp::nor:
        return any(a) ^ 1;
      case GateOp::xor_:
        return parity(a);
      case GateOp::xnor:
        return parity(a) ^ 1;
    }
    return 0;
  }
  BoolForm bool_form() const override { return {bool_op(op_), BoolEncoding::binary}; }
  bool shareable() const override { return true; }

 private:
  static Value all(std::span<const Value> a) {
    for (Value v : a)
      if (v == 0) return 0;
    return 1;
  }
  static Value any(std::span<const Value> a) {
    for (Value v : a)
      if (v != 0) return 1;
    return 0;
  }
  static Value parity(std::span<const Value> a) {
    Value p = 0;
    for (Value v : a) p ^= v;
    return p;
  }
  GateOp op_;
};

// Folds a logic system's table over the arguments, left to right, so that two arguments read the
// standard's table itself; one argument is op(identity, x), which normalizes x as the two-argument
// gate does. Negate applies the NOT table to the result. The tables belong to a registered
// system, which lives as long as the program.
template <bool Negate>
class FoldGate final : public Block {
 public:
  FoldGate(const LogicSystem& s, LogicOp op, BoolForm form)
      : form_(form),
        k_(s.size()),
        table_(s.table(op).data()),
        with_identity_(table_ + s.identity(op) * s.size()),
        not_(s.not_table().data()) {}
  Value eval(std::span<const Value> a) const override {
    Value acc = a.size() == 1 ? with_identity_[a[0]] : a[0];
    for (std::size_t i = 1; i < a.size(); ++i) acc = table_[acc * k_ + a[i]];
    if constexpr (Negate) acc = not_[acc];
    return acc;
  }
  BoolForm bool_form() const override { return form_; }
  bool shareable() const override { return true; }

 private:
  BoolForm form_;
  Value k_;
  const std::uint8_t* table_;
  const std::uint8_t* with_identity_;  // the table's row of the identity
  const std::uint8_t* not_;
};

bool all_binary(const BlockSpec& spec) {
  for (const Domain* d : spec.arg_domains)
    if (d->size() != 2) return false;
  return spec.out_domain->size() == 2;
}

// The logic system of the output when every argument is in it too.
const LogicSystem* common_system(const BlockSpec& spec) {
  const LogicSystems& reg = LogicSystems::builtin();
  const LogicSystem* s = reg.find(spec.out_domain);
  if (s == nullptr) return nullptr;
  for (const Domain* d : spec.arg_domains)
    if (reg.find(d) != s) return nullptr;
  return s;
}

std::unique_ptr<Block> system_gate(const LogicSystem& s, GateOp op) {
  // Verilog's tables are the Kleene extension of the Boolean gates with z read as x.
  const BoolForm form =
      s.name() == "verilog4" ? BoolForm{bool_op(op), BoolEncoding::four_state} : BoolForm{};
  switch (op) {
    case GateOp::buf:
      return std::make_unique<MapBlock>(s.buf_table(), form);
    case GateOp::inv:
      return std::make_unique<MapBlock>(s.not_table(), form);
    case GateOp::and_:
      return std::make_unique<FoldGate<false>>(s, LogicOp::and_, form);
    case GateOp::nand:
      return std::make_unique<FoldGate<true>>(s, LogicOp::and_, form);
    case GateOp::or_:
      return std::make_unique<FoldGate<false>>(s, LogicOp::or_, form);
    case GateOp::nor:
      return std::make_unique<FoldGate<true>>(s, LogicOp::or_, form);
    case GateOp::xor_:
      return std::make_unique<FoldGate<false>>(s, LogicOp::xor_, form);
    case GateOp::xnor:
      return std::make_unique<FoldGate<true>>(s, LogicOp::xor_, form);
  }
  return nullptr;
}

// One E007 per domain that keeps the gate from being binary or of one system. When some domain is
// in a logic system (the output's first, else the first argument's), the others are measured
// against that system; otherwise against being 2-valued.
void report_domains(const BlockSpec& spec, Diagnostics& diags) {
  const LogicSystems& reg = LogicSystems::builtin();
  const std::string needs =
      fmt::format("'{}' needs 2-valued domains or the domains of one logic system ({})", spec.kind,
                  reg.describe());
  const std::string node = fmt::format("node '{}'", spec.node);
  auto arg = [&](std::size_t i) { return fmt::format("argument {} of '{}'", i + 1, spec.node); };
  const LogicSystem* ref = reg.find(spec.out_domain);
  std::string ref_what = node;
  const Domain* ref_domain = spec.out_domain;
  for (std::size_t i = 0; ref == nullptr && i < spec.arg_domains.size(); ++i)
    if ((ref = reg.find(spec.arg_domains[i])) != nullptr) {
      ref_what = arg(i);
      ref_domain = spec.arg_domains[i];
    }
  auto check = [&](const std::string& what, const Domain& d) {
    if (ref == nullptr && d.size() != 2)
      diags.error(codes::kDomainMismatch, spec.loc,
                  fmt::format("{}, but {} has domain '{}' with {} values", needs, what, d.name(),
                              d.size()));
    else if (ref != nullptr && reg.find(&d) != ref)
      diags.error(codes::kDomainMismatch, spec.loc,
                  fmt::format("{}, but {} has domain '{}' and {} has domain '{}' of logic system "
                              "'{}'",
                              needs, what, d.name(), ref_what, ref_domain->name(), ref->name()));
  };
  check(node, *spec.out_domain);
  for (std::size_t i = 0; i < spec.arg_domains.size(); ++i) check(arg(i), *spec.arg_domains[i]);
}

BlockKind gate(const char* name, const char* summary, GateOp op, std::size_t max_arity) {
  return BlockKind{name, summary, 1, max_arity,
                   [op](const BlockSpec& spec, Diagnostics& diags) -> std::unique_ptr<Block> {
                     if (!require_params(spec, 0, diags)) return nullptr;
                     if (all_binary(spec)) return std::make_unique<BinaryGate>(op);
                     if (const LogicSystem* s = common_system(spec)) return system_gate(*s, op);
                     report_domains(spec, diags);
                     return nullptr;
                   }};
}

constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();

// Summaries name the binary meaning; on a logic system each follows that system's tables.
const BlockRegistrar kBuf{gate("buf", "buffer: x (binary or a logic system)", GateOp::buf, 1)};
const BlockRegistrar kNot{
    gate("not", "inverter: NOT x (binary or a logic system)", GateOp::inv, 1)};
const BlockRegistrar kAnd{
    gate("and", "AND of any arity (binary or a logic system)", GateOp::and_, kAny)};
const BlockRegistrar kOr{
    gate("or", "OR of any arity (binary or a logic system)", GateOp::or_, kAny)};
const BlockRegistrar kNand{
    gate("nand", "NOT AND of any arity (binary or a logic system)", GateOp::nand, kAny)};
const BlockRegistrar kNor{
    gate("nor", "NOT OR of any arity (binary or a logic system)", GateOp::nor, kAny)};
const BlockRegistrar kXor{
    gate("xor", "XOR of any arity: odd parity when binary", GateOp::xor_, kAny)};
const BlockRegistrar kXnor{
    gate("xnor", "XNOR of any arity: even parity when binary", GateOp::xnor, kAny)};

}  // namespace
}  // namespace mvl::logic
