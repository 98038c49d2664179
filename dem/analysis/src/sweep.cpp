// SPDX-License-Identifier: MIT
// Group-by-group scaling of a velocity-step sweep.
#include "gouge/analysis/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace gouge::analysis {

Relaxation with_slip_error(const Relaxation& r, double V2, double D_c_err) {
  Relaxation out = r;
  out.D_c_err = D_c_err;
  out.tau_err = D_c_err / V2;
  return out;
}

Estimate weighted_mean(std::span<const Estimate> estimates) {
  if (estimates.empty()) throw FitError("weighted_mean: no estimates");
  double w = 0.0, s = 0.0;
  for (const Estimate& e : estimates) {
    const double wi = e.err > 0 ? 1.0 / (e.err * e.err) : 0.0;
    w += wi;
    s += wi * e.value;
  }
  if (w == 0.0) {
    double mean = 0.0;
    for (const Estimate& e : estimates) mean += e.value / static_cast<double>(estimates.size());
    return {mean, not_measured};
  }
  return {s / w, std::sqrt(1.0 / w)};
}

double scatter_chi2(std::span<const Estimate> estimates, double mean) {
  double chi2 = 0.0;
  for (const Estimate& e : estimates)
    if (e.err > 0) chi2 += (e.value - mean) * (e.value - mean) / (e.err * e.err);
  return chi2;
}

double scale_factor(double chi2, double dof) { return dof > 0 ? std::sqrt(std::max(1.0, chi2 / dof)) : not_measured; }

bool usable_errors(std::span<const double> sigma) {
  return std::all_of(sigma.begin(), sigma.end(), [](double e) { return std::isfinite(e) && e > 0; });
}

bool ExponentFit::failed() const {
  return std::any_of(groups.begin(), groups.end(), [](const GroupExponent& g) { return !g.fit; });
}

ExponentFit fit_group_exponent(std::span<const GroupPoint> points) {
  std::map<std::pair<double, double>, std::vector<const GroupPoint*>> groups;
  for (const GroupPoint& p : points)
    if (std::isfinite(p.y) && p.y > 0) groups[{p.key1, p.key2}].push_back(&p);
  ExponentFit out;
  std::vector<Estimate> est;
  for (const auto& [key, members] : groups) {
    std::vector<double> x, y, s;
    std::set<double> distinct;
    for (const GroupPoint* p : members) {
      x.push_back(p->x);
      y.push_back(p->y);
      s.push_back(p->y_err);
      distinct.insert(p->x);
    }
    if (distinct.size() < 2) continue;
    GroupExponent g{key.first, key.second, std::nullopt, not_measured, x.size(), {}};
    const bool weighted = usable_errors(s);
    try {
      g.fit = fit_power_law(x, y, weighted ? std::span<const double>(s) : std::span<const double>{});
      // With only two points an unweighted fit has no residual: its error is undefined.
      g.exponent_err = (x.size() > 2 || weighted) ? g.fit->a_err : not_measured;
      est.push_back({g.fit->a, g.exponent_err});
    } catch (const FitError& e) {
      g.error = e.what();
    }
    out.groups.push_back(std::move(g));
  }
  if (!est.empty()) {
    out.value = weighted_mean(est);
    out.scale = scale_factor(scatter_chi2(est, out.value->value), static_cast<double>(est.size()) - 1.0);
  }
  return out;
}

namespace {

bool measured_tau(const Relaxation& r) { return std::isfinite(r.tau) && std::isfinite(r.tau_err); }

}  // namespace

std::vector<SweepState> sweep_states(std::span<const SweepCase> cases) {
  std::map<std::pair<double, double>, std::vector<const SweepCase*>> by_state;
  for (const SweepCase& c : cases) by_state[{c.P, c.H_target}].push_back(&c);
  std::vector<SweepState> states;
  for (const auto& [key, members] : by_state) {
    std::vector<Estimate> tau, H2;
    for (const SweepCase* c : members) {
      if (measured_tau(c->relaxation)) tau.push_back({c->relaxation.tau, c->relaxation.tau_err});
      H2.push_back({c->H2, c->H2_err});
    }
    if (tau.empty()) continue;
    states.push_back({key.first, key.second, weighted_mean(tau), weighted_mean(H2)});
  }
  return states;
}

SweepScaling fit_sweep_scaling(std::span<const SweepCase> cases) {
  SweepScaling out;
  std::vector<GroupPoint> a;
  for (const SweepCase& c : cases) a.push_back({c.P, c.H_target, c.V2, c.relaxation.D_c, c.relaxation.D_c_err});
  out.a = fit_group_exponent(a);
  const std::vector<SweepState> states = sweep_states(cases);
  std::vector<GroupPoint> b, h;
  for (const SweepState& s : states) {
    b.push_back({s.H_target, 1.0, s.P, s.tau.value, s.tau.err});
    h.push_back({s.P, 1.0, s.H2.value, s.tau.value, s.tau.err});
  }
  out.b = fit_group_exponent(b);
  out.h = fit_group_exponent(h);
  std::vector<double> x, y, s;
  for (const SweepCase& c : cases)
    if (measured_tau(c.relaxation)) {
      x.push_back(c.H2 * std::sqrt(1.0 / c.P));
      y.push_back(c.relaxation.tau);
      s.push_back(c.relaxation.tau_err);
    }
  out.c.points = x.size();
  out.c.weighted = usable_errors(s);
  try {
    out.c.fit = fit_proportional(x, y, out.c.weighted ? std::span<const double>(s) : std::span<const double>{});
    out.c.scale = scale_factor(out.c.fit->quality.chi2, out.c.fit->quality.dof);
  } catch (const FitError& e) {
    out.c.error = e.what();
  }
  return out;
}

}  // namespace gouge::analysis
