// SPDX-License-Identifier: MIT
// gouge.analysis: the fits of gouge::analysis on numpy arrays -- relaxations (one and two modes with their
// window checks and flags, the half-relaxation slip), power laws and the steady laws, batch means, the cluster
// jackknife with a Python estimator, and the scaling fits with the comparison of hypotheses.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "gouge/analysis/fits.hpp"
#include "gouge/analysis/jackknife.hpp"
#include "gouge/analysis/relaxation.hpp"
#include "gouge/analysis/scaling.hpp"

namespace gouge::python {

namespace an = gouge::analysis;

namespace {

using OptArray = std::optional<Array>;

// sigma: None (unweighted) or one value per point.
std::span<const double> sigma_of(const OptArray& sigma) {
  return sigma ? as_span(*sigma, "sigma") : std::span<const double>{};
}

// Calls a Python callable from C++ code that expects FitError for a failed estimate: gouge.FitError raised in
// Python becomes analysis::FitError (a failed deletion); any other exception passes through.
template <class R, class F>
R call_estimator(F&& f) {
  try {
    return f();
  } catch (py::error_already_set& e) {
    if (e.matches(fit_error_type())) throw an::FitError(py::str(e.value()).cast<std::string>());
    throw;
  }
}

// m.name(x, y, sigma=None): a fit of gouge::analysis on arrays (sigma: one standard error per point, or None).
template <class R>
void def_fit(py::module_& m, const char* name,
             R (*fit)(std::span<const double>, std::span<const double>, std::span<const double>), const char* x,
             const char* y, const char* doc) {
  m.def(
      name,
      [fit, x, y](const Array& xs, const Array& ys, const OptArray& sigma) {
        return fit(as_span(xs, x), as_span(ys, y), sigma_of(sigma));
      },
      py::arg(x), py::arg(y), py::arg("sigma") = py::none(), doc);
}

}  // namespace

void bind_analysis(py::module_& m) {
  py::class_<an::FitQuality>(m, "FitQuality", "Goodness of a fit.")
      .def_readonly("chi2", &an::FitQuality::chi2, "sum of weighted squared residuals")
      .def_readonly("dof", &an::FitQuality::dof, "points minus parameters")
      .def_readonly("r_squared", &an::FitQuality::r_squared, "1 - SS_res / SS_tot (unweighted)")
      .def_readonly("iterations", &an::FitQuality::iterations, "nonlinear fits only");

  py::class_<an::RelaxationFit>(m, "RelaxationFit", "y(x) = y_inf + (y0 - y_inf) exp(-x / D_c) (paper eqs. 1-2).")
      .def_readonly("y0", &an::RelaxationFit::y0)
      .def_readonly("y0_err", &an::RelaxationFit::y0_err)
      .def_readonly("y_inf", &an::RelaxationFit::y_inf)
      .def_readonly("y_inf_err", &an::RelaxationFit::y_inf_err)
      .def_readonly("D_c", &an::RelaxationFit::D_c)
      .def_readonly("D_c_err", &an::RelaxationFit::D_c_err)
      .def_readonly("quality", &an::RelaxationFit::quality);
  def_fit(m, "fit_relaxation", &an::fit_relaxation, "x", "y",
          "One exponential y = y_inf + (y0 - y_inf) exp(-x/D_c) by Levenberg-Marquardt; sigma: standard error per point "
          "or None (unweighted, errors scaled by the residual variance). Raises FitError.");

  py::class_<an::TwoRelaxationFit>(m, "TwoRelaxationFit",
                                   "y = y_inf + A_fast exp(-x/D_fast) + A_slow exp(-x/D_slow), D_fast < D_slow.")
      .def_readonly("y_inf", &an::TwoRelaxationFit::y_inf)
      .def_readonly("y_inf_err", &an::TwoRelaxationFit::y_inf_err)
      .def_readonly("A_fast", &an::TwoRelaxationFit::A_fast)
      .def_readonly("A_fast_err", &an::TwoRelaxationFit::A_fast_err)
      .def_readonly("D_fast", &an::TwoRelaxationFit::D_fast)
      .def_readonly("D_fast_err", &an::TwoRelaxationFit::D_fast_err)
      .def_readonly("A_slow", &an::TwoRelaxationFit::A_slow)
      .def_readonly("A_slow_err", &an::TwoRelaxationFit::A_slow_err)
      .def_readonly("D_slow", &an::TwoRelaxationFit::D_slow)
      .def_readonly("D_slow_err", &an::TwoRelaxationFit::D_slow_err)
      .def_readonly("quality", &an::TwoRelaxationFit::quality);
  def_fit(m, "fit_two_relaxations", &an::fit_two_relaxations, "x", "y",
          "Two exponentials by variable projection (a log-log grid of the two scales, then Levenberg-Marquardt).");

  py::class_<an::PowerLawFit>(m, "PowerLawFit", "y = A x^a.")
      .def_readonly("A", &an::PowerLawFit::A)
      .def_readonly("A_err", &an::PowerLawFit::A_err)
      .def_readonly("a", &an::PowerLawFit::a)
      .def_readonly("a_err", &an::PowerLawFit::a_err)
      .def_readonly("quality", &an::PowerLawFit::quality);
  def_fit(m, "fit_power_law", &an::fit_power_law, "x", "y", "y = A x^a as a straight line in log-log.");

  py::class_<an::ProportionalFit>(m, "ProportionalFit", "y = A x (weighted least squares).")
      .def_readonly("A", &an::ProportionalFit::A)
      .def_readonly("A_err", &an::ProportionalFit::A_err)
      .def_readonly("quality", &an::ProportionalFit::quality);
  def_fit(m, "fit_proportional", &an::fit_proportional, "x", "y",
          "y = A x: e.g. c of tau = c (H/d) sqrt(m/(P d)) with x = (H/d) sqrt(m/(P d)).");

  py::class_<an::OffsetPowerFit>(m, "OffsetPowerFit", "mu_ss(I) = mu0 + s I^phi (paper eq. 14).")
      .def_readonly("mu0", &an::OffsetPowerFit::mu0)
      .def_readonly("mu0_err", &an::OffsetPowerFit::mu0_err)
      .def_readonly("s", &an::OffsetPowerFit::s)
      .def_readonly("s_err", &an::OffsetPowerFit::s_err)
      .def_readonly("phi", &an::OffsetPowerFit::phi)
      .def_readonly("phi_err", &an::OffsetPowerFit::phi_err)
      .def_readonly("quality", &an::OffsetPowerFit::quality);
  def_fit(m, "fit_offset_power", &an::fit_offset_power, "I", "mu", "The steady law mu_ss = mu0 + s I^phi.");

  py::class_<an::MidiFit>(m, "MidiFit", "mu_ss(I) = mu_1 + (mu_2 - mu_1) / (1 + I0/I).")
      .def_readonly("mu_1", &an::MidiFit::mu_1)
      .def_readonly("mu_1_err", &an::MidiFit::mu_1_err)
      .def_readonly("mu_2", &an::MidiFit::mu_2)
      .def_readonly("mu_2_err", &an::MidiFit::mu_2_err)
      .def_readonly("I0", &an::MidiFit::I0)
      .def_readonly("I0_err", &an::MidiFit::I0_err)
      .def_readonly("quality", &an::MidiFit::quality);
  def_fit(m, "fit_midi", &an::fit_midi, "I", "mu", "The GDR MiDi law.");

  py::class_<an::MeanEstimate>(m, "MeanEstimate", "A mean with its standard error from batch means.")
      .def_readonly("mean", &an::MeanEstimate::mean)
      .def_readonly("std_error", &an::MeanEstimate::std_error)
      .def_readonly("std_dev", &an::MeanEstimate::std_dev)
      .def_readonly("batches", &an::MeanEstimate::batches);
  m.def(
      "batch_mean", [](const Array& series, int n_batches) { return an::batch_mean(as_span(series, "series"), n_batches); },
      py::arg("series"), py::arg("n_batches") = 10, "Mean and standard error of a correlated series by batch means.");

  // Relaxation fits with their checks.
  py::class_<an::Flags>(m, "Flags", "The doubts raised about a fit, each with its reason.")
      .def_readonly("bits", &an::Flags::bits)
      .def_readonly("reasons", &an::Flags::reasons, "'<flag name>: <why>' in the order raised")
      .def_property_readonly(
          "names", [](const an::Flags& f) { return an::flag_names(f); }, "names of the flags set")
      .def("any", &an::Flags::any)
      .def(
          "has",
          [](const an::Flags& f, const std::string& name) {
            for (an::Flag g : an::all_flags)
              if (an::flag_name(g) == name) return f.has(g);
            std::string allowed;
            for (an::Flag g : an::all_flags)
              allowed += (allowed.empty() ? "\"" : ", \"") + std::string(an::flag_name(g)) + "\"";
            invalid("flag", "\"" + name + "\"", allowed, "analysis");
          },
          py::arg("name"))
      .def(
          "describe", [](const an::Flags& f) { return an::describe(f); }, "the reasons joined by '; '");
  m.def(
      "flag_names",
      [] {
        std::vector<std::string> out;
        for (an::Flag g : an::all_flags) out.emplace_back(an::flag_name(g));
        return out;
      },
      "Every flag's name, in order.");
  py::class_<an::Mode>(m, "Mode", "One exponential mode: amplitude A and scale D with standard errors.")
      .def_readonly("A", &an::Mode::A)
      .def_readonly("A_err", &an::Mode::A_err)
      .def_readonly("D", &an::Mode::D)
      .def_readonly("D_err", &an::Mode::D_err);
  py::class_<an::WindowRefit>(m, "WindowRefit", "A refit on the first `fraction` of the window.")
      .def_readonly("fraction", &an::WindowRefit::fraction)
      .def_readonly("window", &an::WindowRefit::window)
      .def_readonly("ok", &an::WindowRefit::ok)
      .def_readonly("modes", &an::WindowRefit::modes)
      .def_readonly("error", &an::WindowRefit::error);
  py::class_<an::ModeFitOptions>(m, "ModeFitOptions",
                                 "Options of fit_modes (see docs/analysis.md); ModeFitOptions(**fields).")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<an::ModeFitOptions>(kw, "ModeFitOptions"); }))
      .def_readwrite("x_min", &an::ModeFitOptions::x_min)
      .def_readwrite("x_max", &an::ModeFitOptions::x_max)
      .def_readwrite("D_min", &an::ModeFitOptions::D_min)
      .def_readwrite("D_max", &an::ModeFitOptions::D_max)
      .def_readwrite("window_check", &an::ModeFitOptions::window_check)
      .def_readwrite("window_fractions", &an::ModeFitOptions::window_fractions)
      .def_readwrite("window_sigmas", &an::ModeFitOptions::window_sigmas)
      .def_readwrite("window_rel_tol", &an::ModeFitOptions::window_rel_tol)
      .def_readwrite("max_window_fraction", &an::ModeFitOptions::max_window_fraction)
      .def_readwrite("max_rel_err", &an::ModeFitOptions::max_rel_err)
      .def_readwrite("amplitude_sigmas", &an::ModeFitOptions::amplitude_sigmas)
      .def_readwrite("min_mode_ratio", &an::ModeFitOptions::min_mode_ratio)
      .def_readwrite("max_chi2_dof", &an::ModeFitOptions::max_chi2_dof)
      .def_readwrite("bound_rel_tol", &an::ModeFitOptions::bound_rel_tol)
      .def_readwrite("monotone", &an::ModeFitOptions::monotone);
  py::class_<an::ModeFit>(m, "ModeFit", "y = y_inf + sum_i A_i exp(-x/D_i) with its checks (flags).")
      .def_readonly("n_modes", &an::ModeFit::n_modes)
      .def_readonly("y_inf", &an::ModeFit::y_inf)
      .def_readonly("y_inf_err", &an::ModeFit::y_inf_err)
      .def_readonly("y0", &an::ModeFit::y0)
      .def_readonly("y0_err", &an::ModeFit::y0_err)
      .def_readonly("modes", &an::ModeFit::modes, "D ascending")
      .def_property_readonly(
          "covariance",
          [](const an::ModeFit& f) {
            const auto n = static_cast<py::ssize_t>(1 + 2 * f.modes.size());
            py::array_t<double> out({n, n});
            std::copy(f.covariance.begin(), f.covariance.end(), out.mutable_data());
            return out;
          },
          "of (y_inf, A_1, D_1[, A_2, D_2])")
      .def_readonly("chi2", &an::ModeFit::chi2)
      .def_readonly("dof", &an::ModeFit::dof)
      .def_readonly("chi2_dof", &an::ModeFit::chi2_dof)
      .def_readonly("p_value", &an::ModeFit::p_value)
      .def_readonly("weighted", &an::ModeFit::weighted)
      .def_readonly("points", &an::ModeFit::points)
      .def_readonly("x_lo", &an::ModeFit::x_lo)
      .def_readonly("x_hi", &an::ModeFit::x_hi)
      .def_readonly("window", &an::ModeFit::window)
      .def_readonly("D_lower", &an::ModeFit::D_lower)
      .def_readonly("D_upper", &an::ModeFit::D_upper)
      .def_readonly("refits", &an::ModeFit::refits)
      .def_readonly("flags", &an::ModeFit::flags)
      .def_property_readonly(
          "usable", [](const an::ModeFit& f) { return an::usable(f); }, "no flag raised")
      .def(
          "evaluate",
          [](const an::ModeFit& f, const Array& x) {
            return py::vectorize([&f](double xi) { return an::evaluate(f, xi); })(x);
          },
          py::arg("x"), "The model at x (array or scalar).");
  m.def(
      "fit_modes",
      [](const Array& x, const Array& y, const OptArray& sigma, int modes, const an::ModeFitOptions& options) {
        return an::fit_modes(as_span(x, "x"), as_span(y, "y"), sigma_of(sigma), modes, options);
      },
      py::arg("x"), py::arg("y"), py::arg("sigma") = py::none(), py::arg("modes") = 1,
      py::arg("options") = an::ModeFitOptions{},
      "Fits `modes` (1 or 2) exponentials to y(x) on the options' window and checks the fit (window stability, "
      "bounds, resolution, chi2, sign): the flags say why a scale is not to be trusted. Raises FitError.");

  py::class_<an::HalfRelaxationOptions>(m, "HalfRelaxationOptions",
                                        "Options of half_relaxation_slip; HalfRelaxationOptions(**fields).")
      .def(
          py::init([](const py::kwargs& kw) { return from_kwargs<an::HalfRelaxationOptions>(kw, "HalfRelaxationOptions"); }))
      .def_readwrite("x_min", &an::HalfRelaxationOptions::x_min)
      .def_readwrite("x_max", &an::HalfRelaxationOptions::x_max)
      .def_readwrite("y0", &an::HalfRelaxationOptions::y0)
      .def_readwrite("start_samples", &an::HalfRelaxationOptions::start_samples)
      .def_readwrite("end_fraction", &an::HalfRelaxationOptions::end_fraction)
      .def_readwrite("slope_sigmas", &an::HalfRelaxationOptions::slope_sigmas)
      .def_readwrite("max_window_fraction", &an::HalfRelaxationOptions::max_window_fraction)
      .def_readwrite("amplitude_sigmas", &an::HalfRelaxationOptions::amplitude_sigmas);
  py::class_<an::HalfRelaxation>(m, "HalfRelaxation", "The slip at which y covered half of its change.")
      .def_readonly("x_half", &an::HalfRelaxation::x_half)
      .def_readonly("x_half_err", &an::HalfRelaxation::x_half_err)
      .def_readonly("y_start", &an::HalfRelaxation::y_start)
      .def_readonly("y_start_err", &an::HalfRelaxation::y_start_err)
      .def_readonly("y_end", &an::HalfRelaxation::y_end)
      .def_readonly("y_end_err", &an::HalfRelaxation::y_end_err)
      .def_readonly("end_slope", &an::HalfRelaxation::end_slope)
      .def_readonly("end_slope_err", &an::HalfRelaxation::end_slope_err)
      .def_readonly("window", &an::HalfRelaxation::window)
      .def_readonly("flags", &an::HalfRelaxation::flags);
  m.def(
      "half_relaxation_slip",
      [](const Array& x, const Array& y, const OptArray& sigma, const an::HalfRelaxationOptions& options) {
        return an::half_relaxation_slip(as_span(x, "x"), as_span(y, "y"), sigma_of(sigma), options);
      },
      py::arg("x"), py::arg("y"), py::arg("sigma") = py::none(), py::arg("options") = an::HalfRelaxationOptions{},
      "The model-free half-relaxation slip (linear interpolation at the first crossing of the half level). "
      "Raises FitError.");

  // Cluster jackknife.
  py::class_<an::ClusterSubset>(m, "ClusterSubset", "The clusters an estimator may use.")
      .def_readonly("keep", &an::ClusterSubset::keep)
      .def_readonly("indices", &an::ClusterSubset::indices)
      .def_readonly("left_out", &an::ClusterSubset::left_out, "-1 for the full sample");
  py::class_<an::JackknifeResult>(m, "JackknifeResult", "Delete-one-cluster jackknife of a vector of quantities.")
      .def_readonly("clusters", &an::JackknifeResult::clusters)
      .def_readonly("estimate", &an::JackknifeResult::estimate, "from all clusters")
      .def_readonly("mean", &an::JackknifeResult::mean)
      .def_readonly("error", &an::JackknifeResult::error)
      .def_readonly("bias_corrected", &an::JackknifeResult::bias_corrected)
      .def_readonly("failed", &an::JackknifeResult::failed)
      .def_readonly("failed_per_quantity", &an::JackknifeResult::failed_per_quantity)
      .def_readonly("replicates", &an::JackknifeResult::replicates)
      .def_readonly("covariance", &an::JackknifeResult::covariance, "row-major");
  m.def(
      "cluster_jackknife",
      [](int n_clusters, const py::function& estimator) {
        const an::ClusterEstimator est = [&estimator](const an::ClusterSubset& s) {
          return call_estimator<std::vector<double>>([&] { return estimator(s).cast<std::vector<double>>(); });
        };
        return an::cluster_jackknife(n_clusters, est);
      },
      py::arg("n_clusters"), py::arg("estimator"),
      "Delete-one-cluster jackknife: the Python callable estimator(subset) gets a ClusterSubset and returns a list "
      "of floats; it is called on all clusters, then on each delete-one subset, and raises gouge.FitError (or "
      "returns NaN for one quantity) when it cannot estimate. Raises FitError for n_clusters < 2 or a failed "
      "full-sample estimate.");

  // Scaling across cases.
  py::class_<an::ScalingPoint>(m, "ScalingPoint", "One case: V2, P, H (DEM units) and its relaxation slip D +- D_err.")
      .def(py::init([](double V2, double P, double H, double D, double D_err, std::vector<int> clusters) {
             return an::ScalingPoint{V2, P, H, D, D_err, std::move(clusters)};
           }),
           py::arg("V2"), py::arg("P"), py::arg("H"), py::arg("D"), py::arg("D_err"),
           py::arg("clusters") = std::vector<int>{})
      .def_readwrite("V2", &an::ScalingPoint::V2)
      .def_readwrite("P", &an::ScalingPoint::P)
      .def_readwrite("H", &an::ScalingPoint::H)
      .def_readwrite("D", &an::ScalingPoint::D)
      .def_readwrite("D_err", &an::ScalingPoint::D_err)
      .def_readwrite("clusters", &an::ScalingPoint::clusters);
  py::class_<an::Estimate>(m, "Estimate", "A value with its standard error.")
      .def_readonly("value", &an::Estimate::value)
      .def_readonly("err", &an::Estimate::err);
  py::class_<an::JointPowerLawFit>(m, "JointPowerLawFit", "D = C V2^a P^b H^h.")
      .def_readonly("C", &an::JointPowerLawFit::C)
      .def_readonly("C_err", &an::JointPowerLawFit::C_err)
      .def_readonly("a", &an::JointPowerLawFit::a, "Estimate or None (not identifiable)")
      .def_readonly("b", &an::JointPowerLawFit::b)
      .def_readonly("h", &an::JointPowerLawFit::h)
      .def_readonly("parameters", &an::JointPowerLawFit::parameters)
      .def_readonly("covariance", &an::JointPowerLawFit::covariance)
      .def_readonly("chi2", &an::JointPowerLawFit::chi2)
      .def_readonly("dof", &an::JointPowerLawFit::dof)
      .def_readonly("chi2_dof", &an::JointPowerLawFit::chi2_dof)
      .def_readonly("p_value", &an::JointPowerLawFit::p_value)
      .def_readonly("points", &an::JointPowerLawFit::points)
      .def_readonly("notes", &an::JointPowerLawFit::notes);
  m.def(
      "fit_joint_power_law", [](const std::vector<an::ScalingPoint>& p) { return an::fit_joint_power_law(p); },
      py::arg("points"), "ln D = ln C + a ln V2 + b ln P + h ln H by weighted least squares. Raises FitError.");
  py::class_<an::HypothesisFit>(m, "HypothesisFit", "A hypothesis D = sum_j theta_j f_j(V2, P, H) fitted to D.")
      .def_readonly("name", &an::HypothesisFit::name)
      .def_readonly("formula", &an::HypothesisFit::formula)
      .def_readonly("parameters", &an::HypothesisFit::parameters)
      .def_readonly("values", &an::HypothesisFit::values)
      .def_readonly("covariance", &an::HypothesisFit::covariance)
      .def_readonly("chi2", &an::HypothesisFit::chi2)
      .def_readonly("dof", &an::HypothesisFit::dof)
      .def_readonly("chi2_dof", &an::HypothesisFit::chi2_dof)
      .def_readonly("p_value", &an::HypothesisFit::p_value)
      .def_readonly("aic", &an::HypothesisFit::aic)
      .def_readonly("rejected", &an::HypothesisFit::rejected);
  m.def("time_controlled_slip", &an::time_controlled_slip, py::arg("point"),
        "V2 H / sqrt(P): D = c time_controlled_slip(point) under hypothesis A (eqs. 6-7).");
  m.def(
      "fit_time_controlled",
      [](const std::vector<an::ScalingPoint>& p, double alpha) { return an::fit_time_controlled(p, alpha); },
      py::arg("points"), py::arg("alpha") = 0.01, "Hypothesis A: D = c V2 H / sqrt(P).");
  m.def(
      "fit_slip_controlled",
      [](const std::vector<an::ScalingPoint>& p, double alpha) { return an::fit_slip_controlled(p, alpha); },
      py::arg("points"), py::arg("alpha") = 0.01, "Hypothesis B: D = k H.");
  m.def(
      "fit_mixed", [](const std::vector<an::ScalingPoint>& p, double alpha) { return an::fit_mixed(p, alpha); },
      py::arg("points"), py::arg("alpha") = 0.01, "D = k H + c V2 H / sqrt(P).");
  py::class_<an::HypothesisComparison>(m, "HypothesisComparison", "A, B and mixed fitted, tested, and the verdict.")
      .def_readonly("A", &an::HypothesisComparison::A)
      .def_readonly("B", &an::HypothesisComparison::B)
      .def_readonly("mixed", &an::HypothesisComparison::mixed)
      .def_readonly("F_vs_A", &an::HypothesisComparison::F_vs_A)
      .def_readonly("p_F_vs_A", &an::HypothesisComparison::p_F_vs_A)
      .def_readonly("F_vs_B", &an::HypothesisComparison::F_vs_B)
      .def_readonly("p_F_vs_B", &an::HypothesisComparison::p_F_vs_B)
      .def_readonly("alpha", &an::HypothesisComparison::alpha)
      .def_property_readonly(
          "verdict", [](const an::HypothesisComparison& c) { return std::string(an::verdict_name(c.verdict)); },
          "'time_controlled', 'slip_controlled', 'mixed', 'indistinguishable' or 'none'")
      .def_readonly("explanation", &an::HypothesisComparison::explanation);
  m.def(
      "compare_hypotheses",
      [](const std::vector<an::ScalingPoint>& p, double alpha) {
        return an::compare_hypotheses(p, an::CompareOptions{alpha});
      },
      py::arg("points"), py::arg("alpha") = 0.01,
      "Fits A, B and mixed and gives the verdict by the rule of docs/analysis.md (chi2 p-values and F-tests at alpha).");
  m.def(
      "cluster_ids", [](const std::vector<an::ScalingPoint>& p) { return an::cluster_ids(p); }, py::arg("points"),
      "The sorted distinct cluster ids the points depend on.");
  m.def(
      "scaling_jackknife",
      [](const std::vector<an::ScalingPoint>& points, const py::function& refit, const py::function& estimator) {
        const an::PointRefit r = [&refit](std::size_t index, int left_out) {
          return call_estimator<std::optional<an::ScalingPoint>>(
              [&] { return refit(index, left_out).cast<std::optional<an::ScalingPoint>>(); });
        };
        const an::PointsEstimator e = [&estimator](std::span<const an::ScalingPoint> p) {
          return call_estimator<std::vector<double>>(
              [&] { return estimator(std::vector<an::ScalingPoint>(p.begin(), p.end())).cast<std::vector<double>>(); });
        };
        return an::scaling_jackknife(points, r, e);
      },
      py::arg("points"), py::arg("refit"), py::arg("estimator"),
      "Cluster jackknife over cluster_ids(points): refit(index, left_out) -> ScalingPoint or None re-measures a point "
      "without a cluster; estimator(points) -> list of floats.");
}

}  // namespace gouge::python
