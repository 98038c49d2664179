// SPDX-License-Identifier: MIT
// Installed-package check: the Fig. 4 slip with cvode-bdf against gsl-rk8pd, a fit, a DEM scene, and (with the
// command line installed) a scene and a params.json read by gouge::io.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gouge/analysis/fits.hpp>
#include <gouge/friction/steady.hpp>
#include <gouge/slider/slider.hpp>
#ifdef HAVE_GOUGE_DEM
#include <gouge/dem/scene.hpp>
#endif
#ifdef HAVE_GOUGE_IO
#include <gouge/io/errors.hpp>
#include <gouge/io/lammps_export.hpp>
#include <gouge/io/params.hpp>
#include <gouge/io/slider_scene.hpp>
#endif

int main() {
  namespace gs = gouge::slider;
  const gs::SpringBlock<gouge::friction::Power> block{1.0, 0.6, 1.0, {0.3, 0.2, 0.3}};
  gs::Tolerances tol;
  tol.rtol = 1e-10;
  const gs::Result a = gs::solve(block, gs::Method::cvode_bdf, tol);
  const gs::Result b = gs::solve(block, gs::Method::gsl_rk8pd, tol);
  std::printf("Fig. 4: stop %.9f slip %.9f (cvode-bdf), stop %.9f (gsl-rk8pd)\n", a.stop_time, a.slip, b.stop_time);
  if (std::abs(a.stop_time - 3.7600892) > 1e-6 || std::abs(a.stop_time - b.stop_time) > 1e-7) return 1;
  std::vector<double> x, y;
  for (int i = 0; i < 30; ++i) {
    x.push_back(0.1 * i);
    y.push_back(1.0 + 0.5 * std::exp(-x.back() / 0.7));
  }
  const auto f = gouge::analysis::fit_relaxation(x, y);
  if (std::abs(f.D_c - 0.7) > 1e-8) return 1;
#ifdef HAVE_GOUGE_DEM
  gouge::dem::Scene scene;
  gouge::dem::validate(scene);
  std::printf("DEM default scene: %lld grains\n", static_cast<long long>(gouge::dem::grain_count(scene)));
#endif
#ifdef HAVE_GOUGE_IO
  // A slider scene and a params.json read as the command line reads them (gouge::io, installed with the CLI).
  gouge::io::Config cfg = gouge::io::Config::load(std::nullopt, {"friction.law=\"power\"", "slider.C=1"});
  const gouge::io::SliderScene sc = gouge::io::read_slider_scene(cfg);
  const auto law = gouge::io::parse_params_law(R"({"c": 1.0, "mu0": 0.3, "s": 0.2, "phi": 0.3})", "p.json");
  if (sc.mu_s != 0.6 || law.source["model"] != "time-controlled") return 1;
  std::printf("gouge::io: a slider scene and a params.json read\n");
  try {  // the LAMMPS import (gouge::io over gouge::lammps, linked through the installed targets)
    (void)gouge::io::import_lammps("no-such-export", {});
    return 1;
  } catch (const gouge::io::InputError& e) {
    std::printf("gouge::io: import_lammps refuses a missing directory: %s\n", e.what());
  }
#endif
  std::printf("consumer: ok\n");
  return 0;
}
