#pragma once
// What `coagulum barrier` and `coagulum force-curve` report about a scene's
// particle-particle normal interaction, without dynamics.
#include <string>
#include <utility>
#include <vector>

namespace coagulum {

class Scene;

// `key: value` pairs, in order.
std::vector<std::pair<std::string, std::string>> barrier_report(const Scene& scene);

// The most points of a force-curve table (about 60 bytes each).
inline constexpr long long kMaxForceCurvePoints = 1000000;

// Tab-separated `h U F` on n points from h_min to h_max.
std::string force_curve_table(const Scene& scene, double h_min, double h_max, long long n);

}  // namespace coagulum
