// SPDX-License-Identifier: MIT
// Velocity steps on one independent layer: preparation, stationarity gate, time origins and branches.
#include "gouge/experiments/layer_steps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gouge/dem/errors.hpp"
#include "gouge/dem/steps.hpp"
#include "gouge/experiments/prepare.hpp"
#include "gouge/experiments/velocity_step.hpp"

namespace gouge::experiments {

namespace {

using dem::steps_for;  // the one time-to-steps rule (gouge/dem/steps.hpp)

void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) throw dem::InvalidParameter(field, value, allowed, "LayerProtocol");
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

// Accumulates per-step values of the walls and the grains into means over intervals of a phase.
class TraceBuilder {
 public:
  TraceBuilder(Trace& out, double V) : out_(out), V_(V) {}

  // n steps of sim, closed as one interval.
  void interval(dem::Simulation& sim, std::int64_t n) {
    if (n <= 0) return;
    const double x0 = sim.slip() - slip0_, t0 = sim.time() - time0_;
    double top = 0.0, bottom = 0.0, H = 0.0, v = 0.0;
    sim.run(
        n,
        [&](const dem::Simulation& s) {
          top += s.mu();
          bottom += bottom_wall_mu(s);
          H += s.thickness();
          v += mean_grain_velocity_x(s);
        },
        1);
    const double k = static_cast<double>(n);
    out_.x.push_back(0.5 * (x0 + sim.slip() - slip0_));
    out_.t.push_back(0.5 * (t0 + sim.time() - time0_));
    out_.mu_top.push_back(top / k);
    out_.mu_bottom.push_back(bottom / k);
    out_.mu.push_back(0.5 * (top + bottom) / k);
    out_.H.push_back(H / k);
    out_.v.push_back(v / k / V_);
  }
  void start(const dem::Simulation& sim) { start(sim.slip(), sim.time()); }
  void start(double slip, double time) { slip0_ = slip, time0_ = time; }

 private:
  Trace& out_;
  double V_;
  double slip0_ = 0.0, time0_ = 0.0;
};

// Shears sim at V1 for `slip`, appended to the V1 trace in intervals of trace_slip.
void shear_at_v1(dem::Simulation& sim, const LayerProtocol& p, double slip, TraceBuilder& trace,
                 const LayerObserver& progress, LayerProgress& state) {
  const double dt = sim.scene().dt;
  const std::int64_t per = std::max<std::int64_t>(1, steps_for(p.trace_slip / p.V1, dt));
  const std::int64_t total = steps_for(slip / p.V1, dt);
  for (std::int64_t done = 0; done < total;) {
    const std::int64_t n = std::min(per, total - done);
    trace.interval(sim, n);
    done += n;
    state.done += n;
    if (progress) progress(state);
  }
}

// Mean of y over the samples whose x lies in the last `window` of the trace.
double tail_mean(const Trace& tr, const std::vector<double>& y, double window) {
  if (tr.x.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double from = tr.x.back() - window;
  double s = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < tr.x.size(); ++k)
    if (tr.x[k] >= from) s += y[k], ++n;
  return n > 0 ? s / n : y.back();
}

}  // namespace

