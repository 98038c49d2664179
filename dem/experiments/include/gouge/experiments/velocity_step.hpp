// SPDX-License-Identifier: MIT
// The velocity-step experiment of Hatano (2009), Fig. 1: a steady layer sheared at V1, the top wall
// switched to V2 at once, mu(x) and H(x) recorded against the slip x after the switch, averaged over
// realizations and fitted with mu(x) = mu2 + (mu1 - mu2) exp(-x / D_c) (eqs. 1-2); tau = D_c / V2 (eq. 3).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gouge/analysis/fits.hpp"
#include "gouge/dem/simulation.hpp"

namespace gouge::experiments {

// Plain parameters, DEM units (d = k = m = 1). Validated by validate().
struct StepOptions {
  double V1 = 1e-5;  // velocity before the step [d sqrt(k/m)], > 0 (the paper's V1)
  double V2 = 3e-3;  // velocity after the step, > 0, != V1
  // Preparation (documented faster route than shearing at V1 from the start; see docs/velocity-step.md):
  // shear at V_prepare for prepare_strain, then drop to V1 and wait wait_tau estimated relaxation times.
  double V_prepare = 1e-3;       // > 0
  double prepare_strain = 1.0;   // shear strain (slip / H) at V_prepare, >= 0
  double wait_tau = 5.0;         // waiting time at V1 before each step, in units of tau_guess, >= 0
  double settle_slip = 0.0;      // after the preparation, shear at V1 for at least this slip [d], >= 0
  bool branch = false;           // true: each step runs on a copy of the layer, which stays at V1: the
                                 // realizations are time origins on one continuous run at V1, so every
                                 // step starts from the V1 steady state (no drop back from V2 to V1)
  double ramp_tau = 0.0;         // > 0: every drop to V1 (after the preparation, after each record) is a
                                 // log-linear ramp over ramp_tau tau_guess instead of a jump, >= 0
  double wait_slip = 0.0;        // and at least this slip at V1 before each step [d], >= 0: the wait is
                                 // max(wait_tau tau_guess, wait_slip / V1) (the stress relaxed by the
                                 // drop to V1 is re-loaded only by slip, see docs/velocity-step.md)
  int before_samples = 20;       // the wait at V1 is recorded as this many equal-time means, >= 2;
                                 // mu_before, H_before are the means over its second half
  double tau_coefficient = 1.0;  // c in the estimate tau_guess = c H sqrt(m/(P d)) (paper: 1.0 +- 0.1), > 0
  // Recording after the switch:
  double record_tau = 6.0;         // record for this many tau_guess (slip = record_tau * tau_guess * V2), > 0
  int samples = 120;               // samples per realization, uniform in slip (x = 0 is the switch), >= 10
  int log_samples = 0;             // plus this many log-spaced sample edges from first_slip to the end of
                                   // the record (0 = uniform only), >= 0: resolves the fast transient
  double first_slip = 0.005;       // width of the first log-spaced sample [d], > 0
  int realizations = 4;            // >= 1; successive steps on one layer (time origins) or fresh seeds
  bool independent_seeds = false;  // true: every realization prepares a new layer from seed + r
  int profile_bins = 0;            // > 0: record the layer-resolved mean v_x at each sample (Fig. 1c)
  bool momentum_balance = false;   // true: also record, every step, the bottom-wall traction and the
                                   // grains' mean x velocity (StepRecord::mu_bottom, v_mean)
};

void validate(const StepOptions& options);  // throws dem::InvalidParameter naming field, value, range

// One recorded step: samples at slip x[k] after the switch.
struct StepRecord {
  std::vector<double> x, mu, H;
  double mu_before = 0.0, H_before = 0.0;       // means over the second half of the wait at V1
  std::vector<double> wait_x, wait_mu, wait_H;  // the wait at V1: slip since it began (bin midpoints), means
  std::vector<std::vector<double>> profile;     // [sample][bin] mean v_x / V2, if profile_bins > 0
  // The layer's momentum balance (empty unless options.momentum_balance, and in records made before it
  // was measured): per sample, the
  // mean over the sample of the bottom-wall traction mu_bottom = F_x(grains on the bottom wall)/(P L^2)
  // and of the gouge grains' mean x velocity over V2 (v_mean). mu - mu_bottom = (N m / (P L^2)) d<v_x>/dt:
  // the top-wall mu also pays for accelerating the layer, the bottom wall feels only the layer's stress.
  std::vector<double> mu_bottom, v_mean;
  double mu_bottom_before = 0.0, v_mean_before = 0.0;  // over the second half of the wait (v_mean over V1)
};

// The bottom-wall traction F_x/(P L^2) (F_x: the x force of the grains on the bottom wall's grains; > 0
// when the layer drags the wall along +x) and the gouge grains' mean x velocity, from the public state.
[[nodiscard]] double bottom_wall_mu(const dem::Simulation& sim);
[[nodiscard]] double mean_grain_velocity_x(const dem::Simulation& sim);

// The ensemble average with its standard error per sample (over realizations).
struct StepCurve {
  std::vector<double> x, mu, mu_err, H, H_err;
  std::vector<double> wait_x, wait_mu, wait_mu_err, wait_H, wait_H_err;  // the wait at V1, averaged
  std::vector<std::vector<double>> profile;                              // averaged, if recorded
  std::vector<double> profile_z;                                         // bin centres as a fraction of H, if recorded
  int realizations = 0;
  double mu_before = 0.0, H_before = 0.0;
  // The momentum balance, if every record has it (else empty): mu_bottom referenced like mu; v_mean
  // (mean grain x velocity / V2) a plain mean.
  std::vector<double> mu_bottom, mu_bottom_err, v_mean, v_mean_err;
  double mu_bottom_before = 0.0, v_mean_before = 0.0;
};

struct StepFit {
  analysis::RelaxationFit mu, H;  // the paper's single exponentials (eqs. 1-2)
  // After the switch mu first rises (the elastic loading of the contacts near the wall, over ~0.01 d)
  // to a peak at x_peak, then relaxes. mu_peak: the single exponential fitted from the peak on (what
  // the paper's eq. 1 describes: the relaxation from the "sharp increase"). mu_two: two relaxations
  // fitted from the peak on (a fast one and a slow one, which may track H).
  double x_peak = 0.0;
  analysis::RelaxationFit mu_peak;
  double tau_mu_peak = 0.0, tau_mu_peak_err = 0.0;  // D_c(mu from the peak) / V2
  analysis::TwoRelaxationFit mu_two;
  bool mu_two_ok = false;                           // false if that fit could not be done (too few points, ...)
  double tau_mu_slow = 0.0, tau_mu_slow_err = 0.0;  // D_slow(mu) / V2
  double tau_mu = 0.0, tau_mu_err = 0.0;            // D_c(mu) / V2
  double tau_H = 0.0, tau_H_err = 0.0;              // D_c(H) / V2
  double tau_guess = 0.0;                           // the estimate used to size the run
  // If the curve has the momentum balance: one exponential on the whole record for the bottom-wall
  // traction (the layer's friction without the inertia of its acceleration) and for the mean grain
  // velocity (the relaxation of the velocity profile, the paper's mechanism, as one number).
  bool has_momentum = false;
  analysis::RelaxationFit mu_bottom, v_mean;
};

// Called after every realization (for progress and checkpoints): the realization index, the record,
// and the simulation as it stands (at V1, ready for the next step).
using RealizationObserver = std::function<void(int, const StepRecord&, const dem::Simulation&)>;

// tau_guess = c H sqrt(m/(P d)) from the layer's current thickness.
[[nodiscard]] double tau_guess(const dem::Simulation& sim, const StepOptions& options);

// Prepare the steady state at V1 on a new layer: experiments::prepare, shear at V_prepare for
// prepare_strain, drop to V1 and wait wait_tau * tau_guess.
[[nodiscard]] dem::Simulation prepare_steady(const dem::Scene& scene, const StepOptions& options);

// Time steps of the wait at V1 before each step: max(wait_tau tau, wait_slip / V1) / dt.
[[nodiscard]] std::int64_t wait_steps(const StepOptions& options, double tau, double dt);

// Time steps of each sample after the switch: the record (record_tau tau V2 of slip) cut at the union
// of `samples` uniform edges and `log_samples` log-spaced edges from first_slip, each edge rounded to
// a whole step; the same for every realization of a run (tau is the run's tau_guess).
[[nodiscard]] std::vector<std::int64_t> sample_steps(const StepOptions& options, double tau, double dt);

// Starting from a layer at V1: wait at V1 (wait_steps; the wait is recorded and mu_before, H_before
// measured), switch to V2, record (sample_steps), switch back to V1. tau is the run's tau_guess (fixed
// for the run so that every realization has the same sample grid). profile_bins > 0 also records
// velocity profiles; momentum_balance also records mu_bottom and v_mean (else they stay empty).
[[nodiscard]] StepRecord record_step(dem::Simulation& sim, const StepOptions& options, double tau);

// One phase of a velocity step run by another engine (e.g. LAMMPS, `gouge dem import-lammps`): the
// state at its start (index 0) and after each of its time steps (index n), as the slip since the phase
// began and mu, H. All three have the same length.
struct StepSeries {
  std::vector<double> slip, mu, H;
};

// The realization record_step makes, built from such per-step values instead of a Simulation: wait is
// the wait at V1 (wait_steps(options, tau, dt) steps), after is the record after the switch (the sum of
// sample_steps(options, tau, dt) steps); binned and averaged exactly as record_step bins its own run (no
// velocity profile). Throws dem::InvalidParameter naming the phase when a series has the wrong length.
[[nodiscard]] StepRecord record_from_steps(const StepOptions& options, double tau, double dt, const StepSeries& wait,
                                           const StepSeries& after);

// Ensemble average of records sampled on the same grid.
[[nodiscard]] StepCurve average(const std::vector<StepRecord>& records, int profile_bins);

// Fits of mu(x) and H(x), weighted by the ensemble spread (unweighted if one realization).
[[nodiscard]] StepFit fit_step(const StepCurve& curve, double V2, double tau_guess);

// Delete-one jackknife over the realizations of fit_step's results: each realization left out in turn, the
// others averaged and fitted exactly as fit_step fits all of them; the error of a quantity theta is
// sqrt((n - 1)/n * sum_i (theta_(i) - mean)^2). It contains what fit_step's per-sample weights leave out:
// a realization's deviation is correlated along its record (a layer's H wanders slowly), and
// realizations differ as wholes (layer to layer). Over time origins on one layer it still misses the
// spread between layers. An error is empty (std::nullopt) when n < 3 or when the quantity's fit failed
// for some subset (the two-exponential fit, the momentum balance where not recorded).
struct StepJackknife {
  int realizations = 0;
  std::optional<double> Dc_mu_err, Dc_H_err, Dc_mu_peak_err, Dc_mu_slow_err, Dc_mu_bottom_err, Dc_v_err;
  std::optional<double> mu2_err, H2_err;
};
[[nodiscard]] StepJackknife jackknife_step(const std::vector<StepRecord>& records, double V2, double tau_guess);

}  // namespace gouge::experiments
