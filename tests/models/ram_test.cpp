// ram[FILE, DEPTH](addr, data, we) through the Simulator: a synchronous read-first port whose
// words change only at the tact boundary, checked against a plain array model; contents from a
// file; reads of unknown addresses; a write to an unknown address refused at the clock (E030
// through `mvlsim run`, naming the block, the tact, its arguments and the words it may reach).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "engine/simulate/simulator.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

namespace fs = std::filesystem;

class Ram : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mvlsim-ram-test-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::optional<Network> load(const std::string& name, const std::string& text,
                              Diagnostics& diags) {
    return load_netlist(write(name, text), diags);
  }
  Network load_ok(const std::string& name, const std::string& text) {
    Diagnostics diags;
    auto net = load(name, text, diags);
    EXPECT_TRUE(net) << diags.to_string();
    return net ? std::move(*net) : Network{};
  }
  fs::path dir_;
};

constexpr const char* kBinaryRam =
    "domain a4 = word(2)\ndomain byte = word(8)\n"
    "input addr : a4\ninput data : byte\ninput we\n"
    "register q : byte = ram[init.hex](addr, data, we)\noutput q\n";

constexpr const char* kFourStateRam =
    "domain a4 = word4(2)\ndomain nib = word4(4)\n"
    "input addr : a4\ninput data : nib\ninput we : verilog4\n"
    "register q : nib = ram[init.txt, 4](addr, data, we)\noutput q\n";

TEST_F(Ram, WritesAndReadsBackOverTacts) {
  write("init.hex", "0x11\n0x22  # address 1\n");
  const Network net = load_ok("r.mvl", kBinaryRam);
  const VarId q = *net.find("q");
  Simulator sim(net, Trace::event(net));
  // Before the first tact: the file, then 0 (binary words past the end of the file).
  EXPECT_EQ(std::vector<Value>(sim.memory(q).begin(), sim.memory(q).end()),
            (std::vector<Value>{0x11, 0x22, 0, 0}));
  // (addr, data, we) per tact; q holds during tact t the word read at the clock of tact t-1, as
  // it was before that clock's write.
  const std::vector<std::vector<Value>> rows = {{1, 0xaa, 0}, {1, 0x55, 1}, {1, 0, 0}, {0, 0, 0},
                                                {3, 0x07, 1}, {3, 0, 0},    {2, 0, 0}};
  std::vector<Value> seen;
  for (const auto& row : rows) {
    ASSERT_EQ(sim.settle(row).status, IterationStatus::solved);
    seen.push_back(sim.state()[q.index()]);
    ASSERT_TRUE(sim.clock());
  }
  EXPECT_EQ(seen, (std::vector<Value>{0, 0x22, 0x22, 0x55, 0x11, 0, 0x07}));
  EXPECT_EQ(std::vector<Value>(sim.memory(q).begin(), sim.memory(q).end()),
            (std::vector<Value>{0x11, 0x55, 0, 0x07}));
  // reset() brings the file's contents back.
  sim.reset();
  EXPECT_EQ(sim.memory(q)[1], 0x22u);
  EXPECT_EQ(sim.memory(q)[3], 0u);
}

TEST_F(Ram, AgreesWithAnArrayModelOnRandomTacts) {
  write("init.hex", "0x01\n0x02\n0x03\n0x04\n");
  const Network net = load_ok("r.mvl", kBinaryRam);
  const VarId q = *net.find("q");
  Simulator sim(net, Trace::event(net));
  std::vector<Value> mem = {1, 2, 3, 4};
  Value reg = 0;
  std::mt19937 rng(7);
  int writes = 0;
  for (int t = 0; t < 300; ++t) {
    const std::vector<Value> row = {rng() % 4, rng() % 256, rng() % 2};
    ASSERT_EQ(sim.settle(row).status, IterationStatus::solved);
    ASSERT_EQ(sim.state()[q.index()], reg) << "tact " << t;
    ASSERT_TRUE(sim.clock());
    reg = mem[row[0]];
    if (row[2] == 1) mem[row[0]] = row[1], ++writes;
    ASSERT_EQ(std::vector<Value>(sim.memory(q).begin(), sim.memory(q).end()), mem);
  }
  EXPECT_GT(writes, 100);
}