void validate(const LayerProtocol& p) {
  require(finite_positive(p.V_prepare), "V_prepare", p.V_prepare, "> 0");
  require(std::isfinite(p.prepare_strain) && p.prepare_strain >= 0, "prepare_strain", p.prepare_strain, ">= 0");
  require(finite_positive(p.V1), "V1", p.V1, "> 0");
  require(finite_positive(p.settle_slip), "settle_slip", p.settle_slip, "> 0");
  require(finite_positive(p.gate_slip) && p.gate_slip <= p.settle_slip, "gate_slip", p.gate_slip, "in (0, settle_slip]");
  require(p.gate_batches >= 4, "gate_batches", p.gate_batches, ">= 4");
  require(finite_positive(p.gate_sigma), "gate_sigma", p.gate_sigma, "> 0");
  require(finite_positive(p.extend_slip), "extend_slip", p.extend_slip, "> 0");
  require(p.max_extensions >= 0, "max_extensions", p.max_extensions, ">= 0");
  require(!p.V2.empty(), "V2", 0.0, "at least one velocity");
  for (double v : p.V2) {
    require(finite_positive(v), "V2", v, "> 0");
    require(v != p.V1, "V2", v, "!= V1");
  }
  require(p.origins >= 1, "origins", p.origins, ">= 1");
  require(finite_positive(p.origin_spacing), "origin_spacing", p.origin_spacing, "> 0");
  require(finite_positive(p.before_slip) && p.before_slip <= p.settle_slip, "before_slip", p.before_slip,
          "in (0, settle_slip]");
  require(finite_positive(p.record_slip), "record_slip", p.record_slip, "> 0");
  require(std::isfinite(p.record_time) && p.record_time >= 0, "record_time", p.record_time, ">= 0");
  require(finite_positive(p.first_slip) && p.first_slip < p.record_slip, "first_slip", p.first_slip, "in (0, record_slip)");
  require(p.log_per_decade >= 1 && p.log_per_decade <= 1000, "log_per_decade", p.log_per_decade, "in [1, 1000]");
  require(p.uniform_samples >= 1 && p.uniform_samples <= 100000, "uniform_samples", p.uniform_samples, "in [1, 100000]");
  require(finite_positive(p.trace_slip) && p.trace_slip <= p.gate_slip / p.gate_batches, "trace_slip", p.trace_slip,
          "in (0, gate_slip / gate_batches]");
}

double record_window_slip(const LayerProtocol& p, const dem::Scene& scene, double H, double V2) {
  // d = 1 (the large grain's diameter is the length unit), so H sqrt(m/(P d)) = H sqrt(m/P).
  return std::max(p.record_slip, p.record_time * H * std::sqrt(scene.m / scene.P) * V2);
}

std::vector<std::int64_t> record_sample_steps(const LayerProtocol& p, double window_slip, double V2, double dt) {
  const double step_slip = V2 * dt;
  const std::int64_t total = std::max<std::int64_t>(1, std::llround(window_slip / step_slip));
  std::vector<std::int64_t> edges{total};
  for (int k = 1; k < p.uniform_samples; ++k)
    edges.push_back(std::llround(static_cast<double>(total) * k / p.uniform_samples));
  for (int j = 0;; ++j) {
    const double e = p.first_slip * std::pow(10.0, static_cast<double>(j) / p.log_per_decade);
    if (e >= window_slip) break;
    edges.push_back(std::llround(e / step_slip));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<std::int64_t> lengths;
  std::int64_t prev = 0;
  for (std::int64_t e : edges)
    if (e > prev) lengths.push_back(e - prev), prev = e;
  return lengths;
}

GateResult stationarity(const Trace& tr, double window_slip, int batches, double sigma) {
  GateResult g;
  g.window_slip = window_slip;
  if (tr.x.empty()) return g;
  const double from = tr.x.back() - window_slip;
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < tr.x.size(); ++k)
    if (tr.x[k] >= from) idx.push_back(k);
  if (idx.size() < static_cast<std::size_t>(batches)) return g;  // too short to tell: not passed
  // Batch means of x, H and mu; least-squares slope of each against x and its standard error.
  std::vector<double> bx, bH, bmu;
  for (int b = 0; b < batches; ++b) {
    const std::size_t a = idx.size() * static_cast<std::size_t>(b) / static_cast<std::size_t>(batches);
    const std::size_t e = idx.size() * static_cast<std::size_t>(b + 1) / static_cast<std::size_t>(batches);
    double sx = 0.0, sH = 0.0, smu = 0.0;
    for (std::size_t k = a; k < e; ++k) sx += tr.x[idx[k]], sH += tr.H[idx[k]], smu += tr.mu[idx[k]];
    const double n = static_cast<double>(e - a);
    bx.push_back(sx / n), bH.push_back(sH / n), bmu.push_back(smu / n);
  }
  const double n = static_cast<double>(batches);
  double mx = 0.0;
  for (double v : bx) mx += v / n;
  double sxx = 0.0;
  for (double v : bx) sxx += (v - mx) * (v - mx);
  auto slope = [&](const std::vector<double>& y, double& drift, double& err) {
    double my = 0.0;
    for (double v : y) my += v / n;
    double sxy = 0.0;
    for (int b = 0; b < batches; ++b) sxy += (bx[b] - mx) * (y[b] - my);
    const double s = sxy / sxx;
    double ssr = 0.0;
    for (int b = 0; b < batches; ++b) {
      const double r = y[b] - my - s * (bx[b] - mx);
      ssr += r * r;
    }
    drift = s * window_slip;
    err = std::sqrt(ssr / (n - 2.0) / sxx) * window_slip;
  };
  slope(bH, g.drift_H, g.drift_H_err);
  slope(bmu, g.drift_mu, g.drift_mu_err);
  g.passed = std::abs(g.drift_H) <= sigma * g.drift_H_err && std::abs(g.drift_mu) <= sigma * g.drift_mu_err;
  return g;
}

