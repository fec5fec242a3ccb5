// mvlsim adequacy SUB: adequacy of digital models of analog control systems (issue 5, spec
// adequacy.md). The subcommands register themselves (adequacy_command.hpp); this command builds
// one CLI11 sub-subcommand per entry, adds --json to each, and runs the one chosen.
#include <CLI/CLI.hpp>
#include <algorithm>

#include "apps/adequacy_command.hpp"
#include "apps/command.hpp"

namespace mvl::cli {
namespace {

class Adequacy final : public Command {
 public:
  void setup(CLI::App& app) override {
    app.require_subcommand(1);
    std::vector<const AdequacySubInfo*> infos;
    for (const auto& info : adequacy_subs()) infos.push_back(&info);
    std::sort(infos.begin(), infos.end(),
              [](const AdequacySubInfo* a, const AdequacySubInfo* b) { return a->name < b->name; });
    subs_.reserve(infos.size());
    for (const AdequacySubInfo* info : infos) {
      Entry e;
      e.app = app.add_subcommand(info->name, info->description);
      e.sub = info->make();
      e.json = std::make_unique<bool>(false);
      e.app->add_flag("--json", *e.json, "Print the result as one JSON object");
      e.sub->setup(*e.app);
      subs_.push_back(std::move(e));
    }
  }

  int run(Io& io) override {
    for (auto& e : subs_)
      if (e.app->parsed()) return e.sub->run(*e.json, io);
    return kExitUsage;
  }

 private:
  struct Entry {
    CLI::App* app = nullptr;
    std::unique_ptr<AdequacySub> sub;
    std::unique_ptr<bool> json;
  };
  std::vector<Entry> subs_;
};

const CommandRegistrar<Adequacy> kRegistrar(
    "adequacy",
    "Digital models of analog control systems: K_m of the integration schemes, transfer "
    "functions, model error, standard discretizations, the sine experiment");

}  // namespace
}  // namespace mvl::cli
