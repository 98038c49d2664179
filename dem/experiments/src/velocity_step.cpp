// SPDX-License-Identifier: MIT
// Velocity step: preparation, recording, ensemble average and exponential fits.
#include "gouge/experiments/velocity_step.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/observers.hpp"
#include "gouge/experiments/prepare.hpp"
#include "gouge/dem/steps.hpp"
#include "gouge/friction/granular.hpp"

namespace gouge::experiments {

namespace {

void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) throw dem::InvalidParameter(field, value, allowed, "step");
}

// Layer-resolved mean v_x of the gouge grains in units of V (observers.hpp: NaN in an empty bin).
std::vector<double> velocity_profile(const dem::Simulation& sim, int bins, double V) {
  std::vector<double> vx = experiments::velocity_profile(sim, bins).vx;
  for (double& v : vx) v /= V;
  return vx;
}

// Brings the wall from its current velocity to V: at once, or (ramp_steps > 0) log-linearly in time
// over ramp_steps steps, the velocity updated every step. A jump down relaxes the layer's stress, which
// only slip at the new velocity re-loads; a ramp slow against tau lets the layer follow.
void drop_to(dem::Simulation& sim, double V, std::int64_t ramp_steps) {
  const double V0 = sim.wall_velocity();
  if (ramp_steps > 0 && V0 > 0.0 && V > 0.0 && V0 != V) {
    const double rate = std::log(V / V0) / static_cast<double>(ramp_steps);
    for (std::int64_t n = 1; n <= ramp_steps; ++n) {
      sim.set_wall_velocity(V0 * std::exp(rate * static_cast<double>(n)));
      sim.step(1);
    }
  }
  sim.set_wall_velocity(V);
}

// n steps of sim, calling per_step(mu, H, grains) after each with the walls' state then. Without per_grain the
// state comes from run_probed, whose threads stop only every `piece` steps (stopping them at every step, as a
// loop of step(1) does, costs ~12 % of the time on two threads: dem_bench walls), and grains is null; with it
// the team stops after every step and grains is the simulation, for per-grain sums. The trajectory is that of
// step(n) either way.
template <class PerStep>
void steps_with_walls(dem::Simulation& sim, std::int64_t n, bool per_grain, PerStep&& per_step) {
  if (per_grain) {
    sim.run(
        n, [&](const dem::Simulation& s) { per_step(s.mu(), s.thickness(), &s); }, 1);
    return;
  }
  constexpr std::int64_t piece = 1000;  // probes kept between two calls of the observer
  sim.run_probed(
      n,
      [&](const dem::Simulation& s) {
        for (const dem::WallProbe& p : s.probes()) per_step(p.mu, p.thickness, static_cast<const dem::Simulation*>(nullptr));
      },
      std::min(n, piece));
}

// The record after the switch on `sim` (the layer or its copy): V2, then the samples.
void recording(dem::Simulation& sim, const StepOptions& o, double tau, StepRecord& rec);

}  // namespace

double bottom_wall_mu(const dem::Simulation& sim) {
  const auto f = sim.forces();
  const std::size_t b0 = sim.grains(), b1 = b0 + sim.bottom_wall_grains();
  double fx = 0.0;
  for (std::size_t p = b0; p < b1; ++p) fx += f[p].x();
  const auto& s = sim.scene();
  return fx / (s.P * s.L * s.L);
}

