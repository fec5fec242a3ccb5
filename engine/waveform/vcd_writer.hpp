#pragma once
// A VCD (value change dump, IEEE 1364-2005 section 18) of a simulation, for GTKWave and every
// other waveform viewer. One $var per input, node and register (registers as `reg`), in scopes
// from the hierarchy of their names (vcd_scopes.hpp), each domain mapped onto 0/1/x/z wires plus,
// where that loses information, a GTKWave string variable with the exact value name
// (vcd_encoding.hpp has the table). Tact t is written at time t * tact_time; only changes are
// written, the first sample as $dumpvars.
//
// With VcdOptions::steps the iteration steps of each tact are written too, as the quasi-timing
// diagram of the spec's event-driven iteration: the tact's start (its inputs and registers, the
// nodes as the previous tact left them) at t * tact_time, step k of the tact's iteration at
// t * tact_time + k, and the settled state with the last step. Steps beyond tact_time - 1 fold into
// the last time unit of the tact, so the settled state is always written before the next tact.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/iterate/iterator.hpp"
#include "engine/network.hpp"
#include "engine/value.hpp"
#include "engine/waveform/vcd_encoding.hpp"

namespace mvl {

struct VcdOptions {
  std::string timescale = "1ns";   // 1, 10 or 100 followed by s, ms, us, ns, ps or fs
  std::uint64_t tact_time = 100;   // time units per tact (at least 1)
  bool steps = false;              // also write the iteration steps inside each tact, as times
                                   // between tact starts (the quasi-timing diagram)
  std::string scope = "top";       // the name of the top $scope
  std::string version = "mvlsim";  // the $version text
};

class VcdWriter {
 public:
  // Writes the header ($date, $version, $timescale, $scope per hierarchy level, $var for every
  // input, node and register); $dumpvars comes with the first sample. nullptr plus an error
  // diagnostic E040 when the file cannot be opened or an option is malformed.
  static std::unique_ptr<VcdWriter> create(const std::string& path, const Network& net,
                                           VcdOptions options, Diagnostics& diags);
  ~VcdWriter();
  VcdWriter(const VcdWriter&) = delete;
  VcdWriter& operator=(const VcdWriter&) = delete;

  // For options.steps: pass this in IterationOptions::observer (it records the sub-steps of the
  // tact being solved, written at the next sample()). nullptr without options.steps.
  StepObserver* step_observer();
  // The settled state of tact `tact` (every variable, by VarId): only values that changed since
  // the last sample are written. A tact whose time lies before what was already written is
  // written at the last time written (times never go back).
  void sample(std::uint64_t tact, std::span<const Value> state);
  // Writes the end time (the end of the last tact sampled), flushes and closes; the destructor
  // closes too. Idempotent.
  void close();
  // Every write and the close so far succeeded (else the file is incomplete).
  bool good() const { return good_; }
  const std::string& path() const { return path_; }

 private:
  class Recorder;
  VcdWriter(std::string path, std::FILE* file, const Network& net, VcdOptions options);
  void write_header();
  void stage(std::size_t var, Value v);
  void flush_changes(std::uint64_t time);
  void write_value(std::size_t var, Value old_value, Value value, bool all);
  void write_time(std::uint64_t time);
  void drain(bool force);

  std::string path_;
  std::FILE* file_;
  const Network& net_;
  VcdOptions options_;
  bool good_ = true;
  std::string buffer_;
  // By DomainId.
  std::vector<vcd::DomainEncoding> encodings_;
  // By VarId: the identifier codes of the wire and of the companion string ("" when none).
  std::vector<std::string> ids_, text_ids_;
  // By VarId: the value last written, the value staged for the next time, staged or not.
  std::vector<Value> written_, staged_;
  std::vector<std::uint8_t> dirty_;
  std::vector<std::uint32_t> dirty_list_;
  bool dumped_ = false;  // $dumpvars written
  bool have_time_ = false;
  std::uint64_t last_time_ = 0, end_time_ = 0;
  std::unique_ptr<Recorder> recorder_;
};

}  // namespace mvl
