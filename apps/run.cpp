// mvlsim run: tact simulation (spec "The simulation algorithm") of a netlist under a stimulus
// file, one line per tact. Each tact applies its inputs, solves the network by the chosen trace
// (event-driven by default) from the previous tact's state, samples the outputs, then clocks the
// registers. --checksum folds the sampled outputs into the peers' checksum
// (../shared/peers/README.md), so a run can be compared with Icarus Verilog and Verilator.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <map>
#include <ostream>

#include "apps/cli_common.hpp"
#include "apps/command.hpp"
#include "apps/engine_choice.hpp"
#include "apps/output.hpp"
#include "apps/version.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/simulate/output_checksum.hpp"
#include "engine/simulate/output_sampler.hpp"
#include "engine/simulate/simulator.hpp"
#include "engine/simulate/stimulus.hpp"
#include "engine/waveform/vcd_writer.hpp"
#include "netlists/stimulus_file.hpp"

namespace mvl::cli {
namespace {

enum class OnOscillation { stop, x, keep };

class Run final : public Command {
 public:
  void setup(CLI::App& app) override {
    add_file_options(app, options_);
    app.add_option("--stimulus", stimulus_, "Stimulus file: one line of input values per tact")
        ->type_name("FILE");
    app.add_option("--tacts", tacts_,
                   "Tacts to run (default: every stimulus line; needed when there are no inputs)")
        ->check(CLI::NonNegativeNumber)
        ->type_name("N");
    add_method_option(app, method_);
    add_limit_option(app, iteration_.change_limit,
                     "Changes of one variable within a tact after which it is an oscillation");
    app.add_option("--on-oscillation", on_oscillation_,
                   "stop (error), x (put the oscillating nodes at X and go on) or continue")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, OnOscillation>{{"stop", OnOscillation::stop},
                                                 {"x", OnOscillation::x},
                                                 {"continue", OnOscillation::keep}},
            CLI::ignore_case))
        ->type_name("stop|x|continue");
    app.add_flag("--zero-registers", zero_registers_,
                 "Registers without an initial value start at 0 (the first value), not at X");
    app.add_flag("--active-structure", active_structure_,
                 "Recompute the structure of the active graph (ranks, cut) when it changes and "
                 "solve each tact by its ranks");
    app.add_flag("--checksum", checksum_,
                 "Print the peers' output checksum instead of the outputs of every tact");
    app.add_option("--vcd", vcd_file_, "Write a VCD waveform of every input, node and register")
        ->type_name("FILE");
    app.add_flag("--vcd-steps", vcd_.steps,
                 "In the VCD, also the iteration steps inside each tact (one time unit each)");
    app.add_option("--vcd-timescale", vcd_.timescale, "The VCD's $timescale")
        ->type_name("1|10|100 s|ms|us|ns|ps|fs")
        ->capture_default_str();
    app.add_option("--vcd-tact-time", vcd_.tact_time, "VCD time units per tact")
        ->check(CLI::PositiveNumber)
        ->type_name("N")
        ->capture_default_str();
    add_engine_options(app, engine_);
  }

