// Flattening of the BLIF model hierarchy (FORMAT.md, "BLIF", "Hierarchy"), in three passes:
//   1. model names are unique (E003); every .subckt names a model (E005) that is not a
//      .blackbox (E011), connects only ports of that model (E004), each at most once (E003);
//   2. a depth-first walk from the top finds recursion (E001, naming the cycle) and sums the size
//      of the flattened network (bounded, E011), before anything is built;
//   3. the top model's ports and elements go to the builder, each .subckt expanded in place with
//      its model's nets renamed: a port becomes the net the instance connects to it, any other
//      net is prefixed with the instance path "inst/". A .names becomes a `cover` node, a .latch
//      a register whose next state is its input (initial value 1 for init 1, else 0). The bit
//      domain has no X, so latches that BLIF leaves open (init 2, 3 or none) start at 0, and
//      one warning names them: the netlist's own X start is not what mvlsim simulates.
#include "netlists/blif/blif_flatten.hpp"

#include <fmt/format.h>

#include <unordered_map>
#include <unordered_set>

namespace mvl::blif {
namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

using PortMap = std::unordered_map<std::string_view, std::string>;

class Flattener {
 public:
  Flattener(const File& file, const std::string& filename, NetworkBuilder& builder,
            Diagnostics& diags)
      : file_(file), filename_(filename), builder_(builder), diags_(diags) {}

  bool run() {
    const std::size_t errors_before = diags_.error_count();
    index_models();
    check_instances();
    if (diags_.error_count() != errors_before || file_.models.empty()) return false;
    color_.assign(file_.models.size(), Color::white);
    size_.assign(file_.models.size(), 0);
    std::vector<std::size_t> path;
    if (!visit(0, path)) return false;
    if (size_[0] > kMaxFlatElements) {
      diags_.error(codes::kUnsupported, loc(file_.models[0].pos),
                   fmt::format("the flattened model '{}' would have more than {} gates and "
                               "latches",
                               file_.models[0].name, kMaxFlatElements));
      return false;
    }
    const Model& top = file_.models[0];
    for (const Net& in : top.inputs)
      builder_.add_input(in.name, builder_.bit_domain(), loc(in.pos));
    expand(0, "", nullptr);
    for (const Net& out : top.outputs) builder_.add_output(out.name, loc(out.pos));
    warn_uninitialized();
    return true;
  }

 private:
  enum class Color : std::uint8_t { white, gray, black };

  SourceLoc loc(Pos p) const { return SourceLoc{filename_, p.line, p.column}; }

  // One warning for every latch that starts at 0 only because the domain bit has no X.
  void warn_uninitialized() {
    if (open_latches_.empty()) return;
    constexpr std::size_t kShown = 8;
    const std::size_t n = open_latches_.size();
    std::string names;
    for (std::size_t i = 0; i < n && i < kShown; ++i)
      names += (i ? ", '" : "'") + open_latches_[i] + "'";
    if (n > kShown) names += fmt::format(", ... ({} in all)", n);
    diags_.add(Diagnostic{
        Severity::warning,
        codes::kUnsupported,
        first_open_latch_,
        fmt::format("{} latch{} start{} at 0: the netlist leaves {} initial value unknown (init 2, "
                    "3 or none), and the domain bit has no X: {}",
                    n, n == 1 ? "" : "es", n == 1 ? "s" : "", n == 1 ? "its" : "their", names),
        {"give the latch an initial value 0 or 1 (.latch IN OUT re clk 0) to silence this"}});
  }

  void index_models() {
    for (std::size_t i = 0; i < file_.models.size(); ++i) {
      const Model& m = file_.models[i];
      if (m.name.empty()) continue;  // an unnamed model cannot be instantiated
      auto [it, fresh] = by_name_.emplace(m.name, i);
      if (!fresh)
        diags_.error(codes::kDuplicate, loc(m.pos),
                     fmt::format("model '{}' is defined twice", m.name),
                     {"first defined at " + loc(file_.models[it->second].pos).to_string()});
    }
  }

