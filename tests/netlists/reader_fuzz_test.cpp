// Robustness of the native and bench readers on damaged input: the example netlists (and
// c17/c432 when ../shared is present), truncated and byte-mutated by the shared deterministic
// harness (support/reader_fuzz), go through both readers. Neither may crash (CI runs this under
// ASan+UBSan); a failure always carries an error, a success none; every location points into the
// text (line and column within it); and a network that loads is simulated for a tact.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/reader_fuzz.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using test::FuzzOutcome;
using test::Rng;

std::vector<std::string> corpus() {
  std::vector<std::string> texts;
  for (const char* f : {"paper/fig1.bench", "paper/fig1.mvl", "paper/system10.bench",
                        "paper/system10.mvl", "mvl/window3.mvl"})
    texts.push_back(test::slurp_file(test::example(f)));
  // The resolution clauses of the native format, in each form.
  texts.push_back(
      "domain b3 = {0, 1, z} resolve strict\ndomain v = {0, 1, x, z} resolve wire\n"
      "domain t = {lo, hi, off} resolve {\n  off - : lo; lo lo : lo\n  hi hi : hi\n}\n"
      "input a, e : bit\nnode y : b3 = table(a, e) { - 0 : z; 0 1 : 0; 1 1 : 1 }\n"
      "node y : b3 = table(a) { - : z }\noutput y\n");
  if (test::has_shared())
    for (const char* f : {"iscas85/c17.bench", "iscas85/c432.bench"})
      texts.push_back(test::slurp_file(test::shared_dir() + "/netlists/" + f));
  return texts;
}

// Bytes that matter to the grammars, so that mutations reach deep into the parsers.
const test::Mutations kMutations{.bytes = "(){}[],;:=-#\n\r\t 01abX$.",
                                 .words = {},
                                 .max_edits = 6,
                                 .max_erase = 12,
                                 .overwrite_with_bytes = true,
                                 .nudge = false,
                                 .max_copy = 40,
                                 .lines = false};

TEST(ReaderFuzz, MutatedNetlistsNeverCrashAndFailWithAnError) {
  const auto texts = corpus();
  Rng rng{20240611}, inputs{3};
  FuzzOutcome native, bench;
  for (int i = 0; i < 2000; ++i) {
    const std::string text =
        test::mutate(texts[static_cast<std::size_t>(i) % texts.size()], rng, kMutations);
    test::read_checked(text, "fuzz.mvl", "native", native, &inputs);
    test::read_checked(text, "fuzz.bench", "bench", bench, &inputs);
  }
  // The mutations are mild enough that some copies still read and severe enough that most fail
  // (with or without ../shared's files in the corpus).
  EXPECT_GT(native.ok, 20);
  EXPECT_GT(bench.ok, 20);
  EXPECT_GT(native.failed, 800);
  EXPECT_GT(bench.failed, 800);
}

TEST(ReaderFuzz, RandomBytesNeverCrash) {
  Rng rng{7};
  FuzzOutcome native, bench;
  for (int i = 0; i < 300; ++i) {
    std::string text(rng.below(400), '\0');
    for (char& c : text) c = static_cast<char>(rng.below(256));
    test::read_checked(text, "fuzz.mvl", "native", native);
    test::read_checked(text, "fuzz.bench", "bench", bench);
  }
  EXPECT_GT(native.failed, 250);
  EXPECT_GT(bench.failed, 250);
}

}  // namespace
}  // namespace mvl