  int run(Io& io) override {
    Reporter rep(io, options_.json);
    // 1. Load the netlist and the stimulus.
    auto net = load_network(options_, rep.diags());
    if (!net || rep.diags().has_errors()) return rep.fail();
    std::optional<Stimulus> stim;
    if (!stimulus_.empty()) {
      stim = load_stimulus(stimulus_, *net, rep.diags());
      if (!stim) return rep.fail();
    } else if (!net->inputs().empty()) {
      rep.diags().error(codes::kMissingInput, {},
                        "the network has inputs: give their values with --stimulus FILE");
      return rep.fail();
    }
    // Without inputs a stimulus line carries nothing, so only --tacts can say how long to run.
    if (net->inputs().empty() && !tacts_) {
      rep.diags().error(codes::kMissingInput, {},
                        "the network has no inputs: give the number of tacts with --tacts N");
      return rep.fail();
    }
    const std::uint64_t tacts =
        tacts_ ? *tacts_ : (stim ? static_cast<std::uint64_t>(stim->tacts()) : 0);
    if (stim && stim->width() != 0 && tacts > stim->tacts()) {
      rep.diags().error(codes::kLimit, {},
                        fmt::format("--tacts {} asks for more tacts than the stimulus has ({})",
                                    tacts, stim->tacts()));
      return rep.fail();
    }
    // The engine (apps/engine_choice.hpp): the parallel one runs the tacts here and returns.
    RunSettings settings{checksum_,
                         zero_registers_,
                         method_ == "event" || method_ == "levelized",
                         iteration_.change_limit,
                         tacts_.has_value(),
                         vcd_file_.empty() ? "" : "--vcd"};
    if (auto done =
            run_with_chosen_engine(engine_, settings, *net, stim ? &*stim : nullptr, tacts, rep))
      return *done;
    if (engine_.passes > 1 && !vcd_file_.empty()) {
      rep.diags().error(codes::kUnsupported, {},
                        "--passes repeats the run for timing and --vcd writes one run: give one");
      return rep.fail();
    }
    // 2. The trace.
    auto trace = parse_method(method_, *net, rep.diags());
    if (!trace || rep.diags().has_errors()) return rep.fail();
    // 3. The waveform, opened before anything is simulated: a file that cannot be written is an
    // error now, not after the run.
    std::unique_ptr<VcdWriter> vcd;
    if (!vcd_file_.empty()) {
      vcd_.scope = std::filesystem::path(options_.file).stem().string();
      if (vcd_.scope.empty()) vcd_.scope = "top";
      vcd_.version = std::string("mvlsim ") + kVersion;
      vcd = VcdWriter::create(vcd_file_, *net, vcd_, rep.diags());
      if (!vcd) return rep.fail();
      iteration_.observer = vcd->step_observer();
    }
    auto sample = [&](std::uint64_t t, const State& state) {
      if (vcd) vcd->sample(t, state);
    };
    // 4. The tact loop: settle, sample, clock. --passes runs it again from reset, for timing only:
    // the results are the first pass's.
    // The loop reads the outputs only (and a waveform's observer turns the sweep off).
    iteration_.defer_internal = true;
    Simulator sim(*net, std::move(*trace), iteration_);
    sim.reset(zero_registers_);
    sim.set_active_structure(active_structure_);
    OutputChecksum sum;
    OutputSampler sampler(*net);
    Json outputs = Json::array();
    std::uint64_t oscillations = 0;
    OutputChecksum later;
    const double loop_start = cpu_seconds();
    for (std::uint64_t pass = 0; pass < engine_.passes; ++pass) {
      const bool first = pass == 0;
      if (!first) sim.reset(zero_registers_);
      OutputChecksum& into = first ? sum : later;
      for (std::uint64_t t = 0; t < tacts; ++t) {
        const IterationResult& r = sim.settle(stim ? stim->tact(t) : std::span<const Value>{});
        if (r.status == IterationStatus::failure) {
          sample(t, r.state);
          rep.add(failure_report(*net, r, fmt::format("tact {}: ", t), Json{{"tact", t}}));
          return rep.fail();
        }
        if (r.status == IterationStatus::oscillation) {
          oscillations += first ? 1 : 0;
          if (!go_on_without_solution(*net, sim, r, t, vcd.get(), rep)) return rep.fail();
        }
        sample(t, sim.state());
        // The sampled outputs (engine/simulate/output_sampler.hpp): names formatted once, the text
        // built in a reused buffer, and no text at all for a checksum of one-character names.
        if (checksum_ && sampler.foldable()) {
          sampler.fold(sim.state(), into);
        } else {
          const std::string& po = sampler.sample(sim.state());
          if (checksum_)
            into.add(po);
          else if (first && rep.json())
            outputs.push_back(po);
          else if (first)
            rep.out() << t << " " << po << "\n";
        }
        if (!sim.clock()) {
          rep.add(failure_report(*net, sim.last(), fmt::format("tact {}, clock: ", t),
                                 Json{{"tact", t}, {"clock", true}}));
          return rep.fail();
        }
      }
    }
    const double loop_cpu = cpu_seconds() - loop_start;
    if (vcd) {
      vcd->close();
      if (!vcd->good()) {
        rep.diags().error(codes::kVcd, SourceLoc{vcd_file_},
                          "cannot write VCD file: a write failed (disk full?)");
        return rep.fail();
      }
    }
    // 5. Report.
    if (rep.json()) {
      Json j;
      j["status"] = "ok";
      j["tacts"] = tacts;
      if (checksum_)
        j["checksum"] = sum.hex();
      else
        j["outputs"] = std::move(outputs);
      j["oscillations"] = oscillations;
      j["steps"] = sim.steps();
      j["evaluations"] = sim.evaluations();
      if (sim.active_structure())
        j["structure_recomputations"] = sim.active_structure()->recomputations();
      j["passes"] = engine_.passes;
      j["sim_cpu_s"] = loop_cpu;
      rep.print(j);
    } else if (checksum_) {
      rep.out() << sum.hex() << "\n";
    }
    return kExitOk;
  }

