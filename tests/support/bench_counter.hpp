#pragma once
// A small sequential .bench circuit that several suites run: the engine's and the CLI's.

namespace mvl::test {

// A 3-bit counter q0 q1 q2 (q0 the least significant bit) counting the tacts with en = 1.
inline constexpr const char* kBenchCounter = R"(INPUT(en)
OUTPUT(q0)
OUTPUT(q1)
OUTPUT(q2)
q0 = DFF(d0)
q1 = DFF(d1)
q2 = DFF(d2)
d0 = XOR(q0, en)
c0 = AND(q0, en)
d1 = XOR(q1, c0)
c1 = AND(q1, c0)
d2 = XOR(q2, c1)
)";

}  // namespace mvl::test
