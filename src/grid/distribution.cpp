#include "grid/distribution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace carena::grid {

namespace {

/// Bisection on a function that increases through zero between lo and hi.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) > 0.0) {
      hi = mid;
    } else {
      lo = mid;
    }
    if (hi - lo <= 1e-15 * std::max(1.0, std::abs(mid))) break;
  }
  return 0.5 * (lo + hi);
}

/// Positions from spacings, scaled so the last is exactly `length`.
std::vector<double> from_spacings(const std::vector<double>& d, double length) {
  std::vector<double> x(d.size() + 1, 0.0);
  for (std::size_t m = 0; m < d.size(); ++m) x[m + 1] = x[m] + d[m];
  const double scale = length / x.back();
  for (double& v : x) v *= scale;
  x.back() = length;
  return x;
}

/// Spacings first * r^min(m, n-2-m) of a two-sided geometric series.
double two_sided_sum(int cells, double first, double r) {
  double sum = 0.0;
  for (int m = 0; m < cells; ++m) sum += first * std::pow(r, std::min(m, cells - 1 - m));
  return sum;
}

std::vector<double> tanh_one_sided(int n, double length, double first) {
  // x(s) = L (1 + tanh(delta (s - 1)) / tanh(delta)) clusters at s = 0.
  const double s1 = 1.0 / (n - 1);
  auto x1 = [&](double delta) {
    return length * (1.0 + std::tanh(delta * (s1 - 1.0)) / std::tanh(delta));
  };
  const double delta = bisect([&](double dl) { return first - x1(dl); }, 1e-8, 200.0);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int m = 0; m < n; ++m) {
    x[static_cast<std::size_t>(m)] =
        length * (1.0 + std::tanh(delta * (m * s1 - 1.0)) / std::tanh(delta));
  }
  return x;
}

std::vector<double> tanh_two_sided(int n, double length, double first) {
  // x(s) = L/2 (1 + tanh(delta (s - 1/2)) / tanh(delta / 2)) clusters at both ends.
  const double s1 = 1.0 / (n - 1);
  auto x_at = [&](double delta, double s) {
    return 0.5 * length * (1.0 + std::tanh(delta * (s - 0.5)) / std::tanh(0.5 * delta));
  };
  const double delta = bisect([&](double dl) { return first - x_at(dl, s1); }, 1e-8, 400.0);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int m = 0; m < n; ++m) x[static_cast<std::size_t>(m)] = x_at(delta, m * s1);
  return x;
}

}  // namespace

StretchKind stretch_kind_from_string(const std::string& name) {
  if (name == "uniform" || name == "none") return StretchKind::Uniform;
  if (name == "tanh") return StretchKind::Tanh;
  if (name == "geometric") return StretchKind::Geometric;
  const std::vector<std::string> valid{"uniform", "tanh", "geometric"};
  throw Error("unknown stretching '" + name + "'" + did_you_mean(name, valid) +
              "; valid: " + join(valid, ", "));
}

StretchSide stretch_side_from_string(const std::string& name) {
  if (name == "start" || name == "min") return StretchSide::Start;
  if (name == "end" || name == "max") return StretchSide::End;
  if (name == "both") return StretchSide::Both;
  if (name == "centre" || name == "center") return StretchSide::Centre;
  const std::vector<std::string> valid{"start", "end", "both", "centre"};
  throw Error("unknown stretching side '" + name + "'" + did_you_mean(name, valid) +
              "; valid: " + join(valid, ", "));
}

double geometric_ratio(int n, double length, double first) {
  const int cells = n - 1;
  if (std::abs(first * cells - length) <= 1e-14 * length) return 1.0;
  auto sum = [&](double r) {
    double s = 0.0, t = first;
    for (int m = 0; m < cells; ++m, t *= r) s += t;
    return s - length;
  };
  return bisect(sum, 1e-6, 1e3);
}

std::vector<double> geometric_distribution(int n, double length, double first) {
  if (n < 2) throw Error("a point distribution needs at least 2 points");
  if (!(first > 0.0) || !(first < length)) {
    throw Error(fmt::format("first spacing {} must lie in (0, {})", first, length));
  }
  const double r = geometric_ratio(n, length, first);
  std::vector<double> d(static_cast<std::size_t>(n - 1));
  double t = first;
  for (auto& v : d) {
    v = t;
    t *= r;
  }
  return from_spacings(d, length);
}

std::vector<double> distribution(int n, double length, const Stretching& st) {
  if (n < 2) throw Error("a point distribution needs at least 2 points");
  if (!(length > 0.0)) throw Error(fmt::format("distribution length {} must be positive", length));
  const auto cells = static_cast<std::size_t>(n - 1);
  if (st.kind == StretchKind::Uniform) {
    std::vector<double> x(cells + 1);
    for (std::size_t m = 0; m <= cells; ++m) x[m] = length * static_cast<double>(m) / (n - 1);
    x.back() = length;
    return x;
  }
  if (st.side == StretchSide::Centre) {
    // two halves, each clustered toward the middle point
    if (n % 2 == 0)
      throw Error(fmt::format("clustering at the centre needs an odd number of points, not {}", n));
    const int half = (n + 1) / 2;
    const auto a = distribution(half, 0.5 * length, {st.kind, StretchSide::End, st.first_spacing});
    std::vector<double> x(a);
    for (std::size_t m = 1; m < a.size(); ++m) x.push_back(length - a[a.size() - 1 - m]);
    x.back() = length;
    return x;
  }
  const double first = st.first_spacing;
  const double uniform = length / (n - 1);
  const double limit = st.side == StretchSide::Both ? 0.5 * length : length;
  if (!(first > 0.0) || !(first < limit)) {
    throw Error(fmt::format("first spacing {} must lie in (0, {})", first, limit));
  }
  if (st.kind == StretchKind::Tanh && !(first < uniform)) {
    throw Error(fmt::format(
        "tanh stretching clusters points: the first spacing {} must be below the uniform "
        "spacing {} (use geometric stretching to spread them)",
        first, uniform));
  }
  std::vector<double> x;
  if (st.side == StretchSide::Both) {
    if (st.kind == StretchKind::Tanh) {
      x = tanh_two_sided(n, length, first);
    } else {
      const int c = n - 1;
      const double r =
          std::abs(first * c - length) <= 1e-14 * length
              ? 1.0
              : bisect([&](double q) { return two_sided_sum(c, first, q) - length; }, 1e-6, 1e3);
      std::vector<double> d(cells);
      for (int m = 0; m < c; ++m) {
        d[static_cast<std::size_t>(m)] = first * std::pow(r, std::min(m, c - 1 - m));
      }
      x = from_spacings(d, length);
    }
  } else {
    x = st.kind == StretchKind::Tanh ? tanh_one_sided(n, length, first)
                                     : geometric_distribution(n, length, first);
    if (st.side == StretchSide::End) {
      std::vector<double> y(x.size());
      for (std::size_t m = 0; m < x.size(); ++m) y[m] = length - x[x.size() - 1 - m];
      x = y;
    }
  }
  x.front() = 0.0;
  x.back() = length;
  return x;
}

}  // namespace carena::grid
