// SPDX-License-Identifier: MIT
// The scaling laws of Hatano (2009) from a sweep of velocity steps, group by group: D_c ∝ V2^a within each
// (P, H) group, tau ∝ P^b within each H group and tau ∝ H^h within each P group (tau averaged over V2), each
// exponent the inverse-variance mean over its groups with the PDG scale factor of their scatter, and c of
// tau = c (H/d) sqrt(m/(P d)) (eq. 6) over all cases. Pure functions on plain values; DEM units d = m = k = 1.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gouge/analysis/fits.hpp"
#include "gouge/analysis/scaling.hpp"

namespace gouge::analysis {

inline constexpr double not_measured = std::numeric_limits<double>::quiet_NaN();

/// One relaxation of one case: its slip scale and time (tau = D_c / V2) with their standard errors; NaN where
/// the case did not measure it.
struct Relaxation {
  double D_c = not_measured, D_c_err = not_measured;  // [d]
  double tau = not_measured, tau_err = not_measured;  // [sqrt(m/k)]
};

/// One case of a sweep with the relaxation the scaling is fitted to.
struct SweepCase {
  double V2 = not_measured;        // wall velocity after the step [d sqrt(k/m)]
  double P = not_measured;         // normal pressure [k/d]
  double H_target = not_measured;  // the grid's nominal thickness [d]: cases sharing (P, H_target) form a state
  double H2 = not_measured, H2_err = not_measured;  // fitted steady thickness after the step [d]
  Relaxation relaxation;
};

/// The same relaxation with the errors of D_c replaced by D_c_err (e.g. a jackknife over the case's
/// realizations), tau_err = D_c_err / V2 to match.
[[nodiscard]] Relaxation with_slip_error(const Relaxation& r, double V2, double D_c_err);

/// The inverse-variance weighted mean of estimates (weights 1/err^2 of those with err > 0). When none has
/// an error > 0: the plain mean with a NaN error. Throws FitError when estimates is empty.
[[nodiscard]] Estimate weighted_mean(std::span<const Estimate> estimates);

/// chi2 of the estimates with err > 0 about mean.
[[nodiscard]] double scatter_chi2(std::span<const Estimate> estimates, double mean);

/// The PDG scale factor of a weighted mean or fit: sqrt(chi2/dof) when that exceeds 1 (the estimates scatter
/// more than their errors explain), else 1; NaN when dof <= 0.
[[nodiscard]] double scale_factor(double chi2, double dof);

/// Every standard error usable as a weight (finite and > 0); otherwise a fit is unweighted.
[[nodiscard]] bool usable_errors(std::span<const double> sigma);

/// y ∝ x^e fitted in one group (the points sharing both keys).
struct GroupExponent {
  double key1 = 0.0, key2 = 0.0;       // the group's keys
  std::optional<PowerLawFit> fit;      // empty when the fit failed
  double exponent_err = not_measured;  // fit->a_err, NaN for an unweighted fit through two points (no residual)
  std::size_t points = 0;
  std::string error;  // why the fit failed
};
/// An exponent combined over groups.
struct ExponentFit {
  std::vector<GroupExponent> groups;  // the groups with two distinct x at least, ordered by (key1, key2)
  std::optional<Estimate> value;      // the weighted mean over the groups that fitted; empty: none did
  double scale = not_measured;        // scale_factor of the groups' scatter about value (NaN with one group)
  [[nodiscard]] bool measured() const noexcept { return !groups.empty(); }
  [[nodiscard]] bool failed() const;  // some group's fit failed
};

/// One point of a group fit: its keys, x, y and y's standard error (NaN or <= 0: the group is unweighted).
struct GroupPoint {
  double key1 = 0.0, key2 = 0.0, x = 0.0, y = 0.0, y_err = not_measured;
};
/// The exponent e of y ∝ x^e in each group of points sharing (key1, key2), over the points with a finite,
/// positive y; a group needs two distinct x. Each group is weighted by its y_err when every one of them is
/// usable, else unweighted; the groups' exponents are combined by weighted_mean.
[[nodiscard]] ExponentFit fit_group_exponent(std::span<const GroupPoint> points);

/// A state of the sweep: the cases sharing (P, H_target), tau and H2 combined over V2 and seeds by
/// weighted_mean (tau over the cases that measured it with a finite error).
struct SweepState {
  double P = 0.0, H_target = 0.0;
  Estimate tau, H2;
};
[[nodiscard]] std::vector<SweepState> sweep_states(std::span<const SweepCase> cases);

/// c of tau = c (H/d) sqrt(m/(P d)) with H = H2 of each case that measured tau with a finite error: a
/// proportional fit weighted by tau_err where every one is usable.
struct PrefactorFit {
  std::optional<ProportionalFit> fit;  // empty when it failed
  bool weighted = false;
  std::size_t points = 0;
  double scale = not_measured;  // scale_factor(chi2, dof)
  std::string error;
};

/// The scaling of one relaxation over a sweep.
struct SweepScaling {
  ExponentFit a;   // D_c ∝ V2^a per (P, H_target) (paper: a = 1, eq. 7)
  ExponentFit b;   // tau ∝ P^b per H_target over the states (paper: b = -1/2, eq. 4); key2 = 1
  ExponentFit h;   // tau ∝ H2^h per P over the states (paper: h = 1, eq. 5); key2 = 1
  PrefactorFit c;  // eq. 6 (paper: c = 1.0 +- 0.1)
};
[[nodiscard]] SweepScaling fit_sweep_scaling(std::span<const SweepCase> cases);

}  // namespace gouge::analysis
