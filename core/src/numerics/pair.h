// Two doubles in one vector register: a vector extension of g++ and clang (SSE2 natively, wasm
// SIMD under Emscripten). Arithmetic is lane by lane, IEEE as for two doubles, so code written
// with pairs gives the same numbers in both builds whatever their own vector widths.
#pragma once

#include <cstring>

namespace bamboo {

typedef double Pair __attribute__((vector_size(16)));

/// The pair at p[0], p[1] (no alignment needed).
inline Pair load_pair(const double* p) {
  Pair v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline double lane_sum(Pair v) { return v[0] + v[1]; }

}  // namespace bamboo
