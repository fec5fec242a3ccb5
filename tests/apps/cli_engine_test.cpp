// `mvlsim run --engine scalar|parallel|auto` (apps/engine_choice.hpp): the same lines, JSON and
// checksums from both engines; the peer checksums of c432, c6288, s1196 and s5378 on the
// parallel engine (the other circuits are in cli_engine_slow_test.cpp); --streams (stream 0 of a
// 8-block stimulus from gen_stim.py is the peers' own stimulus, so its checksum is the csv's;
// every other stream equals the scalar engine on its block alone); what auto picks; and the
// errors: a network the parallel engine cannot take, --streams with the scalar engine.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "apps/peer_checksums.hpp"
#include "support/test_paths.hpp"

namespace mvl::test {
namespace {

std::string write(const ScratchDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

std::string trimmed(std::string s) {
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

const char* const kAdder =
    "INPUT(a)\nINPUT(b)\nINPUT(c)\nOUTPUT(s)\nOUTPUT(co)\n"
    "t = XOR(a, b)\ns = XOR(t, c)\ng = AND(a, b)\np = AND(t, c)\nco = OR(g, p)\n";

TEST(CliEngine, ParallelPrintsTheScalarLines) {
  ScratchDir dir("engine-lines");
  const auto bench = write(dir, "fa.bench", kAdder);
  std::string stim;
  for (int v = 0; v < 200; ++v)
    stim += std::string{char('0' + (v & 1)), char('0' + ((v >> 1) & 1)),
                        char('0' + ((v * 7 >> 2) & 1))} +
            "\n";
  const auto stim_file = write(dir, "fa.stim", stim);
  const auto scalar = run_mvlsim("run '" + bench + "' --stimulus '" + stim_file + "'");
  const auto parallel =
      run_mvlsim("run '" + bench + "' --stimulus '" + stim_file + "' --engine parallel");
  ASSERT_EQ(scalar.exit_code, 0) << scalar.err;
  ASSERT_EQ(parallel.exit_code, 0) << parallel.err;
  EXPECT_EQ(parallel.out, scalar.out);
  EXPECT_NE(scalar.out.find("\n3 11\n"), std::string::npos);  // a = b = c = 1
  const auto sum_s = run_mvlsim("run '" + bench + "' --stimulus '" + stim_file + "' --checksum");
  const auto sum_p = run_mvlsim("run '" + bench + "' --stimulus '" + stim_file +
                                "' --checksum --engine parallel --json");
  ASSERT_EQ(sum_p.exit_code, 0) << sum_p.err;
  const auto j = nlohmann::json::parse(sum_p.out);
  EXPECT_EQ(j["engine"], "parallel");
  EXPECT_EQ(j["mode"], "consecutive");
  EXPECT_EQ(j["tacts"], 200);
  EXPECT_EQ(j["checksum"], trimmed(sum_s.out));
}

TEST(CliEngine, AutoPicksParallelOnlyWhereTheResultIsTheSame) {
  ScratchDir dir("engine-auto");
  const auto bench = write(dir, "fa.bench", kAdder);
  const auto stim = write(dir, "fa.stim", "101\n011\n");
  const auto a = run_mvlsim("run '" + bench + "' --stimulus '" + stim + "' --engine auto --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["engine"], "parallel");
  // A trace asked for by name is a scalar request.
  const auto m = run_mvlsim("run '" + bench + "' --stimulus '" + stim +
                            "' --engine auto --method ranked --json");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_FALSE(nlohmann::json::parse(m.out).contains("engine"));
  // Feedback: scalar (its iteration diagnostics), with the same answer as parallel here.
  const auto latch =
      write(dir, "sr.bench", "INPUT(s)\nINPUT(r)\nOUTPUT(q)\nq = NAND(s, qn)\nqn = NAND(r, q)\n");
  const auto sr = write(dir, "sr.stim", "01\n11\n10\n11\n");
  const auto l = run_mvlsim("run '" + latch + "' --stimulus '" + sr + "' --engine auto --json");
  ASSERT_EQ(l.exit_code, 0) << l.err;
  EXPECT_FALSE(nlohmann::json::parse(l.out).contains("engine"));
  const auto lp = run_mvlsim("run '" + latch + "' --stimulus '" + sr + "' --engine parallel");
  const auto ls = run_mvlsim("run '" + latch + "' --stimulus '" + sr + "'");
  EXPECT_EQ(lp.out, "0 1\n1 1\n2 0\n3 0\n");
  EXPECT_EQ(lp.out, ls.out);
  // A 5-valued domain: scalar under auto.
  const auto k5 =
      write(dir, "k5.mvl", "domain k5 = 5\ninput a : k5\nnode y : k5 = succ(a)\noutput y\n");
  const auto k5s = write(dir, "k5.stim", "1\n4\n");
  const auto k = run_mvlsim("run '" + k5 + "' --stimulus '" + k5s + "' --engine auto");
  EXPECT_EQ(k.exit_code, 0) << k.err;
  EXPECT_EQ(k.out, "0 2\n1 0\n");
}

TEST(CliEngine, ParallelOnAnUnsupportedNetworkIsAClearError) {
  ScratchDir dir("engine-unsupported");
  const auto k5 = write(dir, "k5.mvl",
                        "domain k5 = 5\ninput b\ninput a : k5\nnode n = not(b)\n"
                        "node y : k5 = succ(a)\noutput y, n\n");
  const auto stim = write(dir, "k5.stim", "0 1\n");
  const auto r = run_mvlsim("run '" + k5 + "' --stimulus '" + stim + "' --engine parallel");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("error[E011]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("input 'a'"), std::string::npos) << r.err;
  const auto s = run_mvlsim("run '" + k5 + "' --stimulus '" + stim + "' --streams 2");
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_NE(s.err.find("--streams"), std::string::npos) << s.err;
  const auto bad = run_mvlsim("run '" + k5 + "' --stimulus '" + stim + "' --engine fast");
  EXPECT_EQ(bad.exit_code, 2);
}

TEST(CliEngine, FourStateInputsGiveTheScalarLines) {
  ScratchDir dir("engine-four");
  const auto mvl = write(dir, "v4.mvl",
                         "input a, b, c : verilog4\nnode x : verilog4 = and(a, b)\n"
                         "node y : verilog4 = xor(x, c)\nnode z : verilog4 = nor(a, c)\n"
                         "node w : verilog4 = not(b)\noutput x, y, z, w, a\n");
  std::string stim;
  const char v[] = "01xz";
  for (int i = 0; i < 64; ++i)
    stim += std::string{v[i & 3], v[(i >> 2) & 3], v[(i >> 4) & 3]} + "\n";
  const auto file = write(dir, "v4.stim", stim);
  const auto s = run_mvlsim("run '" + mvl + "' --stimulus '" + file + "'");
  const auto p = run_mvlsim("run '" + mvl + "' --stimulus '" + file + "' --engine parallel");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(p.out, s.out);
  // line 2: a = x, b = c = 0: and(x, 0) = 0, xor(0, 0) = 0, nor(x, 0) = x, not(0) = 1
  EXPECT_NE(s.out.find("\n2 00x1x\n"), std::string::npos) << s.out;
}

class EnginePeer : public ::testing::TestWithParam<std::string> {};

TEST_P(EnginePeer, ParallelGivesThePeersChecksum) {
  MVL_REQUIRE_SHARED();
  const auto rows = expected_checksums();
  const PeerCircuit* c = find_circuit(rows, GetParam());
  ASSERT_NE(c, nullptr);
  const std::string bench = shared_dir() + "/netlists/" + c->bench;
  ScratchDir dir("engine-" + c->circuit);
  const std::string stim = dir.file("stim.txt");
  ASSERT_EQ(shell("python3 '" + peers_dir() + "/gen_stim.py' '" + bench + "' -n " + c->vectors +
                  " --seed " + c->seed + " -o '" + stim + "'")
                .exit_code,
            0);
  EXPECT_EQ(sha256_of_command_output("cat '" + stim + "'"), c->stimulus_sha256);
  for (const char* engine : {"parallel", "auto"}) {
    const auto r =
        run_mvlsim("run '" + bench + "' --stimulus '" + stim + "' --checksum --engine " + engine);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(trimmed(r.out), c->checksum) << c->circuit << " --engine " << engine;
  }
}

INSTANTIATE_TEST_SUITE_P(Iscas, EnginePeer, ::testing::Values("c432", "c6288", "s1196", "s5378"),
                         [](const auto& info) { return info.param; });

TEST(CliEngine, StreamsEachEqualTheScalarEngineOnTheirBlock) {
  MVL_REQUIRE_SHARED();
  const auto rows = expected_checksums();
  const PeerCircuit* c = find_circuit(rows, "s1196");
  ASSERT_NE(c, nullptr);
  const std::string bench = shared_dir() + "/netlists/" + c->bench;
  ScratchDir dir("engine-streams");
  const int streams = 8, n = std::stoi(c->vectors);
  const std::string stim = dir.file("stim.txt");
  ASSERT_EQ(shell("python3 '" + peers_dir() + "/gen_stim.py' '" + bench + "' -n " +
                  std::to_string(streams * n) + " --seed " + c->seed + " -o '" + stim + "'")
                .exit_code,
            0);
  const auto r =
      run_mvlsim("run '" + bench + "' --stimulus '" + stim +
                 "' --checksum --json --engine parallel --streams " + std::to_string(streams));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["checksums"].size(), static_cast<std::size_t>(streams));
  EXPECT_EQ(j["tacts"], n);
  EXPECT_EQ(j["mode"], "streams");
  EXPECT_EQ(j["checksums"][0], c->checksum);  // block 0 is the peers' stimulus itself
  // Streams 3 and 7 against the scalar engine on their blocks alone.
  for (int s : {3, 7}) {
    const std::string block = dir.file("block" + std::to_string(s) + ".txt");
    ASSERT_EQ(shell("sed -n '" + std::to_string(s * n + 1) + "," + std::to_string((s + 1) * n) +
                    "p' '" + stim + "' > '" + block + "'")
                  .exit_code,
              0);
    const auto scalar = run_mvlsim("run '" + bench + "' --stimulus '" + block + "' --checksum");
    ASSERT_EQ(scalar.exit_code, 0) << scalar.err;
    EXPECT_EQ(j["checksums"][s], trimmed(scalar.out)) << "stream " << s;
  }
  std::set<std::string> distinct(j["checksums"].begin(), j["checksums"].end());
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(streams));
}

}  // namespace
}  // namespace mvl::test