GateResult stationarity_correlated(const Trace& tr, double end, double window_slip, double sigma) {
  GateResult g;
  g.window_slip = window_slip;
  // The trace up to `end` gives the fluctuations' variance and integrated correlation slip; the window gives
  // the drift: the mean of its second half minus that of its first.
  std::vector<std::size_t> all, win;
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    if (tr.x[k] > end) continue;
    all.push_back(k);
    if (tr.x[k] >= end - window_slip) win.push_back(k);
  }
  if (win.size() < 8 || all.size() < 16) return g;  // too short to tell: not passed
  const double dx = (tr.x[all.back()] - tr.x[all.front()]) / static_cast<double>(all.size() - 1);
  auto test = [&](const std::vector<double>& y, double& drift, double& err) {
    // Residuals about the straight line through the whole trace: variance and lag-1 correlation r, hence the
    // integrated correlation slip dx (1 + r) / (1 - r) of an AR(1) sequence.
    const double n = static_cast<double>(all.size());
    double mx = 0.0, my = 0.0;
    for (std::size_t k : all) mx += tr.x[k] / n, my += y[k] / n;
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t k : all) sxx += (tr.x[k] - mx) * (tr.x[k] - mx), sxy += (tr.x[k] - mx) * (y[k] - my);
    const double b = sxy / sxx;
    std::vector<double> e;
    for (std::size_t k : all) e.push_back(y[k] - my - b * (tr.x[k] - mx));
    double c0 = 0.0, c1 = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i) c0 += e[i] * e[i] / n;
    for (std::size_t i = 1; i < e.size(); ++i) c1 += e[i] * e[i - 1] / n;
    const double r = std::clamp(c1 / c0, 0.0, 0.99);  // a negative lag-1 correlation would shrink the error: not used
    const double slip_int = dx * (1.0 + r) / (1.0 - r);
    const std::size_t half = win.size() / 2;
    double first = 0.0, second = 0.0;
    for (std::size_t i = 0; i < half; ++i) first += y[win[i]] / static_cast<double>(half);
    for (std::size_t i = half; i < win.size(); ++i) second += y[win[i]] / static_cast<double>(win.size() - half);
    drift = second - first;
    // Each half's mean has variance c0 * max(slip_int, dx) / (its length), at least that of independent samples.
    const double len1 = static_cast<double>(half) * dx, len2 = static_cast<double>(win.size() - half) * dx;
    err = std::sqrt(c0 * slip_int * (1.0 / len1 + 1.0 / len2));
  };
  test(tr.H, g.drift_H, g.drift_H_err);
  test(tr.mu, g.drift_mu, g.drift_mu_err);
  g.passed = std::abs(g.drift_H) <= sigma * g.drift_H_err && std::abs(g.drift_mu) <= sigma * g.drift_mu_err;
  return g;
}

