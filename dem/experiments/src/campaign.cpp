// SPDX-License-Identifier: MIT
// Velocity-step campaign analysis: layer-averaged cases, relaxation fits with flags, jackknife over layers,
// scaling fits and the time- against slip-controlled hypotheses.
#include "gouge/experiments/campaign.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace gouge::experiments {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The record of layer `r` at origin `o` for V2, or null.
const BranchRecord* branch(const LayerRecord& r, std::size_t o, double V2) {
  for (const auto& b : r.origins[o].branches)
    if (b.V2 == V2) return &b;
  return nullptr;
}

std::string case_name(const CaseCurve& c) {
  std::ostringstream os;
  os << c.group << " V2=" << c.V2;
  return os.str();
}

bool determined(const analysis::Flags& f) {
  using analysis::Flag;
  return !f.has(Flag::at_bound) && !f.has(Flag::unresolved) && !f.has(Flag::wrong_sign);
}

void add_measure(CaseAnalysis& a, const std::string& name, const std::optional<analysis::ModeFit>& f, std::size_t mode) {
  Measure m;
  m.name = name;
  if (f && f->modes.size() > mode) {
    m.ok = true;
    m.D = f->modes[mode].D;
    m.D_err = f->modes[mode].D_err;
    m.usable = analysis::usable(*f);
    m.determined = determined(f->flags);
    m.reasons = analysis::describe(*f);
    for (const auto& r : f->refits) {
      if (r.fraction >= 1.0) continue;
      m.refit_fraction.push_back(r.fraction);
      m.refit_D.push_back(r.ok && r.modes.size() > mode ? r.modes[mode].D : nan);
    }
  } else {
    m.reasons = "the fit could not be done";
  }
  a.measures.push_back(m);
}

void add_half(CaseAnalysis& a, const std::string& name, const std::optional<analysis::HalfRelaxation>& h) {
  Measure m;
  m.name = name;
  if (h) {
    m.ok = true;
    m.D = h->x_half;
    m.D_err = h->x_half_err;
    m.usable = !h->flags.any();
    m.determined = determined(h->flags);
    m.reasons = analysis::describe(h->flags);
  } else {
    m.reasons = "the half-relaxation slip could not be measured";
  }
  a.measures.push_back(m);
}

// The window check of every mode measure of case `a` by the jackknife over its layers: rep[k] holds the
// measures without layer k. Raises window_limited on the measure (usable = false, reason appended).
void jackknife_window_check(CaseAnalysis& a, const std::vector<std::vector<Measure>>& rep, const CaseAnalysisOptions& o) {
  const double n = static_cast<double>(rep.size());
  for (std::size_t m = 0; m < a.measures.size(); ++m) {
    Measure& me = a.measures[m];
    if (!me.ok || me.refit_D.empty()) continue;
    std::ostringstream why;
    for (std::size_t f = 0; f < me.refit_D.size(); ++f) {
      std::ostringstream label;
      label << "D on the first " << std::lround(100.0 * me.refit_fraction[f]) << " % of the window";
      const std::string part = label.str();
      if (!std::isfinite(me.refit_D[f])) {
        why << (why.str().empty() ? "" : "; ") << "window_limited: the refit of " << part << " failed";
        continue;
      }
      if (rep.size() < 3) {
        why << (why.str().empty() ? "" : "; ") << "window_limited: " << part
            << " not checked (fewer than 3 layers for the jackknife)";
        continue;
      }
      // Jackknife error of the difference refit - full over the layers.
      std::vector<double> diff;
      for (const auto& r : rep) {
        const Measure& q = r[m];
        if (!q.ok || q.refit_D.size() != me.refit_D.size() || !std::isfinite(q.refit_D[f]) || !std::isfinite(q.D)) break;
        diff.push_back(q.refit_D[f] - q.D);
      }
      if (diff.size() != rep.size()) {
        why << (why.str().empty() ? "" : "; ") << "window_limited: " << part
            << " not checked (a layer's deletion could not be refitted)";
        continue;
      }
      double mean = 0.0, ss = 0.0;
      for (double d : diff) mean += d / n;
      for (double d : diff) ss += (d - mean) * (d - mean);
      const double sd = std::sqrt((n - 1.0) / n * ss);
      const double delta = me.refit_D[f] - me.D;
      if (std::abs(delta) > o.window_sigmas * sd && std::abs(delta) > o.fit.window_rel_tol * me.D)
        why << (why.str().empty() ? "" : "; ") << "window_limited: " << part << " " << me.refit_D[f] << " against " << me.D
            << " on all of it: the difference " << delta << " +- " << sd << " (jackknife over layers) exceeds "
            << o.window_sigmas << " sigma";
    }
    if (!why.str().empty()) {
      me.usable = false;
      if (!me.reasons.empty()) me.reasons += "; ";
      me.reasons += why.str();
    }
  }
}

}  // namespace

