// ram[FILE](addr, data, we), ram[FILE, DEPTH](...): a random-access memory with a synchronous
// read-first port, the next-state block of a register q (Block's memory capability, spec "The
// simulation algorithm": internal state R_i that changes only at the tact boundary):
//   register q : word(8) = ram[init.hex, 16](addr, data, we)
// At each tact boundary q takes the word at addr as it was before the clock (Verilog's
// `if (we) mem[addr] <= data; q <= mem[addr];`), and when we = 1 the word at addr takes data.
// Words start from FILE (the contents format of rom, models/memory/contents_file.hpp); words past
// the end of the file start at x (four-state words) or 0. DEPTH defaults to 2^(address width).
// Reads: an address with x or z bits names every word that agrees with its known bits; a bit on
// which all of them carry the same 0 or 1 keeps it, every other bit is x (as mux does); an
// address past the last word reads all x (binary words: 0). Forbidden combinations (algorithm
// step 3): we unknown, or we = 1 with an unknown address or one past the last word. The clock is
// then refused, naming the words the address may reach and what they hold.
#include <fmt/format.h>

#include <charconv>
#include <memory>

#include "engine/block_library.hpp"
#include "engine/domain.hpp"
#include "models/memory/contents_file.hpp"
#include "models/words/word_checks.hpp"
#include "models/words/word_shape.hpp"

namespace mvl::memory {
namespace {

using words::Planes;
using words::WordShape;

constexpr std::uint32_t kMaxAddressBits = 20;  // 2^20 words at most, as rom
constexpr std::size_t kListed = 8;             // candidate words named in a failure

class Ram final : public Block {
 public:
  Ram(std::vector<Value> init, WordShape addr, WordShape data, WordShape we, WordShape out,
      const Domain& addr_domain, const Domain& out_domain)
      : init_(std::move(init)),
        addr_(addr),
        data_(data),
        we_(we),
        out_(out),
        out_mask_(words::width_mask(out.width)),
        addr_domain_(addr_domain),
        out_domain_(out_domain) {}

  std::size_t memory_words() const override { return init_.size(); }
  void initial_memory(std::span<Value> words) const override {
    std::copy(init_.begin(), init_.end(), words.begin());
  }
  // Without memory of its own (an analysis): the next value from the initial contents.
  Value eval(std::span<const Value> a) const override { return read(a[0], init_); }

  std::optional<std::string> memory_failure(std::span<const Value> a,
                                            std::span<const Value> words) const override {
    const Planes we = words::split(a[2], we_);
    const Planes ad = words::split(a[0], addr_);
    if (we.unk == 0 && we.val == 0) return std::nullopt;
    const std::string at = addr_domain_.format(a[0]);
    if (we.unk != 0) {
      if (ad.unk != 0 || ad.val >= words.size())
        return fmt::format("the write enable is unknown and the address {} {}", at,
                           describe_words(ad, words));
      return fmt::format("the write enable is unknown at address {} (word {} holds {})", at, ad.val,
                         out_domain_.format(words[ad.val]));
    }
    if (ad.unk != 0)
      return fmt::format("write to the unknown address {} {}", at, describe_words(ad, words));
    if (ad.val >= words.size())
      return fmt::format("write to address {}, past the last word {}", ad.val, words.size() - 1);
    return std::nullopt;
  }

  Value clock_memory(std::span<const Value> a, std::span<Value> words) const override {
    const Value q = read(a[0], words);  // read first: the word as it was before this clock
    const Planes we = words::split(a[2], we_), ad = words::split(a[0], addr_);
    // memory_failure refused every other write; the data's code is its code in the output
    // (a binary word is the four-state word of the same bits).
    if (we.unk == 0 && we.val == 1 && ad.unk == 0 && ad.val < words.size())
      words[ad.val] = words::join(words::split(a[1], data_), out_);
    return q;
  }

 private:
  Value unknown_word() const { return out_.four_state ? words::all_x(out_) : 0; }

  // Calls f(address) for each word an address with unknown bits may name, in increasing order.
  template <class F>
  static void for_each_candidate(Planes ad, WordShape shape, F f) {
    const Value unk = ad.unk & words::width_mask(shape.width), base = ad.val & ~unk;
    for (Value s = 0;; s = (s - unk) & unk) {  // every subset of unk, increasing
      f(base | s);
      if (s == unk) break;
    }
  }