TEST_F(Ram, FourStateContentsStartAtXPastTheFile) {
  write("init.txt", "0101\n1z10\n");
  const Network net = load_ok("r.mvl", kFourStateRam);
  const VarId q = *net.find("q");
  Simulator sim(net, Trace::event(net));
  const Domain& nib = net.domain(q);
  std::vector<std::string> words;
  for (Value w : sim.memory(q)) words.push_back(nib.format(w));
  EXPECT_EQ(words, (std::vector<std::string>{"0101", "1z10", "xxxx", "xxxx"}));
  // The register itself starts at x, as every register of an X-capable domain.
  EXPECT_EQ(nib.format(sim.state()[q.index()]), "xxxx");
}

// The value q takes at the clock for `addr` (no write).
std::string read_at(const Network& net, Simulator& sim, const std::string& addr) {
  const Domain& a = net.domain(*net.find("addr"));
  const VarId q = *net.find("q");
  EXPECT_EQ(sim.settle(std::vector<Value>{*a.parse(addr), 0, 0}).status, IterationStatus::solved);
  EXPECT_TRUE(sim.clock());
  return net.domain(q).format(sim.state()[q.index()]);
}

TEST_F(Ram, AnUnknownAddressReadsWhatItsCandidatesAgreeOn) {
  write("init.txt", "0101\n1z10\n0111\n0100\n");
  const Network net = load_ok("r.mvl", kFourStateRam);
  Simulator sim(net, Trace::event(net));
  EXPECT_EQ(read_at(net, sim, "10"), "0111");
  EXPECT_EQ(read_at(net, sim, "x0"), "01x1");  // words 0 and 2
  EXPECT_EQ(read_at(net, sim, "1z"), "01xx");  // words 2 and 3
  EXPECT_EQ(read_at(net, sim, "xx"), "xxxx");  // word 1 has z in bit 2, x elsewhere disagrees
  EXPECT_EQ(read_at(net, sim, "01"), "1z10");  // z is stored and read back
}

TEST_F(Ram, AWriteToAnUnknownAddressIsRefusedAtTheClock) {
  write("init.txt", "0101\n1z10\n0111\n0100\n");
  const Network net = load_ok("r.mvl", kFourStateRam);
  const VarId q = *net.find("q");
  const Domain& a = net.domain(*net.find("addr"));
  const Domain& nib = net.domain(q);
  Simulator sim(net, Trace::event(net));
  ASSERT_EQ(sim.settle(std::vector<Value>{*a.parse("11"), *nib.parse("0000"), 1}).status,
            IterationStatus::solved);
  ASSERT_TRUE(sim.clock());
  const Value held = sim.state()[q.index()];
  // we = 1 with address 1x: refused, nothing changes.
  ASSERT_EQ(sim.settle(std::vector<Value>{*a.parse("1x"), *nib.parse("1111"), 1}).status,
            IterationStatus::solved);
  EXPECT_FALSE(sim.clock());
  EXPECT_EQ(sim.last().status, IterationStatus::failure);
  EXPECT_EQ(sim.last().failed, q);
  EXPECT_EQ(sim.last().failure,
            "write to the unknown address 1x may name 2 of the 4 words: 2, 3 (holding 0111, "
            "0000)");
  EXPECT_EQ(sim.state()[q.index()], held);
  EXPECT_EQ(nib.format(sim.memory(q)[3]), "0000");
  // An unknown write enable is refused too; we = 0 with an unknown address is a read.
  sim.settle(std::vector<Value>{*a.parse("01"), 0, 2});
  EXPECT_FALSE(sim.clock());
  EXPECT_EQ(sim.last().failure, "the write enable is unknown at address 01 (word 1 holds 1z10)");
  sim.settle(std::vector<Value>{*a.parse("xx"), 0, 0});
  EXPECT_TRUE(sim.clock());
}

