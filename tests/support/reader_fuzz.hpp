#pragma once
// The fuzz harness the reader tests share (issue 3, "Bad input"): a deterministic mutator whose
// edits each format chooses (its byte alphabet, words, how much to erase or copy, numbers nudged,
// whole lines moved), and the check every damaged copy must pass: a network exactly when no error
// is reported, every location inside the text, and a network that loads survives a tact.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/network.hpp"
#include "support/rng.hpp"

namespace mvl::test {

// The edits of one format. An edit picks a position, then one of the enabled operations, in
// this order: truncate there; overwrite the byte with any byte; insert a byte of `bytes`; erase
// up to `max_erase` bytes; [overwrite the byte with one of `bytes`]; [nudge the byte by -2..+2];
// [insert one of `words`]; [copy up to `max_copy` bytes from elsewhere]; [two chances to move,
// drop or repeat a whole line].
struct Mutations {
  std::string_view bytes;               // the bytes that matter to the grammar
  std::vector<std::string_view> words;  // longer pieces worth inserting (commands, keywords)
  std::size_t max_edits = 5;            // each copy gets 1 to max_edits edits
  std::size_t max_erase = 12;
  bool overwrite_with_bytes = true;
  bool nudge = false;        // numbers and varint bytes off by a little (AIGER)
  std::size_t max_copy = 0;  // 0: no copying
  bool lines = false;
};

std::string mutate(const std::string& text, Rng& rng, const Mutations& m);

struct FuzzOutcome {
  int ok = 0;
  int failed = 0;
};

// Every diagnostic names `file`, and its line and column lie within the text (a column up to
// one past the end of its line); a diagnostic without a line is not checked further.
void expect_locations_inside(const std::string& text, const Diagnostics& diags,
                             const std::string& file);

// Settles one tact under random bit inputs (0 and 1 are values of every domain) and clocks, with
// a change limit of 50 since a mutation may well make a ring oscillator: the blocks the reader
// built are evaluated, not only constructed.
void simulate_a_tact(const Network& net, Rng& rng);

// Reads `text` as `file` with the reader `format` ("" = by the file's extension) and checks it
// as above, counting the outcome; a network that loads is simulated with `simulate` unless it is
// null. Returns the network.
std::optional<Network> read_checked(const std::string& text, const std::string& file,
                                    std::string_view format, FuzzOutcome& outcome,
                                    Rng* simulate = nullptr);

}  // namespace mvl::test