const std::vector<std::string>& measure_names() {
  static const std::vector<std::string> names{"H.1",       "H.2.fast", "H.2.slow", "mu.1",    "mu.2.fast",
                                              "mu.2.slow", "v.1",      "H.half",   "mu.half", "v.half"};
  return names;
}

CaseCurve average_case(const LayerGroup& g, double V2, const std::vector<int>& use, const StationarityOptions& st) {
  CaseCurve c;
  c.group = g.name;
  c.V1 = g.protocol.V1;
  c.V2 = V2;
  c.P = g.scene.P;
  c.L = g.scene.L;
  c.H_target = g.scene.H;
  c.m = g.scene.m;
  // Per layer: the mean over its origins of the referenced records.
  struct LayerMean {
    std::vector<double> H, mu, mu_top, mu_bottom, v;
    double H_before = 0.0, mu_before = 0.0, mu_top_before = 0.0, mu_bottom_before = 0.0;
  };
  std::vector<LayerMean> means;
  for (int li : use) {
    const LayerRecord& r = g.layers.at(static_cast<std::size_t>(li));
    if (st.window_slip <= 0.0 && !r.gate.passed) {
      std::ostringstream os;
      os << "layer seed " << r.seed << ": stationarity gate not passed (drift of H " << r.gate.drift_H << " +- "
         << r.gate.drift_H_err << ", of mu " << r.gate.drift_mu << " +- " << r.gate.drift_mu_err << " over the last "
         << r.gate.window_slip << " d after " << r.gate.extensions << " extensions)";
      c.excluded.push_back(os.str());
      continue;
    }
    LayerMean m;
    int n = 0;
    for (std::size_t o = 0; o < r.origins.size(); ++o) {
      const BranchRecord* b = branch(r, o, V2);
      if (!b) continue;
      if (st.window_slip > 0.0) {
        const GateResult gs = stationarity_correlated(r.v1, r.origins[o].slip, st.window_slip, st.sigma);
        if (!gs.passed) {
          std::ostringstream os;
          os << "layer seed " << r.seed << ", origin at " << r.origins[o].slip << " d: not stationary (over the "
             << st.window_slip << " d before it, drift of H " << gs.drift_H << " +- " << gs.drift_H_err << ", of mu "
             << gs.drift_mu << " +- " << gs.drift_mu_err << ", errors from the trace's correlated fluctuations)";
          c.excluded.push_back(os.str());
          continue;
        }
      }
      const Trace& t = b->after;
      const OriginRecord& org = r.origins[o];
      if (c.x.empty()) c.x = t.x, c.t = t.t;
      if (t.x.size() != c.x.size())
        throw analysis::FitError("case " + g.name + ": the layers' sample grids differ (another protocol?)");
      const std::size_t k = t.x.size();
      if (m.H.empty())
        m.H.assign(k, 0.0), m.mu.assign(k, 0.0), m.mu_top.assign(k, 0.0), m.mu_bottom.assign(k, 0.0), m.v.assign(k, 0.0);
      for (std::size_t i = 0; i < k; ++i) {
        m.H[i] += t.H[i] - org.H_before;
        m.mu[i] += t.mu[i] - org.mu_before;
        m.mu_top[i] += t.mu_top[i] - org.mu_top_before;
        m.mu_bottom[i] += t.mu_bottom[i] - org.mu_bottom_before;
        m.v[i] += t.v[i];
      }
      m.H_before += org.H_before, m.mu_before += org.mu_before;
      m.mu_top_before += org.mu_top_before, m.mu_bottom_before += org.mu_bottom_before;
      ++n;
    }
    if (n == 0) continue;
    c.origins = n;
    const double w = 1.0 / n;
    for (auto* v : {&m.H, &m.mu, &m.mu_top, &m.mu_bottom, &m.v})
      for (double& e : *v) e *= w;
    m.H_before *= w, m.mu_before *= w, m.mu_top_before *= w, m.mu_bottom_before *= w;
    means.push_back(std::move(m));
    c.layers.push_back(li);
  }
  if (means.empty()) throw analysis::FitError("case " + g.name + ": no stationary layer");
  const double n = static_cast<double>(means.size());
  auto mean_err = [&](double LayerMean::*f, double& mean, double& err) {
    mean = 0.0, err = 0.0;
    for (const auto& m : means) mean += m.*f / n;
    for (const auto& m : means) err += (m.*f - mean) * (m.*f - mean);
    err = means.size() > 1 ? std::sqrt(err / (n - 1.0) / n) : 0.0;
  };
  double dummy = 0.0;
  mean_err(&LayerMean::H_before, c.H, c.H_err);
  mean_err(&LayerMean::mu_before, c.mu_before, c.mu_before_err);
  double top_before = 0.0, bottom_before = 0.0;
  mean_err(&LayerMean::mu_top_before, top_before, dummy);
  mean_err(&LayerMean::mu_bottom_before, bottom_before, dummy);
  auto series = [&](std::vector<double> LayerMean::*f, double offset, Series& s) {
    const std::size_t k = c.x.size();
    s.y.assign(k, 0.0), s.err.assign(k, 0.0);
    for (const auto& m : means)
      for (std::size_t i = 0; i < k; ++i) s.y[i] += (m.*f)[i] / n;
    if (means.size() > 1)
      for (std::size_t i = 0; i < k; ++i) {
        double v = 0.0;
        for (const auto& m : means) v += ((m.*f)[i] - s.y[i]) * ((m.*f)[i] - s.y[i]);
        s.err[i] = std::sqrt(v / (n - 1.0) / n);
      }
    for (double& y : s.y) y += offset;
  };
  series(&LayerMean::H, c.H, c.H_curve);
  series(&LayerMean::mu, c.mu_before, c.mu);
  series(&LayerMean::mu_top, top_before, c.mu_top);
  series(&LayerMean::mu_bottom, bottom_before, c.mu_bottom);
  series(&LayerMean::v, 0.0, c.v);
  return c;
}

