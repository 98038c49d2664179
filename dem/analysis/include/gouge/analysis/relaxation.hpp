// SPDX-License-Identifier: MIT
// Per-curve relaxation fits with their checks: y(x) = y_inf + sum_i A_i exp(-x / D_i) (Hatano 2009
// eqs. 1-2, one or two modes) on a window of the record, refitted on shorter windows to see whether
// the record, not the data, sets the scale; every doubt raised as a flag with a stated reason. Also a
// model-free half-relaxation slip. Pure functions on arrays; x is the slip after the switch (d), y any
// measured curve (mu, H, a profile measure), sigma its standard error per point.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gouge/analysis/fits.hpp"

namespace gouge::analysis {

// A doubt about a fitted scale. The values are bits of Flags::bits.
enum class Flag : std::uint32_t {
  window_limited =
      1u << 0,         // the record, not the data, sets the scale (unstable under a shorter window, or D > window fraction)
  at_bound = 1u << 1,  // a scale sits at its search bound: the optimum is outside the searched range
  unresolved = 1u << 2,      // a scale's relative error too large, an amplitude not significant, or two modes not separated
  bad_chi2 = 1u << 3,        // chi2/dof above the limit: the model does not describe the curve within its errors
  wrong_sign = 1u << 4,      // a monotone relaxation fitted with modes of opposite direction
  non_stationary = 1u << 5,  // set by the caller: the state before the step failed its stationarity gate
};
inline constexpr Flag all_flags[] = {Flag::window_limited, Flag::at_bound,   Flag::unresolved,
                                     Flag::bad_chi2,       Flag::wrong_sign, Flag::non_stationary};

// "window_limited", "at_bound", ...: the flag's name as in the enum (and in JSON output).
[[nodiscard]] std::string_view flag_name(Flag f);

// A set of flags with the human-readable reason for each one raised (a flag may have several reasons).
struct Flags {
  std::uint32_t bits = 0;
  std::vector<std::string> reasons;  // "<flag name>: <why, with the numbers>", in the order raised

  [[nodiscard]] bool has(Flag f) const { return (bits & static_cast<std::uint32_t>(f)) != 0; }
  [[nodiscard]] bool any() const { return bits != 0; }
  void raise(Flag f, const std::string& why);
};

// The names of the flags set, in enum order.
[[nodiscard]] std::vector<std::string> flag_names(const Flags& flags);
// The reasons joined by "; ", or "" when no flag is set.
[[nodiscard]] std::string describe(const Flags& flags);

// One exponential mode: amplitude A (units of y) and scale D (units of x), with standard errors.
struct Mode {
  double A = 0.0, A_err = 0.0;
  double D = 0.0, D_err = 0.0;
};

// A refit of the same model on the first `fraction` of the fit window.
struct WindowRefit {
  double fraction = 1.0;    // of the window length
  double window = 0.0;      // the refit's window length (units of x)
  bool ok = false;          // false: the refit could not be done (too few points, FitError); see error
  std::vector<Mode> modes;  // D ascending, as in the full fit
  std::string error;        // the FitError's message when !ok
};

struct ModeFitOptions {
  // Fit range: only points with x_min <= x <= x_max enter (unset: all). E.g. mu fitted past a
  // multiple of the fast scale. The window is the x range of the points used.
  std::optional<double> x_min, x_max;
  // Search range of every D (units of x); unset: [0.1 * smallest spacing, 10 * window] of the points used.
  std::optional<double> D_min, D_max;

  // Window stability: refit on the first fraction of the window for each of these (the full window is
  // always the reference). A scale is unstable when a refit differs from the full fit by more than
  // window_sigmas combined errors sqrt(err_refit^2 + err_full^2) AND by more than window_rel_tol of it.
  // The fit errors of a curve averaged over correlated samples understate the scatter of a refit's
  // difference; a caller that has independent replicates (layers) can keep the refits but judge them
  // itself: window_refit_flags = false computes the refits and raises nothing from them.
  bool window_check = true;
  bool window_refit_flags = true;
  std::vector<double> window_fractions{0.5, 0.75};
  double window_sigmas = 1.0;
  double window_rel_tol = 0.2;
  // A scale longer than max_window_fraction of the window is not measured (a record must cover ~3 D).
  double max_window_fraction = 1.0 / 3.0;

  // Resolution: D_err / D above max_rel_err, or |A| below amplitude_sigmas * A_err, or (two modes)
  // D_slow < min_mode_ratio * D_fast or D_slow - D_fast below amplitude_sigmas combined errors.
  double max_rel_err = 0.5;
  double amplitude_sigmas = 2.0;
  double min_mode_ratio = 2.0;