  std::string model_list() const {
    std::string s;
    std::size_t shown = 0;
    for (const Model& m : file_.models) {
      if (m.name.empty()) continue;
      if (++shown > 12) return s + ", ...";
      s += (s.empty() ? "" : ", ") + m.name;
    }
    return s;
  }

  std::string port_list(const Model& m) const {
    auto join = [](const std::vector<Net>& nets) {
      std::string s;
      for (std::size_t i = 0; i < nets.size(); ++i) {
        if (i == 12) return s + " ...";
        s += (i ? " " : "") + nets[i].name;
      }
      return s.empty() ? std::string("(none)") : s;
    };
    return fmt::format("its inputs: {}; its outputs: {}", join(m.inputs), join(m.outputs));
  }

  void check_instances() {
    const std::size_t n = file_.models.size();
    ports_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (const Net& p : file_.models[i].inputs) ports_[i].insert(p.name);
      for (const Net& p : file_.models[i].outputs) ports_[i].insert(p.name);
    }
    target_.resize(n);
    instance_names_.resize(n);
    if (n > 0 && file_.models[0].blackbox)
      diags_.error(codes::kUnsupported, loc(file_.models[0].pos),
                   fmt::format("the top model '{}' is a .blackbox: its function is unknown",
                               file_.models[0].name));
    for (std::size_t i = 0; i < n; ++i) {
      const Model& m = file_.models[i];
      std::unordered_map<std::string_view, std::size_t> ordinal;  // per instantiated model
      for (const Subckt& s : m.subckts) {
        std::size_t t = kNone;
        if (auto it = by_name_.find(s.model.name); it != by_name_.end()) t = it->second;
        target_[i].push_back(t);
        // MODEL_k for the k-th instance of MODEL in this model (from 0), unless .cname named it.
        const std::size_t k = ordinal[s.model.name]++;
        instance_names_[i].push_back(!s.instance.empty() ? s.instance
                                                         : fmt::format("{}_{}", s.model.name, k));
        if (t == kNone) {
          diags_.error(codes::kUnknownBlock, loc(s.model.pos),
                       fmt::format("unknown model '{}' in .subckt", s.model.name),
                       {"the models of this file: " + model_list()});
          continue;
        }
        const Model& tm = file_.models[t];
        if (tm.blackbox)
          diags_.error(codes::kUnsupported, loc(s.model.pos),
                       fmt::format("model '{}' is a .blackbox: its function is unknown, so it "
                                   "cannot be simulated",
                                   tm.name));
        std::unordered_map<std::string_view, Pos> connected;
        for (const Connection& c : s.connections) {
          if (!ports_[t].contains(c.formal.name)) {
            diags_.error(
                codes::kUndefined, loc(c.formal.pos),
                fmt::format("'{}' is not an input or output of model '{}'", c.formal.name, tm.name),
                {port_list(tm)});
            continue;
          }
          auto [it, fresh] = connected.emplace(c.formal.name, c.formal.pos);
          if (!fresh)
            diags_.error(
                codes::kDuplicate, loc(c.formal.pos),
                fmt::format("port '{}' of model '{}' is connected twice", c.formal.name, tm.name),
                {"first connected at " + loc(it->second).to_string()});
        }
      }
    }
  }

  // Depth-first from model m: false after reporting recursion or a too deep hierarchy. Sums the
  // flattened size (saturating just above the limit).
  bool visit(std::size_t m, std::vector<std::size_t>& path) {
    color_[m] = Color::gray;
    path.push_back(m);
    const Model& model = file_.models[m];
    std::uint64_t size = model.covers.size() + model.latches.size();
    for (std::size_t j = 0; j < model.subckts.size(); ++j) {
      const std::size_t t = target_[m][j];
      const Subckt& s = model.subckts[j];
      if (color_[t] == Color::gray) {
        std::string cycle;
        bool on = false;
        for (std::size_t p : path) {
          on = on || p == t;
          if (on) cycle += file_.models[p].name + " -> ";
        }
        diags_.error(codes::kSyntax, loc(s.model.pos),
                     fmt::format("model '{}' instantiates itself: {}{}", file_.models[t].name,
                                 cycle, file_.models[t].name),
                     {"a .subckt hierarchy must not be recursive"});
        return false;
      }
      if (color_[t] == Color::white) {
        if (path.size() >= kMaxDepth) {
          diags_.error(codes::kUnsupported, loc(s.model.pos),
                       fmt::format("the .subckt hierarchy is more than {} levels deep", kMaxDepth));
          return false;
        }
        if (!visit(t, path)) return false;
      }
      size = std::min(kMaxFlatElements + 1, size + size_[t]);
    }
    size_[m] = size;
    color_[m] = Color::black;
    path.pop_back();
    return true;
  }