CaseAnalysis analyse_case(const CaseCurve& c, const CaseAnalysisOptions& o, bool window_checks) {
  CaseAnalysis a;
  a.curve = c;
  analysis::ModeFitOptions fo = o.fit;
  fo.window_check = window_checks && o.fit.window_check;
  if (o.jackknife_window_check) fo.window_refit_flags = false;
  // With one layer there is no spread: unweighted fits (errors from the residuals).
  const bool weighted = c.layers.size() > 1;
  auto sigma = [&](const Series& s) { return weighted ? std::span<const double>(s.err) : std::span<const double>(); };
  auto fit = [&](const char* what, const Series& s, int modes, analysis::ModeFitOptions opt,
                 std::optional<analysis::ModeFit>& out) {
    try {
      out = analysis::fit_modes(c.x, s.y, sigma(s), modes, opt);
    } catch (const analysis::FitError& e) {
      a.failures.push_back(std::string(what) + ": " + e.what());
    }
  };
  auto half = [&](const char* what, const Series& s, analysis::HalfRelaxationOptions opt,
                  std::optional<analysis::HalfRelaxation>& out) {
    try {
      out = analysis::half_relaxation_slip(c.x, s.y, sigma(s), opt);
    } catch (const analysis::FitError& e) {
      a.failures.push_back(std::string(what) + ": " + e.what());
    }
  };
  analysis::ModeFitOptions mono = fo;
  mono.monotone = true;
  fit("H, one mode", c.H_curve, 1, mono, a.H1);
  fit("H, two modes", c.H_curve, 2, mono, a.H2);
  fit("v, one mode", c.v, 1, mono, a.v1);
  a.mu_x_min = o.mu_start_min;
  if (a.v1 && !a.v1->modes.empty()) a.mu_x_min = std::max(a.mu_x_min, o.mu_start_in_Dv * a.v1->modes[0].D);
  analysis::ModeFitOptions mu = fo;
  mu.x_min = a.mu_x_min;
  fit("mu, one mode", c.mu, 1, mu, a.mu1);
  fit("mu, two modes", c.mu, 2, mu, a.mu2);
  half("H, half relaxation", c.H_curve, o.half, a.H_half);
  analysis::HalfRelaxationOptions mh = o.half;
  mh.x_min = a.mu_x_min;
  half("mu, half relaxation", c.mu, mh, a.mu_half);
  half("v, half relaxation", c.v, o.half, a.v_half);
  add_measure(a, "H.1", a.H1, 0);
  add_measure(a, "H.2.fast", a.H2, 0);
  add_measure(a, "H.2.slow", a.H2, 1);
  add_measure(a, "mu.1", a.mu1, 0);
  add_measure(a, "mu.2.fast", a.mu2, 0);
  add_measure(a, "mu.2.slow", a.mu2, 1);
  add_measure(a, "v.1", a.v1, 0);
  add_half(a, "H.half", a.H_half);
  add_half(a, "mu.half", a.mu_half);
  add_half(a, "v.half", a.v_half);
  return a;
}