  // bad_chi2 when chi2/dof exceeds this (weighted fits only: an unweighted fit's chi2 is its residual
  // sum of squares, and its errors are already scaled by it).
  double max_chi2_dof = 2.0;

  // A scale within this relative distance of its search bound is at the bound.
  double bound_rel_tol = 0.01;

  // The caller knows the relaxation is monotone (e.g. H after a step up): two-mode amplitudes of
  // opposite signs are then flagged wrong_sign.
  bool monotone = false;
};

// The fit of y = y_inf + sum_i A_i exp(-x / D_i) with its checks.
struct ModeFit {
  int n_modes = 0;
  double y_inf = 0.0, y_inf_err = 0.0;  // the level the curve relaxes to
  double y0 = 0.0, y0_err = 0.0;        // the model at x = 0: y_inf + sum A_i
  std::vector<Mode> modes;              // D ascending
  // (J^T W J)^-1 of (y_inf, A_1, D_1[, A_2, D_2]), row-major (scaled by chi2/dof when unweighted).
  std::vector<double> covariance;
  double chi2 = 0.0;
  int dof = 0;
  double chi2_dof = 0.0;
  double p_value = 1.0;  // P(chi2' > chi2) for dof degrees of freedom (weighted fits; 1 when unweighted)
  bool weighted = false;
  int points = 0;                 // points in the fit range
  double x_lo = 0.0, x_hi = 0.0;  // the fit range's extreme x; window = x_hi - x_lo
  double window = 0.0;
  double D_lower = 0.0, D_upper = 0.0;  // the scales' search range
  std::vector<WindowRefit> refits;      // on each window fraction (then the full window, fraction 1)
  Flags flags;
};

// Fits `modes` (1 or 2) exponentials to y(x) (sigma per point, or empty: unweighted, errors scaled by
// the residual variance), then checks it: every flag except non_stationary is decided here. Throws
// FitError when the full-window fit cannot be done (too few points in range, all x equal, bad options).
[[nodiscard]] ModeFit fit_modes(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                                int modes, const ModeFitOptions& options = {});

// The model at x.
[[nodiscard]] double evaluate(const ModeFit& fit, double x);

// Raise non_stationary with the caller's reason (its stationarity gate failed).
void mark_non_stationary(Flags& flags, const std::string& why);

// No flag raised.
[[nodiscard]] inline bool usable(const ModeFit& fit) { return !fit.flags.any(); }
// The fit's reasons as text, "" when usable.
[[nodiscard]] inline std::string describe(const ModeFit& fit) { return describe(fit.flags); }

struct HalfRelaxationOptions {
  std::optional<double> x_min, x_max;  // range of the record used (unset: all)
  std::optional<double> y0;            // start level; unset: the mean of the first start_samples samples
  int start_samples = 3;
  double end_fraction = 0.2;  // end level: the mean over the last end_fraction of the window
  double slope_sigmas = 2.0;  // the end level still drifts when its slope is significant at this many sigma
  // x_half beyond this fraction of the window is not measured: ln 2 / 3, the x_half of an exponential
  // whose D is a third of the window (the limit fit_modes uses).
  double max_window_fraction = 0.23104906018664842;
  double amplitude_sigmas = 2.0;  // the change |y_end - y_start| must exceed this many of its errors
};

// The slip at which y has covered half of its change from the start level to the end level, by
// linear interpolation at the first crossing of the half level. Errors (from sigma or, without it,
// from the scatter about the end level's line): of the levels from the samples averaged, of x_half by
// the local slope; correlated noise is the jackknife's business.
struct HalfRelaxation {
  double x_half = 0.0, x_half_err = 0.0;
  double y_start = 0.0, y_start_err = 0.0;
  double y_end = 0.0, y_end_err = 0.0;
  double end_slope = 0.0, end_slope_err = 0.0;  // d y / d x over the end fraction
  double window = 0.0;
  // window_limited (end still drifting, or x_half beyond the window fraction); unresolved (no significant
  // change, or the first sample already past the half level: x_half is then that sample's x).
  Flags flags;
};
// Throws FitError when the range holds fewer than start_samples + 3 points, no change or no crossing.
[[nodiscard]] HalfRelaxation half_relaxation_slip(std::span<const double> x, std::span<const double> y,
                                                  std::span<const double> sigma, const HalfRelaxationOptions& options = {});

}  // namespace gouge::analysis
