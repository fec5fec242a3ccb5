// The VCD writer (IEEE 1364-2005 section 18: 18.2 the four-state VCD format; GTKWave's string
// variables for the exact value names). The header is written at create(), so that a file that
// cannot be written is an error before anything is simulated. Values go through a staging area
// by VarId: sample() stages what the state of a time holds, and flush_changes() writes, under one
// #time, exactly the variables whose value differs from the one last written (sorted by VarId,
// so the output is deterministic). With steps, a recorder (the Iterator's StepObserver) keeps the
// changes of each step of the tact being solved, at most tact_time - 1 steps, in flat arrays that
// keep their capacity from tact to tact.
#include "engine/waveform/vcd_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <string_view>

#include "engine/waveform/vcd_scopes.hpp"

namespace mvl {
namespace {

constexpr std::size_t kBufferLimit = 1 << 20;  // bytes buffered before a write

bool valid_timescale(std::string_view t) {
  std::size_t digits = 0;
  while (digits < t.size() && t[digits] >= '0' && t[digits] <= '9') ++digits;
  const std::string_view number = t.substr(0, digits);
  std::string_view unit = t.substr(digits);
  if (!unit.empty() && unit[0] == ' ') unit.remove_prefix(1);
  if (number != "1" && number != "10" && number != "100") return false;
  for (std::string_view u : {"s", "ms", "us", "ns", "ps", "fs"})
    if (unit == u) return true;
  return false;
}

std::string utc_date() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[64];
  std::strftime(text, sizeof text, "%a %b %d %H:%M:%S %Y UTC", &tm);
  return text;
}

}  // namespace

// The changes of every step of the tact being solved: step k (0-based) changed the variables
// vars_[begin_[k] .. begin_[k+1]) to values_[...]. Steps after `cap` are only counted.
class VcdWriter::Recorder final : public StepObserver {
 public:
  explicit Recorder(std::uint64_t cap) : cap_(cap) {}
  void on_step(std::uint64_t, std::span<const VarId>, std::span<const VarId> changed,
               std::span<const Value> state) override {
    if (begin_.size() >= cap_) return;
    begin_.push_back(static_cast<std::uint32_t>(vars_.size()));
    for (VarId v : changed) {
      vars_.push_back(v.index());
      values_.push_back(state[v.index()]);
    }
  }
  std::size_t steps() const { return begin_.size(); }
  std::size_t begin(std::size_t k) const { return k < begin_.size() ? begin_[k] : vars_.size(); }
  std::uint32_t var(std::size_t i) const { return vars_[i]; }
  Value value(std::size_t i) const { return values_[i]; }
  void clear() {
    begin_.clear();
    vars_.clear();
    values_.clear();
  }

 private:
  std::uint64_t cap_;
  std::vector<std::uint32_t> begin_, vars_;
  std::vector<Value> values_;
};

std::unique_ptr<VcdWriter> VcdWriter::create(const std::string& path, const Network& net,
                                             VcdOptions options, Diagnostics& diags) {
  if (!valid_timescale(options.timescale)) {
    diags.error(codes::kVcd, {},
                "bad VCD timescale '" + options.timescale +
                    "': expected 1, 10 or 100 followed by s, ms, us, ns, ps or fs");
    return nullptr;
  }
  if (options.tact_time == 0) {
    diags.error(codes::kVcd, {}, "the VCD time of a tact must be at least 1");
    return nullptr;
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    diags.error(codes::kVcd, SourceLoc{path},
                "cannot write VCD file: " + std::string(std::strerror(errno)));
    return nullptr;
  }
  std::unique_ptr<VcdWriter> w(new VcdWriter(path, file, net, std::move(options)));
  w->write_header();
  w->drain(true);
  if (!w->good()) {
    diags.error(codes::kVcd, SourceLoc{path},
                "cannot write VCD file: " + std::string(std::strerror(errno)));
    return nullptr;
  }
  return w;
}

VcdWriter::VcdWriter(std::string path, std::FILE* file, const Network& net, VcdOptions options)
    : path_(std::move(path)), file_(file), net_(net), options_(std::move(options)) {
  const std::size_t n = net.var_count();
  ids_.resize(n);
  text_ids_.resize(n);
  written_.assign(n, 0);
  staged_.assign(n, 0);
  dirty_.assign(n, 0);
  for (std::size_t d = 0; d < net.domain_count(); ++d)
    encodings_.push_back(
        vcd::encode_domain(net.domain_at(DomainId(static_cast<std::uint32_t>(d)))));
  if (options_.steps) recorder_ = std::make_unique<Recorder>(options_.tact_time - 1);
}

VcdWriter::~VcdWriter() { close(); }

