#pragma once
// What the SOM's hot kernels (SomMap.cpp, SomReduction.cpp) share: vector lanes written with
// GCC/Clang vector extensions (eight or sixteen lanes whatever the target: SSE halves on the
// baseline, AVX2 or AVX-512 registers in the wider clones), and the dispatch that fixes a
// signature's attribute count at compile time for the common small signatures.

#include <type_traits>

namespace tfd::som::kernels {

using Float8 = float __attribute__((vector_size(32)));
using Int8 = int __attribute__((vector_size(32)));
using Float16 = float __attribute__((vector_size(64)));
using Int16 = int __attribute__((vector_size(64)));

// Calls f(std::integral_constant<int, N>) with N = n for 1 to 4 attributes, N = 0 (read n at run
// time) otherwise. Always inlined, as f must be too (mark it __attribute__((always_inline))): the
// caller is a target clone, and only inlined code is compiled for that clone's target.
template <class F>
[[gnu::always_inline]] inline decltype(auto) withAttributeCount(int n, F&& f) {
    switch (n) {
        case 1: return f(std::integral_constant<int, 1>{});
        case 2: return f(std::integral_constant<int, 2>{});
        case 3: return f(std::integral_constant<int, 3>{});
        case 4: return f(std::integral_constant<int, 4>{});
        default: return f(std::integral_constant<int, 0>{});
    }
}

}  // namespace tfd::som::kernels
