// The cycle search of cycle_detect.hpp: its helpers, and its use by IterationRun.
#include "engine/iterate/cycle_detect.hpp"

namespace mvl {

namespace cycle_detail {

std::vector<VarId> changed_since(const std::vector<std::uint32_t>& before,
                                 const std::vector<std::uint32_t>& now) {
  std::vector<VarId> vars;
  for (std::size_t v = 0; v < now.size(); ++v)
    if (now[v] != before[v]) vars.push_back(VarId(static_cast<std::uint32_t>(v)));
  return vars;
}

void settled(IterationResult& r) {
  if (r.status == IterationStatus::failure) return;
  r.status = IterationStatus::solved;
  r.oscillating.clear();
  r.cycle.clear();
}

}  // namespace cycle_detail

namespace {

struct StaticTraceRun {
  IterationRun& run;
  bool at_period_start() const { return run.at_period_start(); }
  bool step() { return run.step(); }
  bool period() { return run.period(); }
  struct Mark {};
  Mark mark() const { return {}; }
  bool same(const Mark&) const { return true; }
};

}  // namespace

void finish_oscillation(IterationRun& run) {
  StaticTraceRun adapter{run};
  find_cycle(adapter, run.result(), run.options().max_cycle);
}

}  // namespace mvl
