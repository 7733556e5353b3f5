#pragma once
// Counts heap allocations made by this test program (operator new is replaced in
// alloc_counter.cpp), so tests can pin "no allocation after warm-up".
#include <cstddef>

namespace mvskel::test {
std::size_t allocations();
}
