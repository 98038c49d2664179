// SPDX-License-Identifier: MIT
// Steady shear (Hatano 2009, eq. 14's data): the means of mu, H and the contacts per grain over the samples
// past a transient strain, their errors from batch means, and the inertial number I = (V/H) sqrt(m/(P d)).
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "gouge/dem/simulation.hpp"

namespace gouge::experiments {

/// One sample of a shear run.
struct ShearSample {
  double strain = 0.0;                 // slip / H0 since the start of shear [-]
  double mu = 0.0;                     // -F_x / (P L^2) on the top wall [-]
  double H = 0.0;                      // thickness [d]
  double contacts_per_particle = 0.0;  // [-]
};

/// The loading that enters the inertial number (DEM units d = k = m = 1).
struct ShearLoading {
  double V = 0.0;  // top-wall velocity [d sqrt(k/m)]; its magnitude is used
  double P = 0.0;  // confining pressure [k/d], > 0
  double m = 1.0;  // grain mass [m], > 0
};

/// Mean of one quantity over the steady samples.
struct SteadyMean {
  std::int64_t n = 0;
  double mean = 0.0;  // NaN when n = 0
  double std = 0.0;   // population standard deviation of the samples; 0 for n = 1, NaN for n = 0
  /// Standard error of the mean from batch means (analysis::batch_mean; the samples are correlated, so the
  /// naive std / sqrt(n) understates it). Empty when it was not computed (streaming averages) or when
  /// there are fewer samples than SteadyShearOptions::min_samples_for_error.
  std::optional<double> err;
};

struct SteadyShear {
  std::int64_t samples = 0;  // samples with strain >= transient_strain
  SteadyMean mu, H, contacts_per_particle;
  /// I = (|V| / <H>) sqrt(m / (P d)) with d = 1 (friction::inertial_number), from the steady mean
  /// thickness; NaN without samples.
  double inertial_number = 0.0;
};

struct SteadyShearOptions {
  double transient_strain = 0.0;            // samples with strain >= this are steady [-], >= 0
  int batches = 10;                         // batch means for the errors, >= 2
  std::int64_t min_samples_for_error = 20;  // fewer samples: no error, >= batches
};

/// The steady-shear averages of a finished series (two-pass means; errors from batch means). Throws
/// dem::InvalidParameter for options out of range or a loading with P <= 0 or m <= 0.
[[nodiscard]] SteadyShear steady_shear(std::span<const ShearSample> series, const ShearLoading& loading,
                                       const SteadyShearOptions& options = {});

/// Running mean and population variance (Welford), for a run that does not keep its samples; n, mean
/// and m2 restore it exactly (checkpoints).
struct RunningMean {
  std::int64_t n = 0;
  double mean = 0.0, m2 = 0.0;
  void add(double x);
  [[nodiscard]] double stddev() const;  // population standard deviation; 0 for n < 2
};

/// The streaming form of steady_shear, an observer for Simulation::run: every call samples the walls and
/// counts the sample if its strain |slip| / H0 has reached transient_strain. Means and standard
/// deviations only (batch means need the whole series: steady_shear).
class SteadyShearAverage {
 public:
  /// The running sums, all that a run must keep to continue (checkpoints).
  struct State {
    RunningMean mu, H, contacts_per_particle;
  };
  /// Counts samples with strain >= transient_strain [-]; H0 [d] > 0 is the thickness at the start of
  /// shear (strain = |slip| / H0); state continues an earlier average.
  SteadyShearAverage(double transient_strain, double H0, State state = {});
  /// Counts s if s.strain >= transient_strain; returns whether it did.
  bool add(const ShearSample& s);
  void operator()(const dem::Simulation& sim);
  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] SteadyShear result(const ShearLoading& loading) const;

 private:
  double transient_strain_, H0_;
  State state_;
};

/// I = (|V| / H) sqrt(m / (P d)) with d = 1: friction::inertial_number in DEM units.
[[nodiscard]] double inertial_number(const ShearLoading& loading, double H);

}  // namespace gouge::experiments