  Value read(Value code, std::span<const Value> words) const {
    const Planes ad = words::split(code, addr_);
    if (ad.unk == 0) return ad.val < words.size() ? words[ad.val] : unknown_word();
    const Value unk = ad.unk & words::width_mask(addr_.width);
    if (((ad.val & ~unk) | unk) >= words.size()) return unknown_word();
    Planes first;
    Value agree = out_mask_;
    bool any = false;
    for_each_candidate(ad, addr_, [&](Value i) {
      const Planes p = words::split(words[i], out_);
      if (!any) first = p;
      any = true;
      agree &= ~p.unk & ~(p.val ^ first.val);
    });
    return words::join({first.val & agree, ~agree & out_mask_}, out_);
  }

  // "may name 2 of the 16 words: 4, 6 (holding 0x12, xx)" for a failure: the RAM's state.
  std::string describe_words(Planes ad, std::span<const Value> words) const {
    std::string names, values;
    std::size_t n = 0;
    bool past = false;
    for_each_candidate(ad, addr_, [&](Value i) {
      if (i >= words.size()) {
        past = true;
        return;
      }
      if (n++ >= kListed) return;
      names += (names.empty() ? "" : ", ") + std::to_string(i);
      values += (values.empty() ? "" : ", ") + out_domain_.format(words[i]);
    });
    if (n == 0) return fmt::format("is past the last word {}", words.size() - 1);
    std::string s = fmt::format("may name {} of the {} words: {}{}", n, words.size(), names,
                                n > kListed ? ", ..." : "");
    s += fmt::format(" (holding {}{})", values, n > kListed ? ", ..." : "");
    if (past) s += ", and addresses past the last word";
    return s;
  }

  std::vector<Value> init_;
  WordShape addr_, data_, we_, out_;
  Value out_mask_;
  const Domain& addr_domain_;
  const Domain& out_domain_;
};

std::optional<std::uint64_t> depth_param(const BlockSpec& spec, std::uint64_t max,
                                         Diagnostics& diags) {
  if (spec.params.size() < 2) return max;
  const BlockParam& p = spec.params[1];
  std::uint64_t depth = 0;
  const char* end = p.text.data() + p.text.size();
  const auto [ptr, ec] = std::from_chars(p.text.data(), end, depth);
  if (ec != std::errc{} || ptr != end || depth == 0 || depth > max) {
    diags.error(codes::kBadParameter, p.loc.line ? p.loc : spec.loc,
                fmt::format("the depth '{}' of ram '{}' is not a number of words from 1 to {} "
                            "(its address has {} values)",
                            p.text, spec.node, max, max));
    return std::nullopt;
  }
  return depth;
}

std::unique_ptr<Block> make_ram(const BlockSpec& spec, Diagnostics& diags) {
  if (spec.params.empty() || spec.params.size() > 2) {
    diags.error(codes::kBadParameter, spec.loc,
                fmt::format("'ram' takes 1 or 2 parameters (FILE, DEPTH), '{}' gives it {}",
                            spec.node, spec.params.size()));
    return nullptr;
  }
  std::vector<WordShape> args;
  const bool args_ok = words::arg_shapes(spec, args, diags);
  const auto out = words::output_shape(spec, diags);
  if (!args_ok || !out) return nullptr;
  const std::string out_text = "the node has " + words::describe(*spec.out_domain, *out);
  if (!words::require_width(spec, 1, args[1], out->width, "data as wide as its output", out_text,
                            diags) ||
      !words::require_width(spec, 2, args[2], 1, "a one-bit write enable", "it is a bit", diags))
    return nullptr;
  if (args[0].width > kMaxAddressBits) {
    diags.error(codes::kDomainMismatch, spec.loc,
                fmt::format("the address of ram '{}' has {} bits: at most {}", spec.node,
                            args[0].width, kMaxAddressBits));
    return nullptr;
  }
  // x bits come out of an unknown address, and z bits of data are stored and read back.
  const WordShape read_args[] = {args[0], args[1]};
  if (!words::require_output_holds(spec, read_args, *out, 1, diags)) return nullptr;
  const auto depth = depth_param(spec, std::uint64_t{1} << args[0].width, diags);
  if (!depth) return nullptr;
  auto init = read_contents(spec, *depth, out->four_state ? words::all_x(*out) : 0, "ram", diags);
  if (!init) return nullptr;
  return std::make_unique<Ram>(std::move(*init), args[0], args[1], args[2], *out,
                               *spec.arg_domains[0], *spec.out_domain);
}

const BlockRegistrar kRam{{"ram",
                           "register q = ram[FILE, DEPTH](addr, data, we): RAM, synchronous "
                           "read-first port, contents from FILE",
                           3, 3, &make_ram}};

}  // namespace
}  // namespace mvl::memory
