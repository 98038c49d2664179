// SPDX-License-Identifier: MIT
// Relaxation fits with window checks and flags, and the model-free half-relaxation slip.
#include "gouge/analysis/relaxation.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "exponentials.hpp"

namespace gouge::analysis {

namespace {

using detail::num;

std::string percent(double f) { return num(100.0 * f) + " %"; }

void require(bool ok, const char* what, const std::string& message) {
  if (!ok) throw FitError(std::string(what) + ": " + message);
}

// The points with lo <= x <= hi (unset bounds: no limit), in their order.
struct Selection {
  std::vector<double> x, y, sigma;
};
Selection select(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                 std::optional<double> lo, std::optional<double> hi) {
  Selection s;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if ((lo && x[i] < *lo) || (hi && x[i] > *hi)) continue;
    s.x.push_back(x[i]);
    s.y.push_back(y[i]);
    if (!sigma.empty() && i < sigma.size()) s.sigma.push_back(sigma[i]);
  }
  return s;
}

std::size_t min_points(int modes) { return static_cast<std::size_t>(2 * modes + 2); }

detail::ScaleRange search_range(std::span<const double> x, const ModeFitOptions& o) {
  detail::ScaleRange r = detail::default_scale_range(x);
  if (o.D_min) r.lo = *o.D_min;
  if (o.D_max) r.hi = *o.D_max;
  return r;
}

std::vector<Mode> modes_of(const detail::ExponentialFit& f) {
  const std::size_t P = f.p.size();
  std::vector<Mode> m;
  for (std::size_t k = 1; k + 1 < P; k += 2)
    m.push_back({f.p[k], std::sqrt(f.cov[k * P + k]), f.p[k + 1], std::sqrt(f.cov[(k + 1) * P + k + 1])});
  return m;
}

void validate(const ModeFitOptions& o, int modes) {
  const char* w = "fit_modes";
  require(modes == 1 || modes == 2, w, "modes must be 1 or 2, got " + std::to_string(modes));
  require(!o.x_min || !o.x_max || *o.x_min < *o.x_max, w, "x_min must be below x_max");
  require(!o.D_min || *o.D_min > 0.0, w, "D_min must be positive");
  require(!o.D_min || !o.D_max || *o.D_min < *o.D_max, w, "D_min must be below D_max");
  for (double f : o.window_fractions) require(f > 0.0 && f < 1.0, w, "window_fractions must lie in (0, 1), got " + num(f));
  require(o.window_sigmas >= 0.0, w, "window_sigmas must be >= 0, got " + num(o.window_sigmas));
  require(o.window_rel_tol >= 0.0, w, "window_rel_tol must be >= 0, got " + num(o.window_rel_tol));
  require(o.max_window_fraction > 0.0, w, "max_window_fraction must be positive, got " + num(o.max_window_fraction));
  require(o.max_rel_err > 0.0, w, "max_rel_err must be positive, got " + num(o.max_rel_err));
  require(o.amplitude_sigmas >= 0.0, w, "amplitude_sigmas must be >= 0, got " + num(o.amplitude_sigmas));
  require(o.min_mode_ratio >= 1.0, w, "min_mode_ratio must be >= 1, got " + num(o.min_mode_ratio));
  require(o.max_chi2_dof > 0.0, w, "max_chi2_dof must be positive, got " + num(o.max_chi2_dof));
  require(o.bound_rel_tol >= 0.0 && o.bound_rel_tol < 1.0, w,
          "bound_rel_tol must lie in [0, 1), got " + num(o.bound_rel_tol));
}

std::string mode_label(const ModeFit& f, std::size_t i) {
  if (f.n_modes == 1) return "D";
  return i == 0 ? "D_fast" : "D_slow";
}

void check(ModeFit& f, const ModeFitOptions& o) {
  const auto P = static_cast<std::size_t>(2 * f.n_modes + 1);
  for (std::size_t i = 0; i < f.modes.size(); ++i) {
    const Mode& m = f.modes[i];
    const std::string name = mode_label(f, i);
    // at_bound
    if (m.D <= f.D_lower * (1.0 + o.bound_rel_tol))
      f.flags.raise(Flag::at_bound, name + " = " + num(m.D) + " at the lower search bound " + num(f.D_lower));
    if (m.D >= f.D_upper * (1.0 - o.bound_rel_tol))
      f.flags.raise(Flag::at_bound, name + " = " + num(m.D) + " at the upper search bound " + num(f.D_upper));
    // window_limited: the scale against the window
    if (m.D > o.max_window_fraction * f.window)
      f.flags.raise(Flag::window_limited,
                    name + " = " + num(m.D) + " exceeds " + num(o.max_window_fraction) + " of the window " + num(f.window));
    // unresolved
    if (!(m.D_err <= o.max_rel_err * m.D))
      f.flags.raise(Flag::unresolved,
                    name + " relative error " + percent(m.D_err / m.D) + " above " + percent(o.max_rel_err));
    if (!(std::abs(m.A) > o.amplitude_sigmas * m.A_err))
      f.flags.raise(Flag::unresolved, "amplitude of " + name + " " + num(m.A) + " +- " + num(m.A_err) +
                                          " not significant at " + num(o.amplitude_sigmas) + " sigma");
  }
  if (f.n_modes == 2) {
    const Mode &fast = f.modes[0], &slow = f.modes[1];
    // var(D_slow - D_fast) from the covariance (indices 2 and 4 of (y_inf, A_1, D_1, A_2, D_2)).
    const double v = f.covariance[2 * P + 2] + f.covariance[4 * P + 4] - 2.0 * f.covariance[2 * P + 4];
    const double sd = v > 0.0 ? std::sqrt(v) : std::numeric_limits<double>::infinity();
    if (slow.D < o.min_mode_ratio * fast.D)
      f.flags.raise(Flag::unresolved, "D_slow / D_fast = " + num(slow.D / fast.D) + " below " + num(o.min_mode_ratio));
    else if (!(slow.D - fast.D > o.amplitude_sigmas * sd))
      f.flags.raise(Flag::unresolved, "D_slow - D_fast = " + num(slow.D - fast.D) + " +- " + num(sd) +
                                          " not significant at " + num(o.amplitude_sigmas) + " sigma");
    if (o.monotone && (fast.A > 0.0) != (slow.A > 0.0)) {
      // The total change y_inf - y0 = -(A_fast + A_slow); a mode contributes -A_i.
      const double total = -(fast.A + slow.A);
      const bool slow_opposite = (-slow.A > 0.0) != (total > 0.0);
      f.flags.raise(Flag::wrong_sign, std::string(slow_opposite ? "slow" : "fast") +
                                          " mode (A = " + num(slow_opposite ? slow.A : fast.A) +
                                          ") runs against the total change " + num(total) + " of a monotone relaxation");
    }
  }
  if (f.weighted && f.chi2_dof > o.max_chi2_dof)
    f.flags.raise(Flag::bad_chi2, "chi2/dof = " + num(f.chi2_dof) + " above " + num(o.max_chi2_dof) + " (dof " +
                                      std::to_string(f.dof) + ", p = " + num(f.p_value) + ")");
  // window stability
  for (const WindowRefit& r : f.refits) {
    if (r.fraction >= 1.0 || !o.window_refit_flags) continue;
    if (!r.ok) {
      f.flags.raise(Flag::window_limited,
                    "refit on the first " + percent(r.fraction) + " of the window failed (" + r.error + ")");
      continue;
    }
    for (std::size_t i = 0; i < f.modes.size(); ++i) {
      const Mode &full = f.modes[i], &part = r.modes[i];
      const double diff = std::abs(part.D - full.D);
      const double combined = std::hypot(part.D_err, full.D_err);
      if (diff > o.window_sigmas * combined && diff > o.window_rel_tol * full.D)
        f.flags.raise(Flag::window_limited, mode_label(f, i) + " on the first " + percent(r.fraction) + " of the window " +
                                                num(part.D) + " +- " + num(part.D_err) + " against " + num(full.D) + " +- " +
                                                num(full.D_err) + " on all of it");
    }
  }
}

}  // namespace

