// SPDX-License-Identifier: MIT
// The analysis of a velocity-step campaign (layers recorded by run_layer): per case (a group's steps to one
// V2) the curves averaged over independent layers, their relaxation fits with window checks and flags, and
// the errors by a jackknife over layers; across cases, the joint scaling fit D = C V2^a P^b H^h and the test
// of time-controlled (the paper's eq. 7) against slip-controlled relaxation, per observable and mode.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gouge/analysis/fits.hpp"
#include "gouge/analysis/jackknife.hpp"
#include "gouge/analysis/relaxation.hpp"
#include "gouge/analysis/scaling.hpp"
#include "gouge/dem/scene.hpp"
#include "gouge/experiments/layer_steps.hpp"

namespace gouge::experiments {

// The layers of one group of a campaign: one scene (P, L, target H) and one protocol (V1, the V2s).
struct LayerGroup {
  std::string name;
  dem::Scene scene;
  LayerProtocol protocol;
  std::vector<LayerRecord> layers;
};

// A curve against the slip after the switch with its standard error per sample.
struct Series {
  std::vector<double> y, err;
};

// One case: the steps of a group to one V2, averaged over the group's layers that passed the stationarity
// gate. Each layer is first averaged over its time origins, every record referenced to its origin's pre-step
// value (H, mu: y - y_before + mean y_before; v, the grains' mean x velocity over V2, is not referenced), then
// the layers are averaged; errors are standard errors over layers (the origins of a layer are not independent).
struct CaseCurve {
  std::string group;
  double V1 = 0.0, V2 = 0.0, P = 0.0, L = 0.0, H_target = 0.0, m = 1.0;  // scene units
  double H = 0.0, H_err = 0.0;                                           // mean pre-step thickness over layers
  double mu_before = 0.0, mu_before_err = 0.0;                           // mean pre-step mu (walls' mean) over layers
  int origins = 0;                                                       // per layer
  std::vector<int> layers;                                               // indices into LayerGroup::layers that entered
  std::vector<std::string> excluded;                                     // layers left out and why (the gate)
  std::vector<double> x, t;
  Series H_curve, mu, mu_top, mu_bottom, v;
};

// Which origins enter: an origin is stationary when stationarity_correlated over the window_slip of its layer's
// V1 trace before it passes (the run's own batch-means gate is recorded but, its batches being correlated, not
// used to decide). Off (window_slip = 0): every origin enters whose layer passed the run's gate.
struct StationarityOptions {
  double window_slip = 2.0;  // [d]
  double sigma = 2.0;
};

// Averages the layers `use` (indices into g.layers) of group g for the step to V2, each over its stationary
// origins; the origins and layers left out are listed with the reason. Throws analysis::FitError when no layer
// remains or the records' sample grids differ.
[[nodiscard]] CaseCurve average_case(const LayerGroup& g, double V2, const std::vector<int>& use,
                                     const StationarityOptions& stationarity = {});

// A relaxation slip measured on a case: name ("H.1", "H.2.fast", "H.2.slow", "mu.1", "mu.2.fast",
// "mu.2.slow", "v.1", "H.half", "mu.half", "v.half"), value, the fit's own error, and whether it is usable
// (no flag) with the reasons if not.
struct Measure {
  std::string name;
  double D = 0.0, D_err = 0.0;
  bool ok = false;      // the fit could be done at all
  bool usable = false;  // and raised no flag
  // The scale is determined: no at_bound, unresolved or wrong_sign flag (window_limited and bad_chi2 may be
  // set). A layer-deletion replicate must be determined for the case's jackknife error to mean anything.
  bool determined = false;
  std::string reasons;
  // Mode fits: the same mode refitted on the first window_fractions of the window (NaN where the refit
  // failed), the material of the window check.
  std::vector<double> refit_fraction, refit_D;
};

struct CaseAnalysisOptions {
  analysis::ModeFitOptions fit;          // thresholds of every mode fit (docs/analysis.md)
  analysis::HalfRelaxationOptions half;  // of every half-relaxation slip
  double mu_start_in_Dv = 2.0;           // mu is fitted past this multiple of D_v (the velocity profile's scale)
  double mu_start_min = 0.05;            // and past this slip [d] at least (the elastic loading at the switch)
  double min_H_span = 1.3;               // the joint fit fits an exponent of H only if max H / min H >= this
  // The window check of the mode fits by the jackknife over layers: a refit on a shorter window differs from
  // the full fit when |D_refit - D| > window_sigmas * (its jackknife error) and > fit.window_rel_tol * D.
  // The layers are the independent replicates; the fits' own errors, on curves whose samples are correlated
  // along the slip, understate that difference's scatter. false: the fits' own check (fit.window_sigmas).
  bool jackknife_window_check = true;
  double window_sigmas = 2.0;
  StationarityOptions stationarity;  // which origins enter a case
};

struct CaseAnalysis {
  CaseCurve curve;
  std::optional<analysis::ModeFit> H1, H2, mu1, mu2, v1;
  std::optional<analysis::HalfRelaxation> H_half, mu_half, v_half;
  std::vector<std::string> failures;  // fits that could not be done, with the FitError's text
  double mu_x_min = 0.0;              // where the mu fits and mu's half-relaxation start
  std::vector<Measure> measures;      // in the order of measure_names()
};

// The names of the measures, in the order CaseAnalysis::measures holds them.
[[nodiscard]] const std::vector<std::string>& measure_names();

// Fits one case. window_checks = false skips the window refits. With options.jackknife_window_check the
// refits are made but judged by analyse_campaign (a case fitted alone then has no refit-stability flag).
[[nodiscard]] CaseAnalysis analyse_case(const CaseCurve& curve, const CaseAnalysisOptions& options,
                                        bool window_checks = true);

// Across the cases, for one measure.
struct MeasureScaling {
  std::string measure;
  std::vector<analysis::ScalingPoint> points;  // usable cases, D_err = the jackknife error over layers
  std::vector<std::string> point_cases;        // "group V2=..." of each point
  std::vector<std::string> excluded;           // cases left out and why
  std::optional<analysis::JointPowerLawFit> joint;
  std::optional<analysis::JackknifeResult> joint_jackknife;  // of (ln C, a, b, h as identified)
  std::optional<analysis::HypothesisComparison> hypotheses;
  std::optional<analysis::JackknifeResult> hypotheses_jackknife;  // of (c of A, k of B, k and c of mixed)
  std::vector<std::string> failures;                              // fits across cases that could not be done
  std::vector<std::string> notes;                                 // choices made for this measure's fits (e.g. h not fitted)
};

struct CampaignAnalysis {
  std::vector<CaseAnalysis> cases;
  // Per case and measure: the jackknife error over the case's layers; NaN with fewer than 3 layers, where a
  // deletion's fit failed, or where it left D undetermined (the measure is then unusable: "unstable: ...").
  std::vector<std::vector<double>> jackknife_err;
  std::vector<MeasureScaling> scaling;  // one per measure_names()
};

// The whole analysis. Cluster ids of the scaling points are 1000 * group index + layer index.
[[nodiscard]] CampaignAnalysis analyse_campaign(const std::vector<LayerGroup>& groups,
                                                const CaseAnalysisOptions& options = {});

// The steady law mu_ss(I) = mu0 + s I^phi (eq. 14) from the pre-step states (I1 of every group) and the
// end of every record (I2: the mean mu over the last fifth of the window), I = V sqrt(m/(P d)) / H.
// Only cases averaged over at least 3 layers give a point.
struct SteadyPoint {
  double I = 0.0, mu = 0.0, mu_err = 0.0;
  std::string source;  // "group before" or "group V2=... end"
};
[[nodiscard]] std::vector<SteadyPoint> steady_points(const std::vector<LayerGroup>& groups,
                                                     const CampaignAnalysis& analysis);

}  // namespace gouge::experiments