namespace {

// The pre-step means of the origin reached now, at `slip` from the settle's start.
OriginRecord origin_before(const LayerRecord& rec, const LayerProtocol& p, double slip, const GateResult& drift) {
  OriginRecord origin;
  origin.slip = slip;
  origin.H_before = tail_mean(rec.v1, rec.v1.H, p.before_slip);
  origin.mu_top_before = tail_mean(rec.v1, rec.v1.mu_top, p.before_slip);
  origin.mu_bottom_before = tail_mean(rec.v1, rec.v1.mu_bottom, p.before_slip);
  origin.mu_before = tail_mean(rec.v1, rec.v1.mu, p.before_slip);
  origin.v_before = tail_mean(rec.v1, rec.v1.v, p.before_slip);
  origin.drift = drift;
  return origin;
}

void require_checkpoint(bool ok, const std::string& what) {
  if (!ok) throw dem::CheckpointError("layer checkpoint: " + what);
}

dem::Simulation engine_of(const LayerCheckpoint& c) {
  std::istringstream is(c.engine, std::ios::in | std::ios::binary);
  return dem::Simulation::load(is);
}

}  // namespace

void check_resumable(const LayerCheckpoint& c, const dem::Scene& scene, const LayerProtocol& p) {
  require_checkpoint(c.record.seed == scene.seed, "it is of the layer of seed " + std::to_string(c.record.seed) +
                                                      ", not of seed " + std::to_string(scene.seed));
  require_checkpoint(!c.engine.empty(), "it has no engine state");
  if (c.stage == LayerCheckpoint::Stage::pre_sheared) {
    require_checkpoint(c.record.origins.empty() && c.record.v1.x.empty(), "a pre-shear checkpoint with records");
    return;
  }
  require_checkpoint(c.origin >= 0 && c.origin < p.origins,
                     "origin " + std::to_string(c.origin) + " of a protocol of " + std::to_string(p.origins) + " origins");
  require_checkpoint(
      c.record.origins.size() == static_cast<std::size_t>(c.origin) + 1,
      "origin " + std::to_string(c.origin) + " with " + std::to_string(c.record.origins.size()) + " origins recorded");
  const auto& branches = c.record.origins.back().branches;
  require_checkpoint(c.branches == branches.size() && c.branches <= p.V2.size(),
                     std::to_string(c.branches) + " branches done of " + std::to_string(p.V2.size()) + " with " +
                         std::to_string(branches.size()) + " recorded");
  for (std::size_t b = 0; b < branches.size(); ++b)
    require_checkpoint(branches[b].V2 == p.V2[b], "a branch to V2 = " + std::to_string(branches[b].V2) +
                                                      " where the protocol has " + std::to_string(p.V2[b]));
}