std::string_view flag_name(Flag f) {
  switch (f) {
    case Flag::window_limited: return "window_limited";
    case Flag::at_bound: return "at_bound";
    case Flag::unresolved: return "unresolved";
    case Flag::bad_chi2: return "bad_chi2";
    case Flag::wrong_sign: return "wrong_sign";
    case Flag::non_stationary: return "non_stationary";
  }
  return "unknown";
}

void Flags::raise(Flag f, const std::string& why) {
  bits |= static_cast<std::uint32_t>(f);
  reasons.push_back(std::string(flag_name(f)) + ": " + why);
}

std::vector<std::string> flag_names(const Flags& flags) {
  std::vector<std::string> out;
  for (Flag f : all_flags)
    if (flags.has(f)) out.emplace_back(flag_name(f));
  return out;
}

std::string describe(const Flags& flags) {
  std::string out;
  for (const auto& r : flags.reasons) out += (out.empty() ? "" : "; ") + r;
  return out;
}

void mark_non_stationary(Flags& flags, const std::string& why) { flags.raise(Flag::non_stationary, why); }

ModeFit fit_modes(std::span<const double> x, std::span<const double> y, std::span<const double> sigma, int modes,
                  const ModeFitOptions& options) {
  validate(options, modes);
  detail::check_sizes(x, y, sigma, 0, "fit_modes");
  const Selection s = select(x, y, sigma, options.x_min, options.x_max);
  detail::check_sizes(s.x, s.y, s.sigma, min_points(modes), "fit_modes (in the fit range)");
  const auto e = detail::fit_exponentials(s.x, s.y, s.sigma, modes, search_range(s.x, options), "fit_modes");

  ModeFit f;
  f.n_modes = modes;
  f.y_inf = e.p[0];
  f.y_inf_err = std::sqrt(e.cov[0]);
  f.modes = modes_of(e);
  f.covariance = e.cov;
  // y0 = y_inf + sum A_i: gradient 1 on y_inf and on every amplitude.
  const std::size_t P = e.p.size();
  double v0 = 0.0;
  f.y0 = e.p[0];
  for (std::size_t k = 1; k < P; k += 2) f.y0 += e.p[k];
  for (std::size_t r = 0; r < P; r += (r == 0 ? 1 : 2))
    for (std::size_t q = 0; q < P; q += (q == 0 ? 1 : 2)) v0 += e.cov[r * P + q];
  f.y0_err = e.cov_ok && v0 >= 0.0 ? std::sqrt(v0) : std::numeric_limits<double>::infinity();
  f.chi2 = e.chi2;
  f.dof = e.dof;
  f.chi2_dof = e.chi2 / e.dof;
  f.weighted = !s.sigma.empty();
  f.p_value = f.weighted ? gsl_cdf_chisq_Q(e.chi2, e.dof) : 1.0;
  f.points = static_cast<int>(s.x.size());
  const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
  f.x_lo = *lo, f.x_hi = *hi, f.window = *hi - *lo;
  f.D_lower = e.range.lo, f.D_upper = e.range.hi;

  if (options.window_check) {
    for (double fr : options.window_fractions) {
      WindowRefit r;
      r.fraction = fr;
      const Selection part = select(s.x, s.y, s.sigma, std::nullopt, f.x_lo + fr * f.window);
      try {
        detail::check_sizes(part.x, part.y, part.sigma, min_points(modes), "refit");
        const auto pe = detail::fit_exponentials(part.x, part.y, part.sigma, modes, search_range(part.x, options), "refit");
        const auto [plo, phi] = std::minmax_element(part.x.begin(), part.x.end());
        r.window = *phi - *plo;
        r.modes = modes_of(pe);
        r.ok = true;
      } catch (const FitError& err) {
        r.error = err.what();
      }
      f.refits.push_back(std::move(r));
    }
    f.refits.push_back({1.0, f.window, true, f.modes, {}});
  }
  if (!e.cov_ok) f.flags.raise(Flag::unresolved, "the covariance is singular: the parameters are not determined");
  check(f, options);
  return f;
}

