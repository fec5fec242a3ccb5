#pragma once
// Checks shared by the control block factories (issue 5 item 1). Each adds its diagnostic (E007
// for a domain, E008 for a parameter) naming the block, the node and the argument, and returns
// nullopt / false.
#include <optional>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/diagnostic.hpp"
#include "models/control/fixed_point/numeric.hpp"

namespace mvl::control {

// The numeric format of the output and of arguments [first, last) into `in`: real or q words,
// all real or all q (E007 for each one that is not).
std::optional<NumFormat> numeric_args_and_out(const BlockSpec& spec, Diagnostics& diags,
                                              std::vector<NumFormat>& in, std::size_t first = 0,
                                              std::size_t last = SIZE_MAX);
// The output's numeric format (E007 when not numeric).
std::optional<NumFormat> numeric_out(const BlockSpec& spec, Diagnostics& diags);
// Parameter i as a finite decimal number (E008).
std::optional<double> param_real(const BlockSpec& spec, std::size_t i, const char* what,
                                 Diagnostics& diags);
// Exactly `count` parameters (E008).
bool require_params(const BlockSpec& spec, std::size_t count, const char* what, Diagnostics& diags);
// E007 "'KIND' of node 'N': ..." at the block.
void domain_error(const BlockSpec& spec, Diagnostics& diags, const std::string& message);
void param_error(const BlockSpec& spec, std::size_t i, Diagnostics& diags,
                 const std::string& message);
// The status output of an *_ovf block: qstatus (3 values) or any 2-valued domain; E007 else.
bool require_status_out(const BlockSpec& spec, Diagnostics& diags);

}  // namespace mvl::control