LayerRecord run_layer(const dem::Scene& scene, const LayerProtocol& p, const LayerObserver& progress,
                      const LayerCheckpoints& checkpoints) {
  validate(p);
  dem::validate(scene);
  const LayerCheckpoint* from = checkpoints.resume;
  if (from) check_resumable(*from, scene, p);
  const double dt = scene.dt;
  const bool fresh = from == nullptr;
  const bool settled = from && from->stage == LayerCheckpoint::Stage::at_origin;
  dem::Simulation sim = fresh ? dem::Simulation(scene) : engine_of(*from);
  LayerRecord rec = fresh ? LayerRecord{} : from->record;
  LayerProgress state = fresh ? LayerProgress{"prepare", 0, 0} : from->progress;
  double settle_start = settled ? from->settle_slip : 0.0, settle_time = settled ? from->settle_time : 0.0;
  auto save = [&](LayerCheckpoint::Stage stage, int origin, std::size_t branches) {
    if (!checkpoints.save) return;
    LayerCheckpoint c;
    c.stage = stage, c.origin = origin, c.branches = branches;
    c.settle_slip = settle_start, c.settle_time = settle_time;
    c.progress = state;
    c.record = rec;
    std::ostringstream os(std::ios::out | std::ios::binary);
    sim.save(os);
    c.engine = std::move(os).str();
    checkpoints.save(c);
  };
  if (progress) progress(state);

  if (fresh) {
    rec.seed = scene.seed;
    prepare(sim);
    rec.grains = sim.grains();
    rec.H_prepared = sim.thickness();
    state.phase = "pre-shear";
    const std::int64_t pre = steps_for(p.prepare_strain * sim.thickness() / p.V_prepare, dt);
    state.planned = pre + steps_for((p.settle_slip + (p.origins - 1) * p.origin_spacing) / p.V1, dt);
    if (progress) progress(state);
    sim.set_wall_velocity(p.V_prepare);
    for (std::int64_t done = 0; done < pre;) {  // in pieces, for progress
      const std::int64_t n = std::min<std::int64_t>(pre - done, 20000);
      sim.step(n);
      done += n, state.done += n;
      if (progress) progress(state);
    }
    save(LayerCheckpoint::Stage::pre_sheared, 0, 0);
  }

  TraceBuilder v1(rec.v1, p.V1);
  int first_origin = 0;
  std::size_t first_branch = 0;
  if (settled) {
    v1.start(settle_start, settle_time);
    first_origin = from->origin, first_branch = from->branches;
  } else {
    state.phase = "settle";
    sim.set_wall_velocity(p.V1);
    v1.start(sim);
    settle_start = sim.slip(), settle_time = sim.time();
    shear_at_v1(sim, p, p.settle_slip, v1, progress, state);
    rec.gate = stationarity(rec.v1, p.gate_slip, p.gate_batches, p.gate_sigma);
    while (!rec.gate.passed && rec.gate.extensions < p.max_extensions) {
      state.phase = "gate";
      state.planned += steps_for(p.extend_slip / p.V1, dt);
      shear_at_v1(sim, p, p.extend_slip, v1, progress, state);
      const int ext = rec.gate.extensions + 1;
      rec.gate = stationarity(rec.v1, p.gate_slip, p.gate_batches, p.gate_sigma);
      rec.gate.extensions = ext;
    }
    rec.origins.push_back(origin_before(rec, p, sim.slip() - settle_start, rec.gate));
    save(LayerCheckpoint::Stage::at_origin, 0, 0);
  }

  for (int o = first_origin; o < p.origins; ++o) {
    if (o > first_origin) {
      state.phase = "settle";
      shear_at_v1(sim, p, p.origin_spacing, v1, progress, state);
      rec.origins.push_back(
          origin_before(rec, p, sim.slip() - settle_start, stationarity(rec.v1, p.gate_slip, p.gate_batches, p.gate_sigma)));
      save(LayerCheckpoint::Stage::at_origin, o, 0);
    }
    for (std::size_t b = o == first_origin ? first_branch : 0; b < p.V2.size(); ++b) {
      const double V2 = p.V2[b];
      BranchRecord br;
      br.V2 = V2;
      br.window_slip = record_window_slip(p, scene, scene.H, V2);  // the target H: one grid for all layers
      const std::vector<std::int64_t> lengths = record_sample_steps(p, br.window_slip, V2, dt);
      std::int64_t total = 0;
      for (std::int64_t l : lengths) total += l;
      state.phase = "step";
      state.planned += total;
      // A copy of the layer (the engine's checkpoint continues bit-identically); the layer stays at V1.
      std::stringstream snapshot(std::ios::in | std::ios::out | std::ios::binary);
      sim.save(snapshot);
      dem::Simulation copy = dem::Simulation::load(snapshot);
      copy.set_wall_velocity(V2);
      TraceBuilder after(br.after, V2);
      after.start(copy);
      for (std::int64_t n : lengths) {
        after.interval(copy, n);
        state.done += n;
        if (progress) progress(state);
      }
      rec.origins.back().branches.push_back(std::move(br));
      const bool last = o + 1 == p.origins && b + 1 == p.V2.size();
      if (!last) save(LayerCheckpoint::Stage::at_origin, o, b + 1);
    }
  }
  state.phase = "done";
  if (progress) progress(state);
  return rec;
}

}  // namespace gouge::experiments
