// SPDX-License-Identifier: MIT
// Steady-shear averages (see steady_shear.hpp).
#include "gouge/experiments/steady_shear.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "gouge/analysis/fits.hpp"
#include "gouge/dem/errors.hpp"
#include "gouge/friction/granular.hpp"

namespace gouge::experiments {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) throw dem::InvalidParameter(field, value, allowed, "steady shear");
}

void check(const ShearLoading& l) {
  require(std::isfinite(l.V), "V", l.V, "finite");
  require(l.P > 0 && std::isfinite(l.P), "P", l.P, "> 0");
  require(l.m > 0 && std::isfinite(l.m), "m", l.m, "> 0");
}

SteadyMean mean_of(const std::vector<double>& s, const SteadyShearOptions& o) {
  SteadyMean r;
  r.n = static_cast<std::int64_t>(s.size());
  if (s.empty()) {
    r.mean = r.std = nan;
    return r;
  }
  double m = 0.0;
  for (double v : s) m += v;
  m /= static_cast<double>(s.size());
  double q = 0.0;
  for (double v : s) q += (v - m) * (v - m);
  r.mean = m;
  r.std = std::sqrt(q / static_cast<double>(s.size()));
  if (r.n >= o.min_samples_for_error) r.err = analysis::batch_mean(s, o.batches).std_error;
  return r;
}

SteadyMean mean_of(const RunningMean& s) {
  SteadyMean r;
  r.n = s.n;
  r.mean = s.n > 0 ? s.mean : nan;
  r.std = s.n > 0 ? s.stddev() : nan;
  return r;
}

}  // namespace

double inertial_number(const ShearLoading& loading, double H) {
  return friction::inertial_number(std::abs(loading.V), H, /*d=*/1.0, loading.m, loading.P);
}

SteadyShear steady_shear(std::span<const ShearSample> series, const ShearLoading& loading, const SteadyShearOptions& o) {
  check(loading);
  require(o.transient_strain >= 0 && std::isfinite(o.transient_strain), "transient_strain", o.transient_strain, ">= 0");
  require(o.batches >= 2, "batches", o.batches, ">= 2");
  require(o.min_samples_for_error >= o.batches, "min_samples_for_error", static_cast<double>(o.min_samples_for_error),
          ">= batches");
  std::vector<double> mu, H, cpa;
  for (const ShearSample& s : series)
    if (s.strain >= o.transient_strain) {
      mu.push_back(s.mu);
      H.push_back(s.H);
      cpa.push_back(s.contacts_per_particle);
    }
  SteadyShear r;
  r.samples = static_cast<std::int64_t>(mu.size());
  r.mu = mean_of(mu, o);
  r.H = mean_of(H, o);
  r.contacts_per_particle = mean_of(cpa, o);
  r.inertial_number = r.samples > 0 ? inertial_number(loading, r.H.mean) : nan;
  return r;
}

void RunningMean::add(double x) {
  ++n;
  const double d = x - mean;
  mean += d / static_cast<double>(n);
  m2 += d * (x - mean);
}

double RunningMean::stddev() const { return n < 2 ? 0.0 : std::sqrt(m2 / static_cast<double>(n)); }

SteadyShearAverage::SteadyShearAverage(double transient_strain, double H0, State state)
    : transient_strain_(transient_strain), H0_(H0), state_(state) {
  require(transient_strain >= 0 && std::isfinite(transient_strain), "transient_strain", transient_strain, ">= 0");
  require(H0 > 0 && std::isfinite(H0), "H0", H0, "> 0");
}

bool SteadyShearAverage::add(const ShearSample& s) {
  if (!(s.strain >= transient_strain_)) return false;
  state_.mu.add(s.mu);
  state_.H.add(s.H);
  state_.contacts_per_particle.add(s.contacts_per_particle);
  return true;
}

void SteadyShearAverage::operator()(const dem::Simulation& sim) {
  add({std::abs(sim.slip()) / H0_, sim.mu(), sim.thickness(), sim.contacts_per_particle()});
}

SteadyShear SteadyShearAverage::result(const ShearLoading& loading) const {
  check(loading);
  SteadyShear r;
  r.samples = state_.mu.n;
  r.mu = mean_of(state_.mu);
  r.H = mean_of(state_.H);
  r.contacts_per_particle = mean_of(state_.contacts_per_particle);
  r.inertial_number = r.samples > 0 ? inertial_number(loading, r.H.mean) : nan;
  return r;
}

}  // namespace gouge::experiments
