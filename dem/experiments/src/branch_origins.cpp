// SPDX-License-Identifier: MIT
// Time origins of a branched `dem step` run as pseudo-layers of a LayerGroup (branch_origins.hpp).
#include "gouge/experiments/branch_origins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gouge/dem/errors.hpp"

namespace gouge::experiments {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The slip a wait covers: its samples are means over equal slip bins, x at the bins' midpoints.
double wait_length(const StepRecord& r) {
  const std::size_t n = r.wait_x.size();
  if (n == 0) return 0.0;
  const double bin = n > 1 ? (r.wait_x[n - 1] - r.wait_x[0]) / static_cast<double>(n - 1) : 2.0 * r.wait_x[0];
  return r.wait_x[n - 1] + 0.5 * bin;
}

double profile_mean(const std::vector<double>& bins) {
  double s = 0.0;
  int n = 0;
  for (double v : bins)
    if (std::isfinite(v)) s += v, ++n;
  return n > 0 ? s / n : nan;
}

void check_record(const StepRecord& r, std::size_t k) {
  const std::string where = "records[" + std::to_string(k) + "]";
  if (r.x.empty() || r.mu.size() != r.x.size() || r.H.size() != r.x.size())
    throw dem::InvalidParameter(
        where + ".x/mu/H", std::to_string(r.x.size()) + "/" + std::to_string(r.mu.size()) + "/" + std::to_string(r.H.size()),
        "non-empty arrays of one length", "BranchRun");
  if (r.wait_mu.size() != r.wait_x.size() || r.wait_H.size() != r.wait_x.size())
    throw dem::InvalidParameter(
        where + ".wait_x/wait_mu/wait_H",
        std::to_string(r.wait_x.size()) + "/" + std::to_string(r.wait_mu.size()) + "/" + std::to_string(r.wait_H.size()),
        "arrays of one length", "BranchRun");
  if (!r.profile.empty() && r.profile.size() != r.x.size())
    throw dem::InvalidParameter(where + ".profile", std::to_string(r.profile.size()) + " samples",
                                "none or one per sample (" + std::to_string(r.x.size()) + ")", "BranchRun");
}

}  // namespace

LayerGroup origins_as_layers(const BranchRun& run, const OriginGateOptions& gate) {
  if (!run.options.branch)
    throw dem::InvalidParameter("options.branch", "false", "true (time origins on one run at V1)", "BranchRun");
  if (run.records.empty()) throw dem::InvalidParameter("records", "0 records", ">= 1", "BranchRun");
  for (std::size_t k = 0; k < run.records.size(); ++k) check_record(run.records[k], k);

  LayerGroup g;
  g.name = run.name;
  g.scene = run.scene;
  g.protocol.V1 = run.options.V1;
  g.protocol.V2 = {run.options.V2};
  g.protocol.origins = 1;

  Trace v1;  // the waits so far, one after the other
  double start = 0.0;
  for (std::size_t k = 0; k < run.records.size(); ++k) {
    const StepRecord& r = run.records[k];
    for (std::size_t i = 0; i < r.wait_x.size(); ++i) {
      v1.x.push_back(start + r.wait_x[i]);
      v1.t.push_back((start + r.wait_x[i]) / run.options.V1);
      v1.mu_top.push_back(r.wait_mu[i]);
      v1.mu_bottom.push_back(nan);
      v1.mu.push_back(r.wait_mu[i]);
      v1.H.push_back(r.wait_H[i]);
      v1.v.push_back(nan);
    }
    start += wait_length(r);

    LayerRecord layer;
    layer.seed = k + 1;
    layer.H_prepared = nan;
    layer.v1 = v1;
    OriginRecord o;
    o.slip = start;
    o.H_before = r.H_before;
    o.mu_before = o.mu_top_before = r.mu_before;
    o.mu_bottom_before = nan;
    o.v_before = nan;
    o.drift = stationarity_correlated(v1, start, std::min(gate.window_slip, start), gate.sigma);
    layer.gate = o.drift;

    BranchRecord b;
    b.V2 = run.options.V2;
    const std::size_t n = r.x.size();
    b.window_slip = n > 1 ? r.x[n - 1] + 0.5 * (r.x[n - 1] - r.x[n - 2]) : 2.0 * r.x[0];
    b.after.x = r.x;
    b.after.mu = b.after.mu_top = r.mu;
    b.after.H = r.H;
    b.after.mu_bottom.assign(n, nan);
    b.after.t.resize(n);
    b.after.v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      b.after.t[i] = r.x[i] / run.options.V2;
      b.after.v[i] = r.profile.empty() ? nan : profile_mean(r.profile[i]);
    }
    o.branches.push_back(std::move(b));
    layer.origins.push_back(std::move(o));
    g.layers.push_back(std::move(layer));
  }
  return g;
}

}  // namespace gouge::experiments
