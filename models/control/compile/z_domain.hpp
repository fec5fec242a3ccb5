#pragma once
// The z-domain model of a compiled network over `real` (issue 5 item 3): the network is linear,
// so its register map s[n+1] = A s[n] + B f[n], y[n] = C s[n] + D f[n] is read off the network
// itself by the engine (each register set to 1 in turn, the tact solved by the network's trace,
// the registers' next-state equations evaluated), and H(z) = C (zI - A)^-1 B + D. The poles are
// the eigenvalues of A, every mode of the hardware (parasitic ones included).
#include <complex>
#include <optional>
#include <vector>

#include "models/control/compile/compiler.hpp"

namespace mvl::control {

struct DigitalStateSpace {
  std::size_t n = 0;  // registers
  std::vector<double> a, b, c;
  double d = 0;
  std::complex<double> at(std::complex<double> z) const;
  // H(exp(+j w T)).
  std::complex<double> response(double w, double T) const { return at(std::polar(1.0, w * T)); }
  std::vector<std::complex<double>> poles() const;
  double pole_radius() const;
};

// nullopt when the network is not over `real` or a tact does not solve.
std::optional<DigitalStateSpace> digital_state_space(const CompiledModel& model);

}  // namespace mvl::control
