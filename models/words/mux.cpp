// The multiplexer mux(sel, d0, d1, ...): the data argument numbered by sel (sel = 0 gives d0),
// sel a word or a bit. With a known sel the chosen word passes unchanged, z bits included (so a
// mux with an all-z data argument is a tri-state driver). With x or z bits in sel, the candidates
// are the data arguments whose numbers agree with sel's known bits; as for Verilog's ?: with an
// ambiguous condition (IEEE 1364-2005 5.1.13, Table 5-21), a bit on which all candidates carry the
// same 0 or 1 keeps it and every other bit is x; a candidate number past the last argument makes
// the whole result x. A data word's code is its code in the output (same width; a binary word is
// the four-state word of the same known bits), so nothing is converted on the known path.
#include <fmt/format.h>

#include "engine/block_library.hpp"
#include "engine/domain.hpp"
#include "models/words/word_checks.hpp"

namespace mvl::words {
namespace {

class MuxBlock final : public Block {
 public:
  MuxBlock(WordShape sel, std::vector<WordShape> data, WordShape out)
      : sel_(sel),
        sel_mask_(width_mask(sel.width)),
        data_(std::move(data)),
        out_(out),
        out_mask_(width_mask(out.width)),
        x_(out.four_state ? all_x(out) : 0) {}

  Value eval(std::span<const Value> a) const override {
    const Planes s = split(a[0], sel_);
    const std::uint64_t n = data_.size();
    if (s.unk == 0) return s.val < n ? a[1 + s.val] : x_;
    const Value known = ~s.unk & sel_mask_, base = s.val & known;
    if ((base | (s.unk & sel_mask_)) >= n) return x_;  // the largest candidate is past the end
    Planes first;
    Value agree = out_mask_;
    bool any = false;
    for (std::uint64_t i = 0; i < n; ++i) {
      if ((i & known) != base) continue;
      const Planes p = split(a[1 + i], data_[i]);
      if (!any) {
        first = p;
        any = true;
      }
      agree &= ~p.unk & ~(p.val ^ first.val);
    }
    return join({first.val & agree, ~agree & out_mask_}, out_);
  }

  // The select is always active; a data argument only while it is a candidate (the chosen one,
  // or one agreeing with the select's known bits), and none when the result is x whatever they
  // carry (a select past the last argument).
  bool conditional_args() const override { return true; }
  void active_args(std::span<const Value> a, std::span<std::uint8_t> active) const override {
    const Planes s = split(a[0], sel_);
    const std::uint64_t n = data_.size();
    active[0] = 1;
    const Value known = ~s.unk & sel_mask_, base = s.val & known;
    const bool past = s.unk == 0 ? s.val >= n : (base | (s.unk & sel_mask_)) >= n;
    for (std::uint64_t i = 0; i < n; ++i) active[1 + i] = !past && (i & known) == base;
  }

 private:
  WordShape sel_;
  Value sel_mask_;
  std::vector<WordShape> data_;
  WordShape out_;
  Value out_mask_;
  Value x_;
};

std::string count_text(std::uint32_t sel_width) {
  return sel_width < 20 ? std::to_string(std::uint64_t{1} << sel_width)
                        : fmt::format("2^{}", sel_width);
}

std::unique_ptr<Block> make_mux(const BlockSpec& spec, Diagnostics& diags) {
  if (!require_no_params(spec, diags)) return nullptr;
  std::vector<WordShape> args;
  const bool args_ok = arg_shapes(spec, args, diags);
  const auto out = output_shape(spec, diags);
  if (!args_ok || !out) return nullptr;
  const std::string out_text = "the node has " + describe(*spec.out_domain, *out);
  for (std::size_t i = 1; i < args.size(); ++i)
    if (!require_width(spec, i, args[i], out->width, "data arguments as wide as its output",
                       out_text, diags))
      return nullptr;
  const std::uint32_t s = args[0].width;
  const std::uint64_t n = args.size() - 1;
  const std::string sel_text = describe(*spec.arg_domains[0], args[0]);
  if (s < 64 && n > (std::uint64_t{1} << s)) {
    diags.error(codes::kArity, spec.loc,
                fmt::format("'mux' with a select of domain {} takes at most {} data arguments, "
                            "'{}' gives it {}",
                            sel_text, count_text(s), spec.node, n));
    return nullptr;
  }
  if (!out->four_state && (s >= 64 || n < (std::uint64_t{1} << s))) {
    diags.error(codes::kArity, spec.loc,
                fmt::format("'mux' with a select of domain {} and a binary output needs {} data "
                            "arguments, '{}' gives it {}",
                            sel_text, count_text(s), spec.node, n),
                {"a select past the last data argument gives x, which only a four-state output "
                 "holds"});
    return nullptr;
  }
  if (!require_output_holds(spec, args, *out, 1, diags)) return nullptr;
  WordShape sel = args[0];
  args.erase(args.begin());
  return std::make_unique<MuxBlock>(sel, std::move(args), *out);
}

const BlockRegistrar kMux{{"mux", "mux(sel, d0, d1, ...): d_sel (Verilog ?: merge when sel has x)",
                           3, std::numeric_limits<std::size_t>::max(), &make_mux}};

}  // namespace
}  // namespace mvl::words
