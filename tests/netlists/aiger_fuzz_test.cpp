// Robustness of the AIGER reader on damaged input: the test circuits in both forms (and small EPFL
// files when ../shared is present), cut at every length and mutated byte by byte by a
// deterministic generator. Nothing may crash (CI runs this under ASan+UBSan); a failure always
// carries an error, a success none; every location lies inside the text. Mutations favour the
// bytes that matter to AIGER: digits, spaces, newlines, symbol letters and varint bytes.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "support/reader_fuzz.hpp"
#include "support/test_paths.hpp"

#include "aiger_testing.hpp"

namespace mvl {
namespace {

using test::FuzzOutcome;
using test::Rng;

const char* const kAscii[] = {
    "aag 7 2 0 2 3\n2\n4\n6\n12\n6 13 15\n12 2 4\n14 3 5\ni0 x\ni1 y\no0 s\no1 c\nc\nhalf adder\n",
    "aag 5 2 0 2 3\n2\n4\n10\n6\n6 4 2\n8 5 3\n10 9 7\ni0 x\ni1 y\no0 s\no1 c\nc\nhalf adder\n",
    "aag 1 0 1 2 0\n2 3\n2\n3\n",
    "aag 5 1 1 1 3\n2\n4 10\n4\n6 5 3\n8 4 2\n10 9 7\ni0 en\nl0 q\no0 q\n",
    "aag 3 1 0 4 2\n2\n0\n1\n4\n7\n4 2 1\n6 2 0\n",
    "aag 5 1 4 4 0\n2\n4 2\n6 2 0\n8 2 1\n10 2 10\n4\n6\n8\n10\nl3 u\nc\n",
    "aag 4 3 0 3 1\n2\n4\n6\n2\n8\n8\n8 3 4\ni0 x\ni1 o1\ni2 n8\no0 x\n",
};

struct Sample {
  std::string text;
  std::string file;
};

std::vector<Sample> corpus() {
  std::vector<Sample> samples;
  for (const char* text : kAscii) {
    samples.push_back({text, "fuzz.aag"});
    if (text != kAscii[0])  // the paper's half adder is not in binary order
      samples.push_back({test::encode_binary(text), "fuzz.aig"});
  }
  if (test::has_shared())
    for (const char* name : {"ctrl", "int2float", "router", "cavlc", "dec"})
      samples.push_back(
          {test::slurp_file(test::shared_dir() + "/netlists/epfl/aiger/" + name + ".aig"),
           "fuzz.aig"});
  return samples;
}

// Digits, spaces, newlines, symbol letters and varint bytes; numbers nudged by a little (a header
// count, a literal or a delta off by one or two).
const test::Mutations kMutations{.bytes = "0123456789 \n\n\r\tilocbjfa\x80\xff\x7f\x01",
                                 .words = {},
                                 .max_edits = 4,
                                 .max_erase = 8,
                                 .overwrite_with_bytes = true,
                                 .nudge = true,
                                 .max_copy = 24,
                                 .lines = false};

// A network that loads is simulated for a tact with inputs from a generator of its own, so that
// the mutations stay those the thresholds below were measured with.
void check(const std::string& text, const std::string& file, FuzzOutcome& outcome) {
  Rng inputs{text.size()};
  test::read_checked(text, file, "", outcome, &inputs);
}

TEST(AigerFuzz, EveryTruncationFailsWithAnErrorOrReads) {
  FuzzOutcome outcome;
  for (const Sample& s : corpus()) {
    // Every length of the first 400 bytes, every 3rd up to a little into the symbol table, then
    // every 13th: a cut inside the symbols only drops names, and each such copy builds the
    // whole network.
    const std::size_t dense = s.text.size() - test::decode_aiger(s.text).tail.size() + 64;
    for (std::size_t n = 0; n < s.text.size(); n += n < 400 ? 1 : n < dense ? 3 : 13)
      check(s.text.substr(0, n), s.file, outcome);
  }
  // Cut inside the symbol table or the comments, a file still reads; anywhere before, it fails.
  // Without ../shared the corpus is the project's own files: 116 and 495 when written.
  const bool shared = test::has_shared();
  EXPECT_GT(outcome.ok, shared ? 300 : 100);
  EXPECT_GT(outcome.failed, shared ? 1000 : 450);
}

TEST(AigerFuzz, MutatedFilesNeverCrashAndFailWithAnError) {
  const auto samples = corpus();
  Rng rng{20250101};
  FuzzOutcome outcome;
  for (int i = 0; i < 4000; ++i) {
    const Sample& s = samples[static_cast<std::size_t>(i) % samples.size()];
    check(test::mutate(s.text, rng, kMutations), s.file, outcome);
  }
  EXPECT_GT(outcome.ok, 200);
  EXPECT_GT(outcome.failed, 2000);
}

TEST(AigerFuzz, RandomBytesAfterAHeaderNeverCrash) {
  Rng rng{99};
  FuzzOutcome outcome;
  for (int i = 0; i < 500; ++i) {
    // A consistent header (M = I + L + A, as binary needs), so that the bytes reach the sections.
    const std::size_t in = rng.below(4), latches = rng.below(2) * rng.below(3), out = rng.below(3),
                      ands = rng.below(6);
    std::string text = fmt::format("{} {} {} {} {} {}\n", i % 2 ? "aig" : "aag",
                                   in + latches + ands, in, latches, out, ands);
    const std::size_t n = rng.below(200);
    for (std::size_t k = 0; k < n; ++k) text += static_cast<char>(rng.below(256));
    check(text, "fuzz.aig", outcome);
  }
  EXPECT_GT(outcome.failed, 450);
}

}  // namespace
}  // namespace mvl
