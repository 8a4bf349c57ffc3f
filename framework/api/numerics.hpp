#pragma once
#include <functional>

namespace coagulum {

// Brent's method on a bracket [a, b] with f(a) f(b) <= 0, to |b - a| <= rtol |b|.
double find_root(const std::function<double(double)>& f, double a, double b, double rtol = 1e-14,
                 int max_iter = 200);

// Largest root of f in (lo, hi) found by scanning downward from hi on a
// geometric grid of n points and refining the first sign change with Brent.
// Returns false when f has no sign change there.
bool largest_root_below(const std::function<double(double)>& f, double lo, double hi, int n,
                        double& root);

// Tsuji's fit of the damping ratio alpha against the restitution coefficient
// e (MODEL.md §5), a polynomial in e falling monotonically on [0, 1].
double tsuji_alpha(double e);

}  // namespace coagulum