 private:
  // A tact without a solution, by --on-oscillation: false when the run stops there (the
  // diagnostic is in rep, the waveform has the tact); true to go on, after the nodes were put at
  // X and the tact settled again (x) or with the state the iteration stopped in (continue).
  bool go_on_without_solution(const Network& net, Simulator& sim, const IterationResult& r,
                              std::uint64_t t, VcdWriter* vcd, Reporter& rep) const {
    auto sample = [&](const State& state) {
      if (vcd) vcd->sample(t, state);
    };
    const std::size_t n = r.oscillating.size();
    std::string what = fmt::format(
        "tact {}: no solution: {} node{} still changing after {} changes (limit): {}", t, n,
        n == 1 ? "" : "s", iteration_.change_limit, join_names(net, r.oscillating));
    // x: the oscillating nodes at X, then the tact settled again so that the X reaches the
    // outputs; a tact that still has no solution then is an error too.
    const bool forced = on_oscillation_ == OnOscillation::x && sim.force_unknown(r.oscillating);
    if (forced && sim.resettle().status != IterationStatus::solved) {
      const IterationResult& again = sim.last();
      sample(again.state);
      if (again.status == IterationStatus::failure) {
        rep.add(failure_report(net, again, fmt::format("tact {}: ", t), Json{{"tact", t}}));
        return false;
      }
      rep.add(oscillation_diagnostic(
          net, make_oscillation_report(net, again, iteration_),
          fmt::format("tact {}: no solution even with the oscillating nodes at X: {} still "
                      "changing",
                      t, join_names(net, again.oscillating)),
          Json{{"tact", t}}));
      return false;
    }
    if (on_oscillation_ == OnOscillation::stop ||
        (on_oscillation_ == OnOscillation::x && !forced)) {
      sample(r.state);
      auto d = oscillation_diagnostic(net, make_oscillation_report(net, r, iteration_), what,
                                      Json{{"tact", t}});
      if (on_oscillation_ == OnOscillation::x)
        d.diagnostic.notes.push_back("a domain of these nodes has no X value");
      rep.add(std::move(d));
      return false;
    }
    return true;
  }

  NetworkOptions options_;
  std::string stimulus_;
  std::optional<std::uint64_t> tacts_;
  std::string method_ = "levelized";
  IterationOptions iteration_;
  OnOscillation on_oscillation_ = OnOscillation::stop;
  bool checksum_ = false;
  bool zero_registers_ = false;
  bool active_structure_ = false;
  std::string vcd_file_;
  VcdOptions vcd_;
  EngineRequest engine_;
};

const CommandRegistrar<Run> registrar("run", "Simulate tact by tact under a stimulus file");

}  // namespace
}  // namespace mvl::cli