double evaluate(const ModeFit& fit, double x) {
  double v = fit.y_inf;
  for (const Mode& m : fit.modes) v += m.A * std::exp(-x / m.D);
  return v;
}

HalfRelaxation half_relaxation_slip(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                                    const HalfRelaxationOptions& o) {
  const char* w = "half_relaxation_slip";
  require(o.start_samples >= 1, w, "start_samples must be >= 1, got " + std::to_string(o.start_samples));
  require(o.end_fraction > 0.0 && o.end_fraction < 1.0, w, "end_fraction must lie in (0, 1), got " + num(o.end_fraction));
  require(o.max_window_fraction > 0.0, w, "max_window_fraction must be positive, got " + num(o.max_window_fraction));
  require(o.slope_sigmas >= 0.0 && o.amplitude_sigmas >= 0.0, w, "slope_sigmas and amplitude_sigmas must be >= 0");
  detail::check_sizes(x, y, sigma, 0, w);
  const Selection s = select(x, y, sigma, o.x_min, o.x_max);
  const std::size_t n = s.x.size();
  detail::check_sizes(s.x, s.y, s.sigma, static_cast<std::size_t>(o.start_samples) + 3, "half_relaxation_slip (in range)");
  require(std::is_sorted(s.x.begin(), s.x.end()), w, "x must be ascending");
  const bool weighted = !s.sigma.empty();

  HalfRelaxation h;
  h.window = s.x.back() - s.x.front();
  require(h.window > 0.0, w, "all x are equal");

  // End level: the samples in the last end_fraction of the window (at least three), their mean and a
  // straight line through them.
  const double x_end = s.x.back() - o.end_fraction * h.window;
  std::size_t first_end = n;
  while (first_end > 0 && (s.x[first_end - 1] >= x_end || n - first_end < 3)) --first_end;
  const std::size_t m = n - first_end;
  std::vector<double> we(m, 1.0);
  if (weighted)
    for (std::size_t i = 0; i < m; ++i) we[i] = 1.0 / (s.sigma[first_end + i] * s.sigma[first_end + i]);
  double c0, c1, cov00, cov01, cov11, chi2;
  gsl_fit_wlinear(s.x.data() + first_end, 1, we.data(), 1, s.y.data() + first_end, 1, m, &c0, &c1, &cov00, &cov01, &cov11,
                  &chi2);
  const double sw = std::accumulate(we.begin(), we.end(), 0.0);
  h.y_end = 0.0;
  for (std::size_t i = 0; i < m; ++i) h.y_end += we[i] * s.y[first_end + i] / sw;
  // Without sigmas the scatter about the line is the noise estimate (m >= 3, so m - 2 >= 1 dof).
  const double noise2 = weighted ? 1.0 : chi2 / static_cast<double>(m - 2);
  h.y_end_err = std::sqrt(noise2 / sw);
  h.end_slope = c1;
  h.end_slope_err = std::sqrt(noise2 * cov11);

  // Start level.
  const std::size_t k = static_cast<std::size_t>(o.start_samples);
  if (o.y0) {
    h.y_start = *o.y0;
    h.y_start_err = 0.0;
  } else {
    double sum = 0.0, var = 0.0;
    for (std::size_t i = 0; i < k; ++i) sum += s.y[i];
    h.y_start = sum / static_cast<double>(k);
    if (weighted) {
      for (std::size_t i = 0; i < k; ++i) var += s.sigma[i] * s.sigma[i];
      h.y_start_err = std::sqrt(var) / static_cast<double>(k);
    } else {
      h.y_start_err = std::sqrt(noise2 / static_cast<double>(k));
    }
  }
  const double change = h.y_end - h.y_start;
  require(change != 0.0, w, "the curve does not change (end level equals start level)");
  const double half = 0.5 * (h.y_start + h.y_end);
  const double half_err = 0.5 * std::hypot(h.y_start_err, h.y_end_err);

  // First crossing of the half level.
  const double sign = change > 0.0 ? 1.0 : -1.0;
  std::size_t i = 0;
  while (i < n && sign * (s.y[i] - half) < 0.0) ++i;
  require(i < n, w, "y never crosses its half level");
  if (i == 0) {
    h.x_half = s.x[0];
    h.x_half_err = 0.0;
    h.flags.raise(Flag::unresolved,
                  "the first sample (x = " + num(s.x[0]) + ") is already past the half level: x_half is below the grid");
  } else {
    const double x0 = s.x[i - 1], x1 = s.x[i], y0 = s.y[i - 1], y1 = s.y[i];
    const double t = (half - y0) / (y1 - y0);
    h.x_half = x0 + t * (x1 - x0);
    const double slope = (y1 - y0) / (x1 - x0);
    const double point_err = weighted ? std::hypot((1 - t) * s.sigma[i - 1], t * s.sigma[i]) : std::sqrt(noise2);
    h.x_half_err = std::hypot(half_err, point_err) / std::abs(slope);
  }

  if (!(std::abs(change) > o.amplitude_sigmas * std::hypot(h.y_start_err, h.y_end_err)))
    h.flags.raise(Flag::unresolved,
                  "the change " + num(change) + " is not significant at " + num(o.amplitude_sigmas) + " sigma");
  if (std::abs(h.end_slope) > o.slope_sigmas * h.end_slope_err)
    h.flags.raise(Flag::window_limited, "the end level still drifts: slope " + num(h.end_slope) + " +- " +
                                            num(h.end_slope_err) + " over the last " + percent(o.end_fraction) +
                                            " of the window");
  if (h.x_half - s.x.front() > o.max_window_fraction * h.window)
    h.flags.raise(Flag::window_limited,
                  "x_half = " + num(h.x_half) + " beyond " + num(o.max_window_fraction) + " of the window " + num(h.window));
  return h;
}

}  // namespace gouge::analysis