TEST_F(Ram, AddressesPastTheLastWord) {
  write("init.txt", "0101\n1z10\n0111\n");
  std::string text = kFourStateRam;
  text.replace(text.find("init.txt, 4"), 11, "init.txt, 3");
  const Network net = load_ok("r.mvl", text);
  const Domain& a = net.domain(*net.find("addr"));
  Simulator sim(net, Trace::event(net));
  EXPECT_EQ(sim.memory(*net.find("q")).size(), 3u);
  EXPECT_EQ(read_at(net, sim, "11"), "xxxx");
  EXPECT_EQ(read_at(net, sim, "1x"), "xxxx");  // word 2 or past the end
  const auto refused = [&](const char* addr) {
    sim.settle(std::vector<Value>{*a.parse(addr), 0, 1});
    EXPECT_FALSE(sim.clock()) << addr;
    return sim.last().failure;
  };
  EXPECT_EQ(refused("11"), "write to address 3, past the last word 2");
  EXPECT_EQ(refused("1x"),
            "write to the unknown address 1x may name 1 of the 3 words: 2 (holding 0111), and "
            "addresses past the last word");
}

TEST_F(Ram, ContentsAndDeclarationErrors) {
  write("bad.txt", "0101\ntop\n");
  write("long.txt", "0\n1\n2\n3\n4\n");
  write("good.txt", "0000\n");
  Diagnostics diags;
  EXPECT_FALSE(load("b.mvl",
                    "domain a4 = word4(2)\ndomain nib = word4(4)\n"
                    "input addr : a4\ninput data : nib\ninput we : verilog4\n"
                    "register q : nib = ram[bad.txt](addr, data, we)\n"
                    "register r : nib = ram[none.txt](addr, data, we)\n"
                    "register s : nib = ram[bad.txt, 5](addr, data, we)\n"
                    "register t : nib = ram[long.txt](addr, data, we)\n"
                    "node u : nib = ram[good.txt, 2](addr, data, we)\n"
                    "register v : a4 = ram[bad.txt](addr, data, we)\n",
                    diags));
  const std::string d = dir_.string();
  EXPECT_EQ(diags.to_string(),
            d + "/bad.txt:2:1: error[E010]: 'top' is not a value of domain 'nib' of ram 'q'\n" + d +
                "/b.mvl:7:24: error[E012]: cannot open the contents '" + d +
                "/none.txt' of ram 'r'\n" + d +
                "/b.mvl:8:33: error[E008]: the depth '5' of ram 's' is not a number of words "
                "from 1 to 4 (its address has 4 values)\n" +
                d + "/long.txt:5:1: error[E008]: ram 't' has 4 words, the file has more\n" + d +
                "/b.mvl:10:16: error[E011]: 'ram' keeps memory, so it is the next-state equation "
                "of a register: write 'register u = ram...'\n" +
                d +
                "/b.mvl:11:19: error[E007]: 'ram' needs data as wide as its output: argument 2 of "
                "'v' has "
                "domain 'nib' (4-bit four-state word), the node has 'a4' (2-bit four-state "
                "word)\n");
}

TEST_F(Ram, RunStopsWithTheModelTheTactItsInputsAndItsState) {
  write("init.txt", "0101\n1z10\n0111\n0100\n");
  const std::string net = write("r.mvl", kFourStateRam);
  const std::string stim = write("r.stim", "10 0000 0\n11 1001 1\n1x 1111 1\n00 0000 0\n");
  auto ok = test::run_mvlsim("run " + net + " --stimulus " +
                             write("ok.stim",
                                   "10 0000 0\n"
                                   "11 1001 1\n"
                                   "11 0000 0\n"
                                   "00 0000 0\n"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.out, "0 xxxx\n1 0111\n2 0100\n3 1001\n");
  auto r = test::run_mvlsim("run " + net + " --stimulus " + stim);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "0 xxxx\n1 0111\n2 0100\n");
  EXPECT_EQ(r.err, net +
                       ":6:10: error[E030]: tact 2, clock: the block 'ram' of 'q' refuses its "
                       "arguments: write to the unknown address 1x may name 2 of the 4 words: 2, 3 "
                       "(holding 0111, 1001)\n  note: arguments: addr=1x, data=1111, we=1\n"
                       "  note: state: q=0100\n");
}

}  // namespace
}  // namespace mvl
