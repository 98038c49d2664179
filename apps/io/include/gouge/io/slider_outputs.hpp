// SPDX-License-Identifier: MIT
// The outputs of `gouge slider` (one slip, driven cycles, the quasi-static slider: trajectory.csv, events.csv,
// summary.json) and of `gouge slider scan` (the --grid axes, every point's scene read and checked, scan.csv and
// scan.json), each set written into DIR as one OutputSet (complete files only), and the scene's blocks for the slider's run-time solvers.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/io/config.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "gouge/io/slider_scene.hpp"
#include "gouge/slider/slider.hpp"

namespace gouge::io {

// The blocks of a scene (slider.mode = "single" or "cycles"): the law of mu, or rate-and-state.
[[nodiscard]] slider::AnyBlock block_of(const SliderScene& sc);
[[nodiscard]] slider::AnyRateStateBlock rate_state_block_of(const SliderScene& sc);

// Trajectory points per slip of driven cycles: max(50, output.samples / slider.events), 0 without a trajectory.
[[nodiscard]] std::size_t samples_per_event(const SliderScene& sc);

// What the start's friction is compared with when the block never starts: "mu_ss(0), the friction at rest",
// "mu_ss(kappa v_init), ..." or, for rate-and-state, "mu_ss(v_init), ...".
[[nodiscard]] std::string at_rest_text(const SliderScene& sc);

// The summary's law_source: friction.preset's record (the paper's law and why) when the scene takes the preset,
// else what --params recorded (params_source, null without --params).
[[nodiscard]] nlohmann::json law_source_of(const SliderScene& sc, const nlohmann::json& params_source);

// The inputs every summary records (add_provenance).
struct SliderProvenance {
  const SliderInputs& inputs;
  const Config& cfg;
  const nlohmann::json& law_source;
};

// One slip: trajectory.csv (t,x,v,mu,mu_ss; output.trajectory) and summary.json (output.summary) with the Result,
// the law, the solver and, for a physical scene, the stop, slip and v_max in SI. wall_total is the solve with its
// sampling [s].
void write_single(const std::filesystem::path& dir, const SliderScene& sc, const slider::Result& r,
                  const std::vector<slider::Sample>& trajectory, double wall_total, const SliderProvenance& from);
// Driven cycles: events.csv, trajectory.csv (t,x,v,mu,mu_ss,slipping) and summary.json.
void write_cycles(const std::filesystem::path& dir, const SliderScene& sc, const slider::CyclesResult& c,
                  const SliderProvenance& from);
// The quasi-static slider: trajectory.csv (t,V_lp,load_point,slip,mu,v,theta,theta2) and summary.json.
void write_quasi_static(const std::filesystem::path& dir, const SliderScene& sc, const slider::QuasiStaticResult& r,
                        const SliderProvenance& from);

// `gouge slider scan --grid KEY=v1,v2,...`: the axes, each a scene key with its numbers. InputError for a
// malformed --grid, a key given twice or also by --set (sets), a key that cannot be scanned (solver.*, output.*,
// slider.mode: one integrator serves every solve), or no --grid at all.
[[nodiscard]] std::vector<slider::ScanAxis> read_scan_axes(const std::vector<std::string>& grid,
                                                           const std::vector<std::string>& sets);

// Every point's scene (the inputs with the point's keys set), read and checked before anything is solved: the
// blocks, the first point's scene and Config (its method and tolerances serve every solve) and the law_source.
// InputError for a point out of range, a mode other than single slips of the laws of mu, or more than 1e7 points.
struct ScanScenes {
  std::vector<std::vector<double>> points;
  std::vector<slider::AnyBlock> blocks;
  SliderScene first;
  Config first_cfg;
  nlohmann::json law_source;
};
[[nodiscard]] ScanScenes read_scan_scenes(const SliderInputs& inputs, const std::vector<slider::ScanAxis>& axes);

// scan.csv (the grid keys, status, every Result field, failure) and scan.json (counts, timing, grid, method,
// tolerances, provenance).
void write_scan(const std::filesystem::path& dir, const std::vector<slider::ScanAxis>& axes, const slider::ScanResult& r,
                const ScanScenes& scenes, const SliderInputs& inputs);

}  // namespace gouge::io
