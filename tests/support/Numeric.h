#pragma once
// Small numeric helpers the suites share: tolerant comparison and the standard normal CDF (the
// analytic profile of a blurred edge).
#include <cmath>

namespace tfd::test {

inline bool near(double a, double b, double eps = 1e-5) { return std::abs(a - b) <= eps; }

// Phi(t), the standard normal cumulative distribution: a step blurred by a unit Gaussian.
inline double phi(double t) { return 0.5 * std::erfc(-t / std::sqrt(2.0)); }

}  // namespace tfd::test