double mean_grain_velocity_x(const dem::Simulation& sim) {
  const auto v = sim.velocities();
  const std::size_t n = sim.grains();
  double sum = 0.0;
  for (std::size_t p = 0; p < n; ++p) sum += v[p].x();
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

void validate(const StepOptions& o) {
  require(o.V1 > 0 && std::isfinite(o.V1), "V1", o.V1, "> 0");
  require(o.V2 > 0 && std::isfinite(o.V2), "V2", o.V2, "> 0");
  require(o.V2 != o.V1, "V2", o.V2, "!= V1");
  require(o.V_prepare > 0 && std::isfinite(o.V_prepare), "V_prepare", o.V_prepare, "> 0");
  require(o.prepare_strain >= 0 && std::isfinite(o.prepare_strain), "prepare_strain", o.prepare_strain, ">= 0");
  require(o.wait_tau >= 0 && std::isfinite(o.wait_tau), "wait_tau", o.wait_tau, ">= 0");
  require(o.tau_coefficient > 0 && std::isfinite(o.tau_coefficient), "tau_coefficient", o.tau_coefficient, "> 0");
  require(o.record_tau > 0 && std::isfinite(o.record_tau), "record_tau", o.record_tau, "> 0");
  require(o.samples >= 10, "samples", o.samples, ">= 10");
  require(o.settle_slip >= 0 && std::isfinite(o.settle_slip), "settle_slip", o.settle_slip, ">= 0");
  require(o.ramp_tau >= 0 && std::isfinite(o.ramp_tau), "ramp_tau", o.ramp_tau, ">= 0");
  require(o.wait_slip >= 0 && std::isfinite(o.wait_slip), "wait_slip", o.wait_slip, ">= 0");
  require(o.before_samples >= 2, "before_samples", o.before_samples, ">= 2");
  require(o.log_samples >= 0 && o.log_samples <= 100000, "log_samples", o.log_samples, "in [0, 100000]");
  require(o.first_slip > 0 && std::isfinite(o.first_slip), "first_slip", o.first_slip, "> 0");
  require(o.realizations >= 1, "realizations", o.realizations, ">= 1");
  require(o.profile_bins >= 0 && o.profile_bins <= 1000, "profile_bins", o.profile_bins, "in [0, 1000]");
}

double tau_guess(const dem::Simulation& sim, const StepOptions& o) {
  const auto& s = sim.scene();
  return friction::relaxation_time(o.tau_coefficient, sim.thickness(), 1.0, s.m, s.P);  // DEM units: d = 1
}

dem::Simulation prepare_steady(const dem::Scene& scene, const StepOptions& o) {
  validate(o);
  dem::Simulation sim(scene);
  prepare(sim);
  sim.set_wall_velocity(o.V_prepare);
  const double slip = o.prepare_strain * sim.thickness();
  sim.step(dem::steps_for(slip / o.V_prepare, scene.dt));
  const double tau = tau_guess(sim, o);
  drop_to(sim, o.V1, dem::steps_for(o.ramp_tau * tau, scene.dt));
  sim.step(dem::steps_for(std::max(o.wait_tau * tau, o.settle_slip / o.V1), scene.dt));
  return sim;
}

std::int64_t wait_steps(const StepOptions& o, double tau, double dt) {
  return dem::steps_for(std::max(o.wait_tau * tau, o.wait_slip / o.V1), dt);
}

std::vector<std::int64_t> sample_steps(const StepOptions& o, double tau, double dt) {
  const double record_slip = o.record_tau * tau * o.V2, step_slip = o.V2 * dt;
  // The uniform grid: every sample the same whole number of steps (as without log samples).
  const std::int64_t per_sample = std::max<std::int64_t>(1, std::llround(record_slip / o.samples / step_slip));
  const std::int64_t total = per_sample * o.samples;
  std::vector<std::int64_t> edges;
  for (int k = 1; k <= o.samples; ++k) edges.push_back(per_sample * k);
  if (o.log_samples > 0 && o.first_slip < record_slip) {
    const double ratio = record_slip / o.first_slip;
    for (int j = 0; j < o.log_samples; ++j) {
      const double e = o.first_slip * std::pow(ratio, o.log_samples > 1 ? double(j) / (o.log_samples - 1) : 0.0);
      edges.push_back(std::clamp<std::int64_t>(std::llround(e / step_slip), 1, total));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<std::int64_t> lengths;
  std::int64_t prev = 0;
  for (std::int64_t e : edges) lengths.push_back(e - prev), prev = e;
  return lengths;
}

StepRecord record_step(dem::Simulation& sim, const StepOptions& o, double tau) {
  validate(o);
  const double dt = sim.scene().dt;
  StepRecord rec;
  // Wait at V1, recorded as before_samples equal-time means; mu_before and H_before are the means over
  // the second half of the wait (the first half lets the layer re-load after the drop to V1).
  const std::int64_t wait = wait_steps(o, tau, dt);
  sim.set_wall_velocity(o.V1);
  const double w0 = sim.slip();
  double mu_half = 0.0, H_half = 0.0, mub_half = 0.0, v_half = 0.0;
  std::int64_t n_half = 0, done = 0;
  for (int b = 0; b < o.before_samples; ++b) {
    const std::int64_t n_b = wait * (b + 1) / o.before_samples - wait * b / o.before_samples;
    const double start = sim.slip() - w0;
    double mu_sum = 0.0, H_sum = 0.0;
    steps_with_walls(sim, n_b, o.momentum_balance, [&](double mu, double H, const dem::Simulation* grains) {
      mu_sum += mu;
      H_sum += H;
      if (2 * done >= wait) {
        mu_half += mu, H_half += H, ++n_half;
        if (grains) mub_half += bottom_wall_mu(*grains), v_half += mean_grain_velocity_x(*grains);
      }
      ++done;
    });
    rec.wait_x.push_back(0.5 * (start + sim.slip() - w0));
    rec.wait_mu.push_back(n_b > 0 ? mu_sum / static_cast<double>(n_b) : sim.mu());
    rec.wait_H.push_back(n_b > 0 ? H_sum / static_cast<double>(n_b) : sim.thickness());
  }
  rec.mu_before = n_half > 0 ? mu_half / static_cast<double>(n_half) : sim.mu();
  rec.H_before = n_half > 0 ? H_half / static_cast<double>(n_half) : sim.thickness();
  if (o.momentum_balance) {
    rec.mu_bottom_before = n_half > 0 ? mub_half / static_cast<double>(n_half) : bottom_wall_mu(sim);
    rec.v_mean_before = (n_half > 0 ? v_half / static_cast<double>(n_half) : mean_grain_velocity_x(sim)) / o.V1;
  }

  // Switch and record: sample k is the mean over the k-th slip interval, placed at its midpoint. With
  // branch, on a copy (the engine's checkpoint, which continues bit-identically), and the layer itself
  // stays at V1.
  std::optional<dem::Simulation> copy;
  if (o.branch) {
    std::stringstream state(std::ios::in | std::ios::out | std::ios::binary);
    sim.save(state);
    copy.emplace(dem::Simulation::load(state));
  }
  dem::Simulation& run = copy ? *copy : sim;
  recording(run, o, tau, rec);
  if (!o.branch) drop_to(sim, o.V1, dem::steps_for(o.ramp_tau * tau, dt));
  return rec;
}

namespace {
void recording(dem::Simulation& sim, const StepOptions& o, double tau, StepRecord& rec) {
  const double dt = sim.scene().dt;
  sim.set_wall_velocity(o.V2);
  const std::vector<std::int64_t> lengths = sample_steps(o, tau, dt);
  const double x0 = sim.slip();
  rec.x.reserve(lengths.size());
  for (std::int64_t per_sample : lengths) {
    const double start = sim.slip() - x0;
    double mu_sum = 0.0, H_sum = 0.0, mub_sum = 0.0, v_sum = 0.0;
    steps_with_walls(sim, per_sample, o.momentum_balance, [&](double mu, double H, const dem::Simulation* grains) {
      mu_sum += mu, H_sum += H;
      if (grains) mub_sum += bottom_wall_mu(*grains), v_sum += mean_grain_velocity_x(*grains);
    });
    const double n_s = static_cast<double>(per_sample);
    rec.x.push_back(0.5 * (start + sim.slip() - x0));
    rec.mu.push_back(mu_sum / n_s);
    rec.H.push_back(H_sum / n_s);
    if (o.momentum_balance) {
      rec.mu_bottom.push_back(mub_sum / n_s);
      rec.v_mean.push_back(v_sum / n_s / o.V2);
    }
    if (o.profile_bins > 0) rec.profile.push_back(velocity_profile(sim, o.profile_bins, o.V2));
  }
}
}  // namespace

StepRecord record_from_steps(const StepOptions& o, double tau, double dt, const StepSeries& wait, const StepSeries& after) {
  validate(o);
  const std::int64_t nw = wait_steps(o, tau, dt);
  const std::vector<std::int64_t> lengths = sample_steps(o, tau, dt);
  std::int64_t na = 0;
  for (std::int64_t l : lengths) na += l;
  auto check = [](const StepSeries& s, std::int64_t steps, const char* phase) {
    const auto want = static_cast<std::size_t>(steps) + 1;
    if (s.slip.size() != want || s.mu.size() != want || s.H.size() != want)
      throw dem::InvalidParameter(
          std::string(phase) + ".slip/mu/H",
          std::to_string(s.slip.size()) + "/" + std::to_string(s.mu.size()) + "/" + std::to_string(s.H.size()) + " values",
          std::to_string(want) + " of each (the start and " + std::to_string(steps) + " steps)", "record_from_steps");
  };
  check(wait, nw, "wait at V1");
  check(after, na, "record after the switch");
  StepRecord rec;
  // The wait: before_samples equal-time means; mu_before, H_before over its second half (as record_step).
  double mu_half = 0.0, H_half = 0.0;
  std::int64_t n_half = 0;
  for (int b = 0; b < o.before_samples; ++b) {
    const std::int64_t a = nw * b / o.before_samples, e = nw * (b + 1) / o.before_samples;
    double mu_sum = 0.0, H_sum = 0.0;
    for (std::int64_t k = a; k < e; ++k) {
      const auto i = static_cast<std::size_t>(k + 1);  // the state after step k + 1 of the wait
      mu_sum += wait.mu[i];
      H_sum += wait.H[i];
      if (2 * k >= nw) mu_half += wait.mu[i], H_half += wait.H[i], ++n_half;
    }
    const auto ia = static_cast<std::size_t>(a), ie = static_cast<std::size_t>(e);
    rec.wait_x.push_back(0.5 * (wait.slip[ia] + wait.slip[ie]));
    rec.wait_mu.push_back(e > a ? mu_sum / static_cast<double>(e - a) : wait.mu[ie]);
    rec.wait_H.push_back(e > a ? H_sum / static_cast<double>(e - a) : wait.H[ie]);
  }
  const auto iw = static_cast<std::size_t>(nw);
  rec.mu_before = n_half > 0 ? mu_half / static_cast<double>(n_half) : wait.mu[iw];
  rec.H_before = n_half > 0 ? H_half / static_cast<double>(n_half) : wait.H[iw];
  // The record: sample k is the mean over the k-th slip interval, placed at its midpoint.
  std::size_t i = 0;
  for (std::int64_t per_sample : lengths) {
    const std::size_t start = i;
    double mu_sum = 0.0, H_sum = 0.0;
    for (std::int64_t n = 0; n < per_sample; ++n) {
      ++i;
      mu_sum += after.mu[i];
      H_sum += after.H[i];
    }
    rec.x.push_back(0.5 * (after.slip[start] + after.slip[i]));
    rec.mu.push_back(mu_sum / static_cast<double>(per_sample));
    rec.H.push_back(H_sum / static_cast<double>(per_sample));
  }
  return rec;
}

namespace {

// One averaged series of the records (n samples each, y(rec) their values): the mean of y_r(k) - ref(rec)
// plus the mean of ref(rec), and the standard error of y_r(k) - ref(rec) (zero for a single record). With
// ref = 0, the plain mean and standard error. Returns the mean of ref(rec).
template <class Y, class Ref>
double ensemble(const std::vector<StepRecord>& records, std::size_t n, Y y, Ref ref, std::vector<double>& mean,
                std::vector<double>& err) {
  const double r = static_cast<double>(records.size());
  double ref_mean = 0.0;
  for (const auto& rec : records) ref_mean += ref(rec) / r;
  mean.assign(n, 0.0);
  err.assign(n, 0.0);
  for (const auto& rec : records) {
    const std::vector<double>& v = y(rec);
    const double o = ref(rec);
    for (std::size_t k = 0; k < n; ++k) mean[k] += (v[k] - o) / r;
  }
  if (records.size() > 1) {
    for (const auto& rec : records) {
      const std::vector<double>& v = y(rec);
      const double o = ref(rec);
      for (std::size_t k = 0; k < n; ++k) {
        const double d = v[k] - o - mean[k];
        err[k] += d * d;
      }
    }
    for (std::size_t k = 0; k < n; ++k) err[k] = std::sqrt(err[k] / (r - 1.0) / r);
  }
  for (std::size_t k = 0; k < n; ++k) mean[k] += ref_mean;
  return ref_mean;
}

}  // namespace

StepCurve average(const std::vector<StepRecord>& records, int profile_bins) {
  StepCurve c;
  if (records.empty()) return c;
  const std::size_t n = records.front().x.size();
  const double r = static_cast<double>(records.size());
  c.realizations = static_cast<int>(records.size());
  for (const auto& rec : records)
    if (rec.x.size() != n)
      throw dem::InvalidParameter("records.x", std::to_string(rec.x.size()) + " samples",
                                  std::to_string(n) + " samples in every record (as in the first)", "average");
  c.x.assign(n, 0.0);
  for (const auto& rec : records)
    for (std::size_t k = 0; k < n; ++k) c.x[k] += rec.x[k] / r;
  // Each realization is referenced to its own pre-step mean (mu_before, H_before): a layer's thickness
  // differs from one realization to the next by more than it changes in the step, and that offset is
  // common to the whole record. The curve is mean(y_r(x) - y_before_r) + mean(y_before); its standard
  // error is that of the referenced records.
  const auto none = [](const StepRecord&) { return 0.0; };
  c.mu_before = ensemble(
      records, n, [](const StepRecord& rec) -> const std::vector<double>& { return rec.mu; },
      [](const StepRecord& rec) { return rec.mu_before; }, c.mu, c.mu_err);
  c.H_before = ensemble(
      records, n, [](const StepRecord& rec) -> const std::vector<double>& { return rec.H; },
      [](const StepRecord& rec) { return rec.H_before; }, c.H, c.H_err);
  // The wait traces: plain means and standard errors over realizations (not referenced: they are what
  // shows whether mu and H are stationary before the switch).
  const std::size_t nw = records.front().wait_x.size();
  if (nw > 0 &&
      std::all_of(records.begin(), records.end(), [nw](const StepRecord& rec) { return rec.wait_x.size() == nw; })) {
    c.wait_x.assign(nw, 0.0);
    for (const auto& rec : records)
      for (std::size_t k = 0; k < nw; ++k) c.wait_x[k] += rec.wait_x[k] / r;
    ensemble(
        records, nw, [](const StepRecord& rec) -> const std::vector<double>& { return rec.wait_mu; }, none, c.wait_mu,
        c.wait_mu_err);
    ensemble(
        records, nw, [](const StepRecord& rec) -> const std::vector<double>& { return rec.wait_H; }, none, c.wait_H,
        c.wait_H_err);
  }
  // The momentum balance, if every record has it (records made before it was measured do not).
  if (std::all_of(records.begin(), records.end(),
                  [n](const StepRecord& rec) { return rec.mu_bottom.size() == n && rec.v_mean.size() == n; }) &&
      n > 0) {
    c.mu_bottom_before = ensemble(
        records, n, [](const StepRecord& rec) -> const std::vector<double>& { return rec.mu_bottom; },
        [](const StepRecord& rec) { return rec.mu_bottom_before; }, c.mu_bottom, c.mu_bottom_err);
    ensemble(
        records, n, [](const StepRecord& rec) -> const std::vector<double>& { return rec.v_mean; }, none, c.v_mean,
        c.v_mean_err);
    for (const auto& rec : records) c.v_mean_before += rec.v_mean_before / r;
  }
  if (profile_bins > 0 && !records.front().profile.empty()) {
    c.profile.assign(n, std::vector<double>(static_cast<std::size_t>(profile_bins), 0.0));
    for (const auto& rec : records)
      for (std::size_t k = 0; k < n; ++k)
        for (int b = 0; b < profile_bins; ++b)
          c.profile[k][static_cast<std::size_t>(b)] += rec.profile[k][static_cast<std::size_t>(b)] / r;
    for (int b = 0; b < profile_bins; ++b) c.profile_z.push_back((b + 0.5) / profile_bins);
  }
  return c;
}

StepFit fit_step(const StepCurve& curve, double V2, double tau_guess) {
  StepFit f;
  f.tau_guess = tau_guess;
  // Weighted by the ensemble spread; with one realization (no spread) the fit is unweighted and its
  // errors come from the residual variance. A zero spread at some sample (impossible with real noise)
  // would make the weights infinite, so it falls back to unweighted as well.
  const bool weighted = curve.realizations > 1 &&
                        std::all_of(curve.mu_err.begin(), curve.mu_err.end(), [](double e) { return e > 0; }) &&
                        std::all_of(curve.H_err.begin(), curve.H_err.end(), [](double e) { return e > 0; });
  f.mu = analysis::fit_relaxation(curve.x, curve.mu,
                                  weighted ? std::span<const double>(curve.mu_err) : std::span<const double>{});
  f.H = analysis::fit_relaxation(curve.x, curve.H,
                                 weighted ? std::span<const double>(curve.H_err) : std::span<const double>{});
  // The peak of mu within the first fifth of the record: the end of the elastic loading after the switch.
  std::size_t k_peak = 0;
  const double x_end = curve.x.empty() ? 0.0 : curve.x.back();
  for (std::size_t k = 0; k < curve.x.size() && curve.x[k] <= 0.2 * x_end; ++k)
    if (curve.mu[k] > curve.mu[k_peak]) k_peak = k;
  f.x_peak = curve.x.empty() ? 0.0 : curve.x[k_peak];
  const auto from_peak = [&](const std::vector<double>& v) { return std::span<const double>(v).subspan(k_peak); };
  const std::span<const double> mu_err_peak = weighted ? from_peak(curve.mu_err) : std::span<const double>{};
  f.mu_peak = analysis::fit_relaxation(from_peak(curve.x), from_peak(curve.mu), mu_err_peak);
  f.tau_mu_peak = f.mu_peak.D_c / V2;
  f.tau_mu_peak_err = f.mu_peak.D_c_err / V2;
  try {
    f.mu_two = analysis::fit_two_relaxations(from_peak(curve.x), from_peak(curve.mu), mu_err_peak);
    f.mu_two_ok = true;
    f.tau_mu_slow = f.mu_two.D_slow / V2;
    f.tau_mu_slow_err = f.mu_two.D_slow_err / V2;
  } catch (const analysis::FitError&) {
    f.mu_two_ok = false;  // reported as null; the single-exponential fits stand
  }
  if (!curve.mu_bottom.empty()) {
    const bool w = weighted &&
                   std::all_of(curve.mu_bottom_err.begin(), curve.mu_bottom_err.end(), [](double e) { return e > 0; }) &&
                   std::all_of(curve.v_mean_err.begin(), curve.v_mean_err.end(), [](double e) { return e > 0; });
    try {
      f.mu_bottom = analysis::fit_relaxation(curve.x, curve.mu_bottom,
                                             w ? std::span<const double>(curve.mu_bottom_err) : std::span<const double>{});
      f.v_mean = analysis::fit_relaxation(curve.x, curve.v_mean,
                                          w ? std::span<const double>(curve.v_mean_err) : std::span<const double>{});
      f.has_momentum = true;
    } catch (const analysis::FitError&) {
      f.has_momentum = false;  // reported as null; the fits of mu and H stand
    }
  }
  f.tau_mu = f.mu.D_c / V2;
  f.tau_mu_err = f.mu.D_c_err / V2;
  f.tau_H = f.H.D_c / V2;
  f.tau_H_err = f.H.D_c_err / V2;
  return f;
}

StepJackknife jackknife_step(const std::vector<StepRecord>& records, double V2, double tau_guess) {
  StepJackknife jk;
  const std::size_t n = records.size();
  jk.realizations = static_cast<int>(n);
  if (n < 3) return jk;
  // Per quantity: the n leave-one-out values; a quantity missing from some subset's fit gets no error.
  enum Q : std::size_t { mu, H, peak, slow, bottom, v, mu2, H2, n_q };
  std::vector<std::vector<double>> theta(n_q);
  std::vector<StepRecord> rest;
  rest.reserve(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    rest.clear();
    for (std::size_t k = 0; k < n; ++k)
      if (k != i) rest.push_back(records[k]);
    StepFit f;
    try {
      f = fit_step(average(rest, 0), V2, tau_guess);
    } catch (const analysis::FitError&) {
      continue;  // this subset's fits of mu and H failed: every quantity stays short of n values
    }
    theta[mu].push_back(f.mu.D_c);
    theta[H].push_back(f.H.D_c);
    theta[peak].push_back(f.mu_peak.D_c);
    theta[mu2].push_back(f.mu.y_inf);
    theta[H2].push_back(f.H.y_inf);
    if (f.mu_two_ok) theta[slow].push_back(f.mu_two.D_slow);
    if (f.has_momentum) {
      theta[bottom].push_back(f.mu_bottom.D_c);
      theta[v].push_back(f.v_mean.D_c);
    }
  }
  const auto error = [n](const std::vector<double>& t) -> std::optional<double> {
    if (t.size() != n) return std::nullopt;
    double mean = 0.0;
    for (double x : t) mean += x / static_cast<double>(n);
    double ss = 0.0;
    for (double x : t) ss += (x - mean) * (x - mean);
    return std::sqrt(static_cast<double>(n - 1) / static_cast<double>(n) * ss);
  };
  jk.Dc_mu_err = error(theta[mu]);
  jk.Dc_H_err = error(theta[H]);
  jk.Dc_mu_peak_err = error(theta[peak]);
  jk.Dc_mu_slow_err = error(theta[slow]);
  jk.Dc_mu_bottom_err = error(theta[bottom]);
  jk.Dc_v_err = error(theta[v]);
  jk.mu2_err = error(theta[mu2]);
  jk.H2_err = error(theta[H2]);
  return jk;
}

}  // namespace gouge::experiments