  // Adds the elements of model m, its nets renamed by `ports` (formal -> actual) and `prefix`.
  void expand(std::size_t m, const std::string& prefix, const PortMap* ports) {
    auto resolve = [&](const std::string& name) {
      if (ports) {
        if (auto it = ports->find(name); it != ports->end()) return it->second;
      }
      return prefix + name;
    };
    const Model& model = file_.models[m];
    for (const Element& e : model.order) {
      switch (e.kind) {
        case ElementKind::cover: {
          const Cover& c = model.covers[e.index];
          const std::string value(1, c.value);
          EquationSpec eq;
          eq.kind = "cover";
          eq.params.push_back(BlockParam{value, loc(c.pos)});
          eq.loc = loc(c.pos);
          for (const Net& in : c.inputs) eq.args.push_back(ArgRef{resolve(in.name), loc(in.pos)});
          eq.rows.reserve(c.planes.size());
          for (std::size_t r = 0; r < c.planes.size(); ++r) {
            TableRow row;
            if (!c.inputs.empty()) row.cells.push_back(c.planes[r]);
            row.cells.push_back(value);
            row.loc = loc(c.row_pos[r]);
            eq.rows.push_back(std::move(row));
          }
          builder_.add_node(resolve(c.output.name), builder_.bit_domain(), std::move(eq),
                            loc(c.output.pos));
          break;
        }
        case ElementKind::latch: {
          const Latch& l = model.latches[e.index];
          EquationSpec eq;
          eq.kind = "buf";
          eq.loc = loc(l.pos);
          eq.args.push_back(ArgRef{resolve(l.input.name), loc(l.input.pos)});
          // Init 2 (don't care), 3 (unknown) and none (3 by the BLIF spec) are 0 in the domain
          // bit, which has no X; warn_uninitialized reports them.
          BlockParam init{l.init == '1' ? "1" : "0", loc(l.init ? l.init_pos : l.pos)};
          if (l.init != '0' && l.init != '1') {
            if (open_latches_.empty()) first_open_latch_ = loc(l.pos);
            open_latches_.push_back(resolve(l.output.name));
          }
          builder_.add_register(resolve(l.output.name), builder_.bit_domain(), std::move(eq),
                                std::move(init), loc(l.output.pos));
          break;
        }
        case ElementKind::subckt: {
          const Subckt& s = model.subckts[e.index];
          PortMap child;
          for (const Connection& c : s.connections) child[c.formal.name] = resolve(c.actual.name);
          expand(target_[m][e.index], prefix + instance_names_[m][e.index] + "/", &child);
          break;
        }
      }
    }
  }

  const File& file_;
  const std::string& filename_;
  NetworkBuilder& builder_;
  Diagnostics& diags_;
  std::unordered_map<std::string_view, std::size_t> by_name_;
  std::vector<std::unordered_set<std::string_view>> ports_;  // per model: inputs and outputs
  std::vector<std::vector<std::size_t>> target_;             // per model, per .subckt
  std::vector<std::vector<std::string>> instance_names_;     // per model, per .subckt
  std::vector<Color> color_;
  std::vector<std::uint64_t> size_;
  std::vector<std::string> open_latches_;  // flattened names of latches without init 0 or 1
  SourceLoc first_open_latch_;
};

}  // namespace

bool flatten(const File& file, const std::string& filename, NetworkBuilder& builder,
             Diagnostics& diags) {
  return Flattener(file, filename, builder, diags).run();
}

}  // namespace mvl::blif
