// Robustness of the BLIF reader on damaged input: the example files of netlists/examples/blif
// (and three small EPFL circuits when ../shared is present), cut at every byte, byte-mutated and
// line-shuffled by a deterministic generator. The reader may never crash (CI runs this under
// ASan+UBSan); a failure always carries an error and a success none; every location points into
// the text; and a network that loads is simulated for a tact and a clock, so that the blocks it
// built (covers of any width, registers) are exercised too.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "blif_testing.hpp"
#include "support/reader_fuzz.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using blif_test::Rng;
using blif_test::slurp;

std::vector<std::string> corpus() {
  std::vector<std::string> texts;
  for (const char* f : {"adder2.blif", "covers.blif", "latches.blif", "sr_latch.blif"})
    texts.push_back(slurp(blif_test::example_path(f)));
  // Every command and a wide cover, inline.
  texts.push_back(
      ".model top\n.inputs a b c d e f g h i j k l m n o p q r\n.outputs y z w\n"
      ".names a b c d e f g h i j k l m n o p q r y\n1-1-1-1-1-1-1-1-1- 1\n------------------ 1\n"
      ".latch y z re clk 2\n.subckt s x=a w=w\n.cname inst\n.exdc\n.names a y\n1 1\n.end\n"
      ".model s\n.inputs x\n.outputs w\n.names x w\n0 1\n.default_input_arrival 0 0\n.end\n");
  if (test::has_shared())
    for (const char* f : {"ctrl", "int2float", "router"})
      texts.push_back(slurp(blif_test::epfl_blif_dir() + "/" + f + ".blif"));
  return texts;
}

// Bytes and words that matter to the grammar, so that mutations reach deep into the parser; whole
// lines are moved, dropped and repeated too.
const test::Mutations kMutations{
    .bytes = ".\\\n\r\t #-01=23ab",
    .words = {".names", ".latch", ".subckt", ".model", ".end", ".inputs", ".outputs", ".exdc",
              ".cname", ".blackbox", ".gate", " re ", "=", "\\\n", "11 1\n", "0 0\n", "- 1\n"},
    .max_edits = 5,
    .max_erase = 12,
    .overwrite_with_bytes = false,
    .nudge = false,
    .max_copy = 60,
    .lines = true};

void check(const std::string& text, Rng& rng, test::FuzzOutcome& outcome) {
  test::read_checked(text, "fuzz.blif", "blif", outcome, &rng);
}

TEST(BlifFuzz, EveryPrefixOfTheExamplesReadsOrFailsWithAnError) {
  Rng rng{1};
  test::FuzzOutcome outcome;
  for (const char* f : {"adder2.blif", "latches.blif"}) {
    const std::string text = slurp(blif_test::example_path(f));
    for (std::size_t n = 0; n <= text.size(); ++n) check(text.substr(0, n), rng, outcome);
  }
  // Cuts after a complete model read; cuts inside a port list or before a used model fail.
  EXPECT_GT(outcome.ok, 40);  // 61 and 1156 when written
  EXPECT_GT(outcome.failed, 1000);
}

TEST(BlifFuzz, MutatedFilesNeverCrashAndFailWithAnError) {
  const auto texts = corpus();
  Rng rng{20240612};
  test::FuzzOutcome outcome;
  for (int i = 0; i < 3000; ++i)
    check(test::mutate(texts[static_cast<std::size_t>(i) % texts.size()], rng, kMutations), rng,
          outcome);
  // Mild enough that some copies still read, severe enough that most fail.
  EXPECT_GT(outcome.ok, 100);  // 312 and 2688 with ../shared when written
  EXPECT_GT(outcome.failed, 1500);
}

TEST(BlifFuzz, RandomBytesNeverCrash) {
  Rng rng{7};
  test::FuzzOutcome outcome;
  for (int i = 0; i < 500; ++i) {
    std::string text(rng.below(400), '\0');
    for (char& c : text) c = static_cast<char>(rng.below(256));
    check(text, rng, outcome);
  }
  EXPECT_GT(outcome.failed, 450);
}

}  // namespace
}  // namespace mvl
