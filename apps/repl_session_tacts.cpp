// The tacts of a REPL session (spec "The simulation algorithm"): a tact begins by applying the
// next stimulus line (when one is loaded) to the inputs and settling; it finishes by sampling the
// settled state (the watch list, the VCD, the breakpoints are all evaluated there, so they see
// what `mvlsim run` prints for the tact) and clocking the registers. A tact run by substeps is
// settled at once with its steps recorded, then replayed: the state shown is the start plus the
// changes of the steps revealed so far.
#include <fmt/format.h>

#include "apps/output.hpp"
#include "apps/repl_session.hpp"
#include "engine/waveform/vcd_writer.hpp"
#include "netlists/stimulus_file.hpp"

namespace mvl::cli {
namespace {

constexpr std::size_t kNamesShown = 8;     // evaluated and oscillating nodes named in a line
constexpr std::size_t kChangesShown = 16;  // changed nodes shown in a step's line

std::string plural(std::uint64_t n, const char* word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

std::string failure_text(const Diagnostic& d) {
  std::string s = d.message;
  for (const auto& n : d.notes) s += "; " + n;
  return s;
}

}  // namespace

void ReplSession::begin_tact(bool record) {
  if (stimulus_ && stimulus_next_ < stimulus_->tacts()) {
    auto row = stimulus_->tact(stimulus_next_++);
    for (std::size_t i = 0; i < row.size(); ++i) sim_.set_input(i, row[i]);
  }
  sim_.settle(record);
}

TactOutcome ReplSession::finish_tact(ReplReply& reply, Json& j, bool line, const Condition* until) {
  const IterationResult& r = sim_.last();
  TactOutcome o;
  o.tact = sim_.tact() - 1;
  o.status = r.status;
  j["tact"] = o.tact;
  j["status"] = status_name(r.status);
  j["steps"] = r.steps;
  j["evaluations"] = r.evaluations;
  std::string text = fmt::format("tact {}: ", o.tact);
  switch (r.status) {
    case IterationStatus::solved:
      text += "solved in " + plural(r.steps, "step");
      break;
    case IterationStatus::oscillation:
      text += fmt::format("no solution: {} still changing after {} changes (limit): {}",
                          plural(r.oscillating.size(), "node"), sim_.options().change_limit,
                          short_list(net_, r.oscillating, kNamesShown));
      j["oscillating"] = names_json(net_, r.oscillating);
      break;
    case IterationStatus::failure: {
      Diagnostic d = failure_diagnostic(net_, r, "");
      text += "failure: " + failure_text(d);
      j["failure"] = failure_text(d);
      break;
    }
  }
  // Sample: what the tact settled to, before the clock edge.
  const State& sampled = r.state;
  if (!watch_.empty()) {
    text += "; " + join_values(net_, watch_, sampled);
    j["watch"] = values_json(net_, watch_, sampled);
  }
  if (line || r.status != IterationStatus::solved) reply.line(text);
  if (vcd_) vcd_->sample(o.tact, sampled);
  o.held = until != nullptr && until->holds(sampled);
  for (const auto& b : breaks_)
    if (b.condition.holds(sampled)) o.hit.push_back(b.id);
  if (!o.hit.empty()) j["breakpoints"] = o.hit;
  for (const auto& b : breaks_)
    if (std::find(o.hit.begin(), o.hit.end(), b.id) != o.hit.end())
      reply.line(fmt::format("breakpoint {} at tact {}: {}", b.id, o.tact, b.condition.text(net_)));
  // Clock. A tact whose block refused its arguments has no state to clock from: the registers
  // keep their values.
  if (r.status == IterationStatus::failure) {
    o.clocked = false;
  } else if (!sim_.clock()) {
    o.clocked = false;
    std::string why = failure_text(failure_diagnostic(net_, sim_.last(), ""));
    reply.line(fmt::format("tact {}, clock: failure: {}", o.tact, why));
    j["clock_failure"] = why;
  }
  return o;
}

void ReplSession::start_substeps() {
  begin_tact(true);
  substate_ = sim_.start();
  revealed_ = 0;
  in_tact_ = true;
}

bool ReplSession::reveal_step(ReplReply& reply, Json& sj) {
  const StepRecorder& rec = sim_.recorder();
  if (revealed_ >= rec.size()) return false;
  const std::size_t i = revealed_++;
  const auto changed = rec.changed(i);
  const auto values = rec.values(i);
  for (std::size_t k = 0; k < changed.size(); ++k) substate_[changed[k].index()] = values[k];
  const std::uint64_t tact = sim_.tact() - 1;
  std::string changes;
  for (std::size_t k = 0; k < changed.size() && k < kChangesShown; ++k)
    changes += fmt::format("{}{}={}", k ? " " : "", net_.name(changed[k]),
                           net_.format(changed[k], values[k]));
  if (changed.size() > kChangesShown) changes += fmt::format(" ... ({} in all)", changed.size());
  reply.line(fmt::format("tact {} step {}: evaluated {}; changed {}", tact, rec.number(i),
                         short_list(net_, rec.evaluated(i), kNamesShown),
                         changed.empty() ? "nothing" : changes));
  sj["tact"] = tact;
  sj["step"] = rec.number(i);
  sj["evaluated"] = names_json(net_, rec.evaluated(i));
  Json c = Json::object();
  for (std::size_t k = 0; k < changed.size(); ++k)
    c[net_.name(changed[k])] = net_.format(changed[k], values[k]);
  sj["changed"] = std::move(c);
  return true;
}

TactOutcome ReplSession::finish_substeps(ReplReply& reply, Json& tact_json, bool line,
                                         const Condition* until) {
  in_tact_ = false;
  if (sim_.recorder().truncated())
    reply.line(fmt::format("(the record of this tact stops after {}; the tact is finished)",
                           plural(sim_.recorder().size(), "step")));
  revealed_ = sim_.recorder().size();
  return finish_tact(reply, tact_json, line, until);
}

void ReplSession::reset() {
  sim_.reset();
  in_tact_ = false;
  revealed_ = 0;
  stimulus_next_ = 0;
}

bool ReplSession::load_stimulus(const std::string& path, Diagnostics& diags) {
  auto stim = mvl::load_stimulus(path, net_, diags);
  if (!stim) return false;
  stimulus_ = std::move(*stim);
  stimulus_name_ = path;
  stimulus_next_ = 0;
  return true;
}

std::size_t ReplSession::stimulus_left() const {
  return stimulus_ ? stimulus_->tacts() - stimulus_next_ : 0;
}

void ReplSession::start_vcd(std::unique_ptr<VcdWriter> writer) {
  if (vcd_) vcd_->close();
  vcd_ = std::move(writer);
  sim_.set_step_observer(vcd_->step_observer());
}

bool ReplSession::stop_vcd(std::string* path, bool* good) {
  if (!vcd_) return false;
  vcd_->close();
  *path = vcd_->path();
  *good = vcd_->good();
  sim_.set_step_observer(nullptr);
  vcd_.reset();
  return true;
}

}  // namespace mvl::cli
