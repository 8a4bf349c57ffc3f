#include "framework/api/numerics.hpp"

#include <cmath>
#include <utility>

#include "framework/api/error.hpp"

namespace coagulum {

double find_root(const std::function<double(double)>& f, double a, double b, double rtol,
                 int max_iter) {
  double fa = f(a), fb = f(b);
  if (fa == 0) return a;
  if (fb == 0) return b;
  if ((fa > 0) == (fb > 0)) throw Error("internal: find_root called without a bracket");
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < max_iter; ++it) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * 1e-16 * std::fabs(b) + 0.5 * rtol * std::fabs(b);
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0) return b;
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2 * m * q * (q - r) - (b - a) * (r - 1));
        q = (q - 1) * (r - 1) * (s - 1);
      }
      if (p > 0)
        q = -q;
      else
        p = -p;
      if (2 * p < std::min(3 * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::fabs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

bool largest_root_below(const std::function<double(double)>& f, double lo, double hi, int n,
                        double& root) {
  const double ratio = std::pow(lo / hi, 1.0 / (n - 1));
  double x_prev = hi, f_prev = f(hi);
  for (int k = 1; k < n; ++k) {
    const double x = hi * std::pow(ratio, k);
    const double fx = f(x);
    if ((fx > 0) != (f_prev > 0) || fx == 0) {
      root = find_root(f, x, x_prev);
      return true;
    }
    x_prev = x;
    f_prev = fx;
  }
  return false;
}

double tsuji_alpha(double e) {
  const double c[] = {1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218};
  double a = 0, p = 1;
  for (double ck : c) {
    a += ck * p;
    p *= e;
  }
  return a;
}

}  // namespace coagulum