CampaignAnalysis analyse_campaign(const std::vector<LayerGroup>& groups, const CaseAnalysisOptions& o) {
  CampaignAnalysis out;
  const std::size_t nm = measure_names().size();
  struct CaseRef {
    std::size_t group;
    double V2;
  };
  std::vector<CaseRef> refs;
  // replicate[case][layer position in the case] = the measures without that layer (NaN where a fit failed)
  std::vector<std::vector<std::vector<double>>> replicate;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const LayerGroup& g = groups[gi];
    std::vector<int> all;
    for (std::size_t li = 0; li < g.layers.size(); ++li) all.push_back(static_cast<int>(li));
    for (double V2 : g.protocol.V2) {
      CaseAnalysis a;
      try {
        a = analyse_case(average_case(g, V2, all, o.stationarity), o);
      } catch (const analysis::FitError& e) {
        continue;  // no usable layer for this case
      }
      std::vector<std::vector<double>> reps;
      std::vector<std::vector<Measure>> rep_measures;  // for the window check
      std::vector<double> err(nm, nan);
      std::vector<std::string> undetermined(nm);  // per measure: the deletions whose fit left D undetermined
      const std::vector<int> used = a.curve.layers;
      if (used.size() >= 3) {
        for (std::size_t k = 0; k < used.size(); ++k) {
          std::vector<int> keep;
          for (std::size_t q = 0; q < used.size(); ++q)
            if (q != k) keep.push_back(used[q]);
          std::vector<double> d(nm, nan);
          std::vector<Measure> ms(nm);
          try {
            const CaseAnalysis r = analyse_case(average_case(g, V2, keep, o.stationarity), o, o.jackknife_window_check);
            for (std::size_t m = 0; m < nm; ++m) {
              if (r.measures[m].ok) ms[m] = r.measures[m];
              // The spread of replicates at a search bound or without a significant amplitude says nothing
              // about the error of D: such a case has no jackknife error.
              if (r.measures[m].determined) {
                d[m] = r.measures[m].D;
              } else if (r.measures[m].ok) {
                std::ostringstream os;
                os << (undetermined[m].empty() ? "" : " and ") << "of the layer of seed "
                   << g.layers[static_cast<std::size_t>(used[k])].seed << " (D = " << r.measures[m].D << ")";
                undetermined[m] += os.str();
              }
            }
          } catch (const analysis::FitError&) {
          }
          reps.push_back(d);
          rep_measures.push_back(std::move(ms));
        }
        const double n = static_cast<double>(used.size());
        for (std::size_t m = 0; m < nm; ++m) {
          double mean = 0.0;
          bool ok = true;
          for (const auto& d : reps) ok = ok && std::isfinite(d[m]), mean += d[m] / n;
          if (!ok) continue;
          double s = 0.0;
          for (const auto& d : reps) s += (d[m] - mean) * (d[m] - mean);
          err[m] = std::sqrt((n - 1.0) / n * s);
        }
      }
      if (o.jackknife_window_check) jackknife_window_check(a, rep_measures, o);
      refs.push_back({gi, V2});
      replicate.push_back(std::move(reps));
      for (std::size_t m = 0; m < nm; ++m) {
        if (undetermined[m].empty()) continue;
        Measure& me = a.measures[m];
        me.usable = false;
        me.reasons += std::string(me.reasons.empty() ? "" : "; ") + "unstable: the deletion " + undetermined[m] +
                      " leaves the fit at a bound or unresolved or of the wrong sign: no jackknife error over layers";
      }
      out.jackknife_err.push_back(err);
      out.cases.push_back(std::move(a));
    }
  }

  for (std::size_t m = 0; m < nm; ++m) {
    MeasureScaling s;
    s.measure = measure_names()[m];
    std::vector<std::size_t> point_case;
    for (std::size_t ci = 0; ci < out.cases.size(); ++ci) {
      const CaseAnalysis& a = out.cases[ci];
      const Measure& me = a.measures[m];
      const double jk = out.jackknife_err[ci][m];
      std::ostringstream why;
      if (!me.usable)
        why << (me.reasons.empty() ? std::string("not measured") : me.reasons);
      else if (!std::isfinite(jk))
        why << "no jackknife error (fewer than 3 layers, or a deletion's fit failed)";
      if (!why.str().empty()) {
        s.excluded.push_back(case_name(a.curve) + ": " + why.str());
        continue;
      }
      analysis::ScalingPoint p;
      p.V2 = a.curve.V2;
      p.P = a.curve.P;
      p.H = a.curve.H;
      p.D = me.D;
      p.D_err = jk;
      for (int li : a.curve.layers) p.clusters.push_back(static_cast<int>(1000 * refs[ci].group) + li);
      s.points.push_back(p);
      s.point_cases.push_back(case_name(a.curve));
      point_case.push_back(ci);
    }
    // A point without one layer: that layer's replicate of the case.
    const analysis::PointRefit refit = [&](std::size_t index, int left_out) -> std::optional<analysis::ScalingPoint> {
      const std::size_t ci = point_case[index];
      const auto& layers = out.cases[ci].curve.layers;
      const int li = left_out % 1000;
      for (std::size_t k = 0; k < layers.size(); ++k)
        if (layers[k] == li) {
          const double D = replicate[ci][k][m];
          if (!std::isfinite(D) || D <= 0.0) throw analysis::FitError("a replicate's fit failed");
          analysis::ScalingPoint p = s.points[index];
          p.D = D;
          return p;
        }
      return s.points[index];
    };
    if (s.points.size() >= 2) {
      // The thickness of a case is measured, so it always differs a little between cases; an exponent of H is
      // identified only when H spans a real range (min_H_span), else H is held at the points' geometric mean in
      // the joint fit (h reported as not identified) and the hypotheses still use each case's own H.
      double lo = s.points.front().H, hi = lo, log_mean = 0.0;
      for (const auto& p : s.points) lo = std::min(lo, p.H), hi = std::max(hi, p.H), log_mean += std::log(p.H);
      log_mean /= static_cast<double>(s.points.size());
      const bool fit_h = hi / lo >= o.min_H_span;
      const auto joint_points = [fit_h, log_mean](std::span<const analysis::ScalingPoint> pts) {
        std::vector<analysis::ScalingPoint> q(pts.begin(), pts.end());
        if (!fit_h)
          for (auto& p : q) p.H = std::exp(log_mean);
        return q;
      };
      if (!fit_h) {
        std::ostringstream note;
        note << "H spans only " << lo << " to " << hi << " (less than a factor " << o.min_H_span
             << "): h not fitted, C is the prefactor at H = " << std::exp(log_mean);
        s.notes.push_back(note.str());
      }
      try {
        s.joint = analysis::fit_joint_power_law(joint_points(s.points));
        const auto joint_estimator = [&joint_points](std::span<const analysis::ScalingPoint> pts) {
          const analysis::JointPowerLawFit f = analysis::fit_joint_power_law(joint_points(pts));
          std::vector<double> v{std::log(f.C)};
          for (const auto& e : {f.a, f.b, f.h})
            if (e) v.push_back(e->value);
          return v;
        };
        s.joint_jackknife = analysis::scaling_jackknife(s.points, refit, joint_estimator);
      } catch (const analysis::FitError& e) {
        s.failures.push_back(std::string("joint power law: ") + e.what());
      }
      try {
        s.hypotheses = analysis::compare_hypotheses(s.points);
        const auto hyp_estimator = [](std::span<const analysis::ScalingPoint> pts) {
          const analysis::HypothesisComparison h = analysis::compare_hypotheses(pts);
          return std::vector<double>{h.A.values[0].value, h.B.values[0].value, h.mixed.values[0].value,
                                     h.mixed.values[1].value};
        };
        s.hypotheses_jackknife = analysis::scaling_jackknife(s.points, refit, hyp_estimator);
      } catch (const analysis::FitError& e) {
        s.failures.push_back(std::string("hypotheses: ") + e.what());
      }
    }
    out.scaling.push_back(std::move(s));
  }
  return out;
}

