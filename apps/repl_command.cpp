// mvlsim repl: an interactive session on one netlist (issue 4, item 2). Lines come from the
// line editor when standard input is a terminal and no --script is given, else from the script
// or from standard input without prompts, so that a script's output is stable. The steps:
// load the netlist, build the trace, load the stimulus, then feed every line to the session.
// Exit code: 1 when the netlist, the trace or the stimulus cannot be used (before any line runs),
// or, from a script or standard input, when a command failed; else 0.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/command.hpp"
#include "apps/output.hpp"
#include "apps/repl_line_editor.hpp"
#include "apps/repl_session.hpp"
#include "engine/iterate/trace.hpp"

namespace mvl::cli {
namespace {

class Repl final : public Command {
 public:
  void setup(CLI::App& app) override {
    add_file_options(app, options_);
    app.add_option("--script", script_, "Run the commands of this file, then end")
        ->type_name("FILE");
    app.add_option("--stimulus", stimulus_, "Load a stimulus file: one line of inputs per tact")
        ->type_name("FILE");
    add_method_option(app, method_);
    add_limit_option(app, iteration_.change_limit,
                     "Changes of one variable within a tact after which it is an oscillation");
  }

  int run(Io& io) override {
    Reporter rep(io, options_.json);
    // 1. The netlist.
    auto net = load_network(options_, rep.diags());
    if (!net || rep.diags().has_errors()) return rep.fail();
    // 2. The trace.
    auto trace = parse_method(method_, *net, rep.diags());
    if (!trace || rep.diags().has_errors()) return rep.fail();
    // 3. The session, with the stimulus loaded.
    ReplSession session(*net, std::move(*trace), iteration_, options_.json, io.out, io.err);
    if (!stimulus_.empty() && !session.load_stimulus(stimulus_, rep.diags())) return rep.fail();
    // 4. The lines.
    if (!script_.empty()) {
      std::ifstream in(script_, std::ios::binary);
      if (!in) {
        rep.diags().error(codes::kFile, SourceLoc{script_}, "cannot open the script");
        return rep.fail();
      }
      return run_stream(session, in, script_);
    }
    if (::isatty(STDIN_FILENO) != 0) return run_terminal(session, *net, io);
    return run_stream(session, std::cin, "<stdin>");
  }

 private:
  static int run_stream(ReplSession& session, std::istream& in, const std::string& name) {
    std::string line;
    std::uint32_t number = 0;
    while (!session.done() && std::getline(in, line)) {
      ++number;
      session.execute(line, fmt::format("{}:{}", name, number), number);
    }
    return session.error_count() == 0 ? kExitOk : kExitError;
  }

  int run_terminal(ReplSession& session, const Network& net, Io& io) const {
    io.out << fmt::format(
        "mvlsim repl: {}: {} inputs, {} nodes, {} registers, {} outputs; help lists the "
        "commands, quit or Ctrl-D ends\n",
        options_.file, net.inputs().size(), net.nodes().size(), net.registers().size(),
        net.outputs().size());
    io.out.flush();
    LineEditor editor(
        "mvl> ",
        [&session](std::string_view before, std::size_t* start) {
          return session.complete(before, start);
        },
        stdin, stdout, stderr);
    if (!editor.ok()) return run_stream(session, std::cin, "<stdin>");
    while (!session.done()) {
      auto line = editor.read_line();
      if (!line) {
        io.out << "\n";
        break;
      }
      session.execute(*line, "", 0);
    }
    return kExitOk;
  }

  NetworkOptions options_;
  std::string script_;
  std::string stimulus_;
  std::string method_ = "event";
  IterationOptions iteration_;
};

const CommandRegistrar<Repl> registrar("repl",
                                       "Interactive session: set inputs, step, watch, break");

}  // namespace
}  // namespace mvl::cli
