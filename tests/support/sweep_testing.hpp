#pragma once
// What the tests of the levelized trace share: the trace over a network's own structure, and an
// observer that records nothing (its presence alone turns the sweep off, leaving the buckets).
#include <cstdint>
#include <span>

#include "engine/iterate/iterator.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/structure/structure.hpp"

namespace mvl::test {

inline Trace levelized(const Network& net) {
  return Trace::levelized(net, Structure::compute(net));
}

class SilentObserver final : public StepObserver {
 public:
  void on_step(std::uint64_t, std::span<const VarId>, std::span<const VarId>,
               std::span<const Value>) override {}
};

}  // namespace mvl::test
