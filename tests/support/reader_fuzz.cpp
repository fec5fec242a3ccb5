// The shared reader fuzz harness (see reader_fuzz.hpp). The operations are drawn in a fixed
// order from the enabled ones, so a format's sequence of damaged copies depends only on its seed
// and its Mutations: the thresholds its test asserts stay reproducible.
#include "support/reader_fuzz.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "engine/iterate/trace.hpp"
#include "engine/simulate/simulator.hpp"
#include "netlists/netlist_reader.hpp"

namespace mvl::test {
namespace {

enum class Op { truncate, overwrite, insert_byte, erase, overwrite_byte, nudge, word, copy, line };

std::vector<Op> enabled_ops(const Mutations& m) {
  std::vector<Op> ops{Op::truncate, Op::overwrite, Op::insert_byte, Op::erase};
  if (m.overwrite_with_bytes) ops.push_back(Op::overwrite_byte);
  if (m.nudge) ops.push_back(Op::nudge);
  if (!m.words.empty()) ops.push_back(Op::word);
  if (m.max_copy > 0) ops.push_back(Op::copy);
  if (m.lines) ops.insert(ops.end(), {Op::line, Op::line});
  return ops;
}

// The lines of s, each with its newline (the last one without, when s does not end in one).
std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t nl = s.find('\n', start);
    if (nl == std::string::npos) {
      lines.push_back(s.substr(start));
      break;
    }
    lines.push_back(s.substr(start, nl - start + 1));
    start = nl + 1;
  }
  return lines;
}

void move_a_line(std::string& s, Rng& rng) {
  auto lines = lines_of(s);
  const std::size_t a = rng.below(lines.size()), b = rng.below(lines.size());
  if (rng.below(3) == 0)
    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(a));
  else if (rng.below(2) == 0)
    std::swap(lines[a], lines[b]);
  else
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(a), lines[b]);
  s.clear();
  for (const auto& l : lines) s += l;
}

}  // namespace

std::string mutate(const std::string& text, Rng& rng, const Mutations& m) {
  const std::vector<Op> ops = enabled_ops(m);
  std::string s = text;
  for (std::size_t e = 1 + rng.below(m.max_edits); e > 0; --e) {
    const std::size_t pos = rng.below(s.size() + 1);
    switch (ops[rng.below(ops.size())]) {
      case Op::truncate:
        s.resize(pos);
        break;
      case Op::overwrite:
        if (pos < s.size()) s[pos] = static_cast<char>(rng.below(256));
        break;
      case Op::insert_byte:
        s.insert(pos, 1, m.bytes[rng.below(m.bytes.size())]);
        break;
      case Op::erase:
        s.erase(pos, rng.below(m.max_erase));
        break;
      case Op::overwrite_byte:
        if (pos < s.size()) s[pos] = m.bytes[rng.below(m.bytes.size())];
        break;
      case Op::nudge:
        if (pos < s.size()) s[pos] = static_cast<char>(s[pos] + static_cast<int>(rng.below(5)) - 2);
        break;
      case Op::word:
        s.insert(pos, m.words[rng.below(m.words.size())]);
        break;
      case Op::copy: {
        const std::size_t from = rng.below(s.size() + 1);
        s.insert(pos, s.substr(from, rng.below(m.max_copy)));
        break;
      }
      case Op::line:
        move_a_line(s, rng);
        break;
    }
  }
  return s;
}

void expect_locations_inside(const std::string& text, const Diagnostics& diags,
                             const std::string& file) {
  std::vector<std::size_t> line_length{0};
  for (char c : text) {
    if (c == '\n')
      line_length.push_back(0);
    else
      ++line_length.back();
  }
  for (const Diagnostic& d : diags.items()) {
    EXPECT_EQ(d.loc.file, file) << d.to_string();
    if (d.loc.line == 0) continue;
    EXPECT_LE(d.loc.line, line_length.size()) << d.to_string();
    if (d.loc.line > line_length.size()) continue;
    EXPECT_GE(d.loc.column, 1u) << d.to_string();
    EXPECT_LE(d.loc.column, line_length[d.loc.line - 1] + 1) << d.to_string();
  }
}

void simulate_a_tact(const Network& net, Rng& rng) {
  IterationOptions options;
  options.change_limit = 50;
  Simulator sim(net, Trace::event(net), options);
  std::vector<Value> in(net.inputs().size());
  for (Value& v : in) v = rng.next() & 1;
  sim.settle(in);
  sim.clock();
}

std::optional<Network> read_checked(const std::string& text, const std::string& file,
                                    std::string_view format, FuzzOutcome& outcome, Rng* simulate) {
  Diagnostics diags;
  auto net = parse_netlist(text, file, format, diags);
  if (net) {
    EXPECT_FALSE(diags.has_errors()) << diags.to_string();
    ++outcome.ok;
    if (simulate != nullptr) simulate_a_tact(*net, *simulate);
  } else {
    EXPECT_TRUE(diags.has_errors()) << "failed without an error on:\n" << text;
    ++outcome.failed;
  }
  expect_locations_inside(text, diags, file);
  return net;
}

}  // namespace mvl::test