void VcdWriter::write_header() {
  buffer_ += "$date\n\t" + utc_date() + "\n$end\n";
  buffer_ += "$version\n\t" + options_.version + "\n$end\n";
  buffer_ += "$timescale\n\t" + options_.timescale + "\n$end\n";
  vcd::ScopeTree tree(options_.scope);
  std::uint64_t next_id = 0;
  for (std::size_t i = 0; i < net_.var_count(); ++i) {
    const VarId v(static_cast<std::uint32_t>(i));
    const auto& enc = encodings_[net_.domain_id(v).index()];
    const auto parts = vcd::split_name(net_.name(v));
    const std::size_t scope = tree.scope(std::span(parts).first(parts.size() - 1));
    const std::string leaf = vcd::escape_token(parts.back());
    const char* type = net_.is_register(v) ? "reg" : "wire";
    ids_[i] = vcd::identifier(next_id++);
    tree.declare(scope, "$var " + std::string(type) + " " + std::to_string(enc.width) + " " +
                            ids_[i] + " " + tree.take_leaf(scope, leaf) + " $end");
    if (!enc.text) continue;
    text_ids_[i] = vcd::identifier(next_id++);
    tree.declare(scope, "$var string 1 " + text_ids_[i] + " " +
                            tree.take_leaf(scope, leaf + "_value") + " $end");
  }
  tree.write(buffer_);
  buffer_ += "$enddefinitions $end\n";
}

StepObserver* VcdWriter::step_observer() { return recorder_.get(); }

void VcdWriter::stage(std::size_t var, Value v) {
  staged_[var] = v;
  if (dirty_[var]) return;
  dirty_[var] = 1;
  dirty_list_.push_back(static_cast<std::uint32_t>(var));
}

void VcdWriter::sample(std::uint64_t tact, std::span<const Value> state) {
  if (!file_) return;
  std::uint64_t t0 = tact * options_.tact_time;
  if (have_time_ && t0 < last_time_) t0 = last_time_;
  std::size_t steps = 0;
  if (recorder_ && recorder_->steps() > 0) {
    // The tact's start: its inputs and registers are already what `state` holds; its nodes are
    // what the last sample wrote (at the first sample: the first values, as Simulator::reset
    // leaves them).
    const bool first = !dumped_;
    for (std::size_t i = 0; i < net_.var_count(); ++i) {
      const VarId v(static_cast<std::uint32_t>(i));
      if (!net_.is_node(v))
        stage(i, state[i]);
      else if (first)
        stage(i, 0);
    }
    flush_changes(t0);
    steps = recorder_->steps();
    for (std::size_t k = 0; k < steps; ++k) {
      for (std::size_t c = recorder_->begin(k); c < recorder_->begin(k + 1); ++c)
        stage(recorder_->var(c), recorder_->value(c));
      if (k + 1 < steps) flush_changes(t0 + k + 1);
    }
    recorder_->clear();
  }
  // The settled state, with the last step (anything the steps did not show, such as nodes put at
  // X after an oscillation, appears here).
  for (std::size_t i = 0; i < net_.var_count(); ++i)
    if (!dumped_ || dirty_[i] || state[i] != written_[i]) stage(i, state[i]);
  flush_changes(t0 + steps);
  end_time_ = std::max(end_time_, t0 + options_.tact_time);
  drain(false);
}

void VcdWriter::flush_changes(std::uint64_t time) {
  std::sort(dirty_list_.begin(), dirty_list_.end());
  if (!dumped_) {
    write_time(time);
    buffer_ += "$dumpvars\n";
    for (std::uint32_t i : dirty_list_) write_value(i, 0, staged_[i], true);
    buffer_ += "$end\n";
    dumped_ = true;
  } else {
    bool timed = false;
    for (std::uint32_t i : dirty_list_) {
      if (staged_[i] == written_[i]) continue;
      if (!timed) write_time(time);
      timed = true;
      write_value(i, written_[i], staged_[i], false);
    }
  }
  for (std::uint32_t i : dirty_list_) {
    written_[i] = staged_[i];
    dirty_[i] = 0;
  }
  dirty_list_.clear();
}

void VcdWriter::write_time(std::uint64_t time) {
  if (have_time_ && time <= last_time_) return;
  buffer_ += '#';
  buffer_ += std::to_string(time);
  buffer_ += '\n';
  have_time_ = true;
  last_time_ = time;
}

void VcdWriter::write_value(std::size_t var, Value old_value, Value value, bool all) {
  const VarId v(static_cast<std::uint32_t>(var));
  const Domain& domain = net_.domain(v);
  const auto& enc = encodings_[net_.domain_id(v).index()];
  if (enc.kind == vcd::DomainEncoding::Kind::vector) {
    std::string bits = domain.contains(value) ? domain.format(value) : std::string(enc.width, 'x');
    for (char& c : bits)
      if (c != '0' && c != '1' && c != 'z') c = 'x';
    if (enc.width == 1)
      buffer_ += bits;
    else
      buffer_ += 'b' + bits + ' ';
    buffer_ += ids_[var];
    buffer_ += '\n';
    return;
  }
  if (all || enc.scalar_char(old_value) != enc.scalar_char(value)) {
    buffer_ += enc.scalar_char(value);
    buffer_ += ids_[var];
    buffer_ += '\n';
  }
  if (!enc.text) return;
  buffer_ += 's';
  buffer_ += value < enc.names.size() ? enc.names[value] : vcd::escape_token(domain.format(value));
  buffer_ += ' ';
  buffer_ += text_ids_[var];
  buffer_ += '\n';
}

void VcdWriter::drain(bool force) {
  if (!file_ || buffer_.empty() || (!force && buffer_.size() < kBufferLimit)) return;
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) good_ = false;
  buffer_.clear();
}

void VcdWriter::close() {
  if (!file_) return;
  if (dumped_) write_time(end_time_);
  drain(true);
  if (std::fflush(file_) != 0) good_ = false;
  if (std::fclose(file_) != 0) good_ = false;
  file_ = nullptr;
}

}  // namespace mvl