std::vector<SteadyPoint> steady_points(const std::vector<LayerGroup>& groups, const CampaignAnalysis& a) {
  std::vector<SteadyPoint> out;
  // A point needs a standard error over layers that means something: at least min_layers layers, as a case's
  // jackknife does (with two, the error is one difference and can come out 10 times too small).
  constexpr std::size_t min_layers = 3;
  // Before the step: the pre-step state of the origins that entered the group's first case.
  for (const auto& g : groups)
    for (const auto& c : a.cases)
      if (c.curve.group == g.name && c.curve.layers.size() >= min_layers) {
        const CaseCurve& k = c.curve;
        out.push_back({k.V1 * std::sqrt(k.m / k.P) / k.H, k.mu_before, k.mu_before_err, g.name + " before"});
        break;
      }
  for (const auto& c : a.cases) {
    const CaseCurve& k = c.curve;
    if (k.layers.size() < min_layers || k.x.empty()) continue;
    const double from = k.x.back() * 0.8;
    double s = 0.0, e = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < k.x.size(); ++i)
      if (k.x[i] >= from) s += k.mu.y[i], e += k.mu.err[i], ++n;
    if (n == 0) continue;
    // The samples of the last fifth are correlated along the record: their mean error is taken as the mean
    // of their errors, not divided by sqrt(n).
    std::ostringstream src;
    src << k.group << " V2=" << k.V2 << " end";
    out.push_back({k.V2 * std::sqrt(k.m / k.P) / k.H, s / n, e / n, src.str()});
  }
  return out;
}

}  // namespace gouge::experiments
