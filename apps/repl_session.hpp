#pragma once
// The interpreter of `mvlsim repl`, independent of any terminal: it takes command lines and
// writes to ostreams, so that a script, standard input and the line editor drive the same code.
// It owns what a debugging session has: the tact loop (ReplSimulation), the structure (computed
// on first use), the watch list, the breakpoints, a loaded stimulus, a VCD dump, and the steps of
// a tact being shown one at a time (substep).
//
// The state `print` shows is where the simulation is: after `step`, the nodes as the tact settled
// and the registers already clocked (their values for the next tact); inputs as set for the next
// tact; during substeps, the state after the last step shown.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apps/repl_condition.hpp"
#include "apps/repl_registry.hpp"
#include "apps/repl_simulation.hpp"
#include "engine/network.hpp"
#include "engine/simulate/stimulus.hpp"
#include "engine/structure/structure.hpp"

namespace mvl {
class VcdWriter;
}

namespace mvl::cli {

struct Breakpoint {
  std::uint32_t id = 0;
  Condition condition;
};

// How one tact ended (step, run, the last substep).
struct TactOutcome {
  std::uint64_t tact = 0;
  IterationStatus status = IterationStatus::solved;
  bool clocked = true;             // false: a register refused its arguments at the clock
  std::vector<std::uint32_t> hit;  // breakpoints whose condition held in the settled state
  bool held = false;               // the condition given to finish_tact held there
};

class ReplSession {
 public:
  ReplSession(const Network& net, Trace trace, IterationOptions options, bool json,
              std::ostream& out, std::ostream& err);
  ~ReplSession();
  ReplSession(const ReplSession&) = delete;
  ReplSession& operator=(const ReplSession&) = delete;

  // Runs one line. `where` ("script.repl:3", "" when interactive) prefixes error messages;
  // `line` (0 when interactive) is the "line" key of a JSON error.
  void execute(std::string_view text, const std::string& where, std::uint32_t line);
  bool done() const { return done_; }
  void quit() { done_ = true; }
  std::size_t error_count() const { return errors_; }

  // Tab completion of the word that ends `before_cursor`: commands first, then what the command
  // takes (node names, after NAME= the values of its domain). *word_start is where the word
  // begins in before_cursor.
  std::vector<std::string> complete(std::string_view before_cursor, std::size_t* word_start) const;

  // For the commands ---------------------------------------------------------------------------
  const Network& net() const { return net_; }
  ReplSimulation& sim() { return sim_; }
  bool json() const { return json_; }
  const Structure& structure();
  std::vector<VarId>& watch() { return watch_; }
  std::vector<Breakpoint>& breakpoints() { return breaks_; }
  std::uint32_t next_break_id() { return next_break_++; }
  // The state print shows (see above).
  State view() const;

  // Tacts: begin_tact applies the next stimulus line (if one is loaded and left) and settles;
  // finish_tact samples (watch list, VCD, breakpoints) and clocks, and reports the tact in
  // `reply` (its text line when `line` or when it did not solve) and in `tact_json`.
  void begin_tact(bool record);
  // `until`, when given, is evaluated in the settled state too (TactOutcome::held).
  TactOutcome finish_tact(ReplReply& reply, Json& tact_json, bool line,
                          const Condition* until = nullptr);
  // A tact shown by substeps: started, and how many of its recorded steps are shown.
  bool in_tact() const { return in_tact_; }
  void start_substeps();
  // Shows the next recorded step (a line and a JSON object); false when none is left.
  bool reveal_step(ReplReply& reply, Json& step_json);
  std::size_t steps_left() const { return in_tact_ ? sim_.recorder().size() - revealed_ : 0; }
  // Shows the remaining steps silently and finishes the tact.
  TactOutcome finish_substeps(ReplReply& reply, Json& tact_json, bool line,
                              const Condition* until = nullptr);
  // Back to tact 0 (inputs as set kept, stimulus rewound, substeps dropped).
  void reset();

  // The stimulus file (netlists/FORMAT.md, "Stimulus files"): its lines are applied one per tact
  // by begin_tact. false, with the reader's diagnostics (E012, E001, E010), when it cannot be
  // read; the stimulus loaded before is kept then.
  bool load_stimulus(const std::string& path, Diagnostics& diags);
  bool has_stimulus() const { return stimulus_.has_value(); }
  std::size_t stimulus_left() const;
  const std::string& stimulus_name() const { return stimulus_name_; }

  // The VCD dump: samples every finished tact (with steps: also the iteration steps).
  void start_vcd(std::unique_ptr<VcdWriter> writer);
  // Closes the dump; false when none is open. *path is its file, *good whether every write
  // succeeded.
  bool stop_vcd(std::string* path, bool* good);
  bool vcd_open() const { return vcd_ != nullptr; }

 private:
  void print_reply(const ReplArgs& args, const ReplReply& reply, const std::string& where,
                   std::uint32_t line);

  const Network& net_;
  ReplSimulation sim_;
  bool json_;
  std::ostream& out_;
  std::ostream& err_;
  std::optional<Structure> structure_;
  std::vector<VarId> watch_;
  std::vector<Breakpoint> breaks_;
  std::uint32_t next_break_ = 1;
  std::optional<Stimulus> stimulus_;
  std::string stimulus_name_;
  std::size_t stimulus_next_ = 0;
  std::unique_ptr<VcdWriter> vcd_;
  bool in_tact_ = false;
  std::size_t revealed_ = 0;
  State substate_;  // during substeps: the state after the steps shown
  std::size_t errors_ = 0;
  bool done_ = false;
};

// "a, b, c" of at most `shown` names, then "... (N in all)".
std::string short_list(const Network& net, std::span<const VarId> vars, std::size_t shown);

}  // namespace mvl::cli
