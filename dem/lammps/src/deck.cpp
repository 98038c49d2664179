// SPDX-License-Identifier: MIT
// LAMMPS decks of a prepared layer (see deck.hpp).
#include "gouge/lammps/deck.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/shear_output.hpp"
#include "gouge/lammps/errors.hpp"

namespace gouge::lammps {

namespace {
// Shortest decimal text that reads back as the same double (as LAMMPS reads it, with strtod); "nan" for NaN.
const auto number = experiments::shortest_text;
}  // namespace

std::string run_command(int np) {
  return "mpirun -np " + std::to_string(np) + " lmp -in " + deck_file_name + " -log " + log_file_name + " -screen none";
}

std::string run_script(int np, const std::string& then) {
  std::ostringstream r;
  const std::string lmp = std::string(" -in ") + deck_file_name + " -log " + log_file_name + " -screen none \"$@\"\n";
  r << "#!/bin/sh\n"
    << "# Run the exported scene in LAMMPS: NP MPI ranks (default " << np << "), LMP the executable (default lmp).\n"
    << "# Then: " << then << "\n"
    << "set -e\n"
    << "cd \"$(dirname \"$0\")\"\n"
    << "NP=${NP:-" << np << "}\n"
    << "LMP=${LMP:-lmp}\n"
    << "if [ \"$NP\" -gt 1 ]; then\n"
    << "  exec mpirun -np \"$NP\" \"$LMP\"" << lmp << "else\n"
    << "  exec \"$LMP\"" << lmp << "fi\n";
  return r.str();
}

std::string wait_file_name(int r) { return "wait_" + std::to_string(r) + ".lammps"; }
std::string record_file_name(int r) { return "record_" + std::to_string(r) + ".lammps"; }

Layer layer_of(const dem::Simulation& sim) {
  Layer l;
  l.scene = sim.scene();
  l.grains = sim.grains();
  l.bottom_wall_grains = sim.bottom_wall_grains();
  l.top_wall_grains = sim.wall_grains() - sim.bottom_wall_grains();
  const auto x = sim.positions();
  double z_top_mean = 0.0;
  for (std::size_t p = l.grains + l.bottom_wall_grains; p < l.grains + sim.wall_grains(); ++p) z_top_mean += x[p].z();
  z_top_mean /= static_cast<double>(l.top_wall_grains);
  l.H0 = sim.thickness();
  l.H_offset = l.H0 - z_top_mean;
  return l;
}

ShearRun shear_run(std::int64_t steps, std::int64_t sample_every) {
  if (steps < 0) throw dem::InvalidParameter("steps", std::to_string(steps), ">= 0", "shear_run");
  if (sample_every < 1) throw dem::InvalidParameter("sample_every", std::to_string(sample_every), ">= 1", "shear_run");
  return {steps, sample_every, std::max<std::int64_t>(sample_every, steps / 100 / sample_every * sample_every)};
}

void check_exportable(const dem::Scene& scene) {
  if (scene.sliding_rule != dem::SlidingRule::linear_history)
    throw UnsupportedModel("sliding_rule", std::string(dem::name(scene.sliding_rule)), "linear_history",
                           "LAMMPS's pair granular tangential linear_history shortens the spring along itself at the "
                           "Coulomb limit (gouge's linear_history); no LAMMPS tangential model puts the force against "
                           "the slip velocity as the paper's rule does");
}

void check_exportable(const experiments::StepOptions& st) {
  // A branch needs a copy of the layer with its contact history. LAMMPS's copy is a restart file, and
  // LAMMPS 29 Sep 2021 (Debian 12) does not restore the granular history from it: measured on the tiny
  // scene, mu at the first step after read_restart is 0.292 against 0.334 continuing without it (docs/lammps.md).
  if (st.branch)
    throw UnsupportedOption("branch", "true", "false",
                            "a branch needs a copy of the layer with its contact history, which LAMMPS's "
                            "write_restart/read_restart does not keep; the deck runs the realizations as successive "
                            "steps on one layer: --set step.branch=false");
  if (st.ramp_tau != 0.0)
    throw UnsupportedOption("ramp_tau", number(st.ramp_tau), "0", "the deck switches the wall velocity at once");
  if (st.independent_seeds)
    throw UnsupportedOption("independent_seeds", "true", "false",
                            "the deck shears one prepared layer; export one scene per seed instead");
}

StepRun step_run(const dem::Simulation& prepared, const experiments::StepOptions& o) {
  experiments::validate(o);
  check_exportable(o);
  check_exportable(prepared.scene());
  StepRun r;
  r.V1 = o.V1;
  r.V2 = o.V2;
  r.V_prepare = o.V_prepare;
  const double dt = prepared.scene().dt;
  r.schedule = experiments::step_schedule(o, prepared.thickness(), experiments::tau_guess(prepared, o), dt);
  r.thermo_every = std::max<std::int64_t>(100, r.schedule.total_steps() / 200);
  return r;
}

namespace {

std::string deck_header(const DeckOrigin& origin, const std::string& what) {
  std::ostringstream d;
  d << "# LAMMPS input deck written by " << origin.writer << ".\n"
    << "# " << what << " read back by " << origin.reader << ".\n"
    << "# Units: LAMMPS lj = gouge's d = k = m = 1. Any variable below can be overridden: lmp -var NAME VALUE.\n"
    << "#\n"
    << "# Contact law: hooke normal (kn = k) with `damping velocity` (F_damp = -zeta v_n, a constant coefficient,\n"
    << "# as in gouge), normal force clamped at >= 0 (limit_damping); tangential linear_history (k_t, no tangential\n"
    << "# damping, Coulomb mu_e): at the Coulomb limit the spring is shortened along itself, gouge's\n"
    << "# contact.sliding_rule = linear_history (docs/lammps.md). The tangential history of the prepared contacts\n"
    << "# is not carried over (a data file has no place for it): D = 0 at the start.\n"
    << "# Top wall: fix setforce zeroes the x, y force of the top grains (they keep vx = V, vy = 0 from the data\n"
    << "# file) and fix aveforce gives each the same z force (F_z - P L^2)/ntop; with equal masses M/ntop the wall\n"
    << "# moves rigidly with M Z'' = F_z - P L^2. Bottom-wall grains are not integrated (they stay at rest).\n\n";
  return d.str();
}

// The model's parameters as deck variables.
std::string model_variables(const Layer& l, std::int64_t thermo_every) {
  const dem::Scene& s = l.scene;
  std::ostringstream d;
  d << "variable        data index " << data_file_name << "\n"
    << "variable        thermo_every index " << thermo_every << "\n"
    << "variable        dt index " << number(s.dt) << "\n"
    << "variable        skin index " << number(s.skin) << "\n"
    << "variable        k index " << number(s.k) << "\n"
    << "variable        kt index " << number(s.k_t) << "\n"
    << "variable        mue index " << number(s.mu_e) << "\n"
    << "variable        zeta index " << number(s.zeta) << "\n"
    << "variable        P index " << number(s.P) << "\n"
    << "variable        L index " << number(s.L) << "\n"
    << "variable        ntop index " << l.top_wall_grains << "\n"
    << "variable        H0 index " << number(l.H0) << "               # thickness at the start of shear\n"
    << "variable        hoff index " << number(l.H_offset) << "   # H = <z of top grains> + hoff (gouge's H)\n\n";
  return d.str();
}

// The system: box, the prepared packing, the contact law.
std::string system_text() {
  return "units           lj\n"
         "atom_style      sphere\n"
         "dimension       3\n"
         "boundary        p p m\n"
         "processors      * * 1           # a layer: decompose in x and y only\n"
         "comm_modify     vel yes\n"
         "read_data       ${data}\n\n"
         "group           grains type 1\n"
         "group           bottom type 2\n"
         "group           top type 3\n\n"
         "pair_style      granular\n"
         "pair_coeff      * * hooke ${k} ${zeta} tangential linear_history ${kt} 0.0 ${mue} damping velocity "
         "limit_damping\n";
}

// Neighbour lists, integration, the walls and the sampled quantities; slip is counted from v_x0.
std::string walls_text() {
  return "neighbor        ${skin} bin\n"
         "neigh_modify    delay 0 every 1 check yes exclude type 2 2 exclude type 3 3 exclude type 2 3\n"
         "timestep        ${dt}\n\n"
         "fix             integrate_grains grains nve/sphere\n"
         "fix             integrate_top top nve\n"
         "variable        fext equal -${P}*${L}*${L}/${ntop}\n"
         "fix             wallxy top setforce 0.0 0.0 NULL\n"
         "fix             wallz top aveforce NULL NULL v_fext\n\n"
         "variable        t equal time\n"
         "variable        slip equal xcm(top,x)-v_x0\n"
         "variable        V equal vcm(top,x)\n"
         "variable        mu equal -f_wallxy[1]/(${P}*${L}*${L})\n"
         "variable        H equal xcm(top,z)+${hoff}\n"
         "variable        strain equal v_slip/${H0}\n"
         "compute         contacts grains contact/atom\n"
         "compute         ncontacts grains reduce sum c_contacts\n"
         "variable        cpa equal c_ncontacts/count(grains)\n"
         "compute         ke grains ke\n"
         "compute         erot grains erotate/sphere\n"
         "variable        ke equal c_ke+c_erot\n"
         "thermo_style    custom step time v_mu v_H v_cpa cpu\n"
         "thermo          ${thermo_every}\n"
         "thermo_modify   norm no flush yes\n";
}

}  // namespace

std::string shear_deck(const Layer& l, const ShearRun& run, const DeckOrigin& origin) {
  check_exportable(l.scene);
  std::ostringstream d;
  d << deck_header(origin, std::string("Shears the packing gouge prepared (") + data_file_name +
                               ": type 1 gouge grains, 2 bottom wall, 3 top wall,\n# velocities included) with gouge's "
                               "contact model; writes " +
                               series_file_name + " (one row per sample),\n#")
    << "variable        steps index " << run.steps << "            # shear steps\n"
    << "variable        sample index " << run.sample_every << "           # sample every\n"
    << model_variables(l, run.thermo_every) << system_text() << "\n"
    << "variable        x0 equal $(xcm(top,x):%.17g)\n"
    << walls_text() << "\n"
    << "# Samples, gouge's series.csv columns:";
  for (const char* c : series_columns) d << ' ' << c;
  d << "\nfix             series all ave/time ${sample} 1 ${sample} v_t v_slip v_V v_mu v_H v_strain v_cpa v_ke file "
    << series_file_name << " format \" %.17g\"\n\n"
    << "run             ${steps}\n";
  return d.str();
}

std::string step_deck(const Layer& l, const StepRun& run, const DeckOrigin& origin) {
  check_exportable(l.scene);
  const experiments::StepSchedule& s = run.schedule;
  std::ostringstream d;
  d << deck_header(origin, std::string("A velocity step on the packing gouge prepared (") + data_file_name +
                               ": type 1 gouge grains, 2 bottom wall,\n# 3 top wall): gouge dem step's protocol; writes "
                               "wait_R.lammps and record_R.lammps (R = 1 .. the\n# realizations; one row per step),")
    << "variable        Vprep index " << number(run.V_prepare) << "\n"
    << "variable        V1 index " << number(run.V1) << "\n"
    << "variable        V2 index " << number(run.V2) << "\n"
    << "variable        prep_steps index " << s.prepare_steps << "     # at V_prepare: prepare_strain H0 / V_prepare\n"
    << "variable        settle_steps index " << s.settle_steps
    << "   # then at V1: max(wait_tau tau_guess, settle_slip / V1)\n"
    << "variable        wait_steps index " << s.wait_steps << "     # at V1 before each switch (recorded)\n"
    << "variable        record_steps index " << s.record_steps << "   # at V2 after each switch (recorded)\n"
    << "variable        realizations index " << s.realizations << "\n"
    << model_variables(l, run.thermo_every) << system_text() << "\n"
    << "variable        x0 equal 0.0\n"
    << walls_text() << "\n"
    << "# 1. Preparation: shear at V_prepare, then at V1.\n"
    << "velocity        top set ${Vprep} 0.0 NULL units box\n"
    << "run             ${prep_steps}\n"
    << "velocity        top set ${V1} 0.0 NULL units box\n"
    << "run             ${settle_steps}\n\n"
    << "# 2. Realizations, successive steps on the one layer: wait at V1, switch to V2 and record, back to V1.\n"
    << "variable        r loop ${realizations}\n"
    << "label           realization\n"
    << "variable        x0 equal $(xcm(top,x):%.17g)\n"
    << "fix             phase all ave/time 1 1 1 v_slip v_mu v_H file wait_${r}.lammps format \" %.17g\"\n"
    << "run             ${wait_steps}\n"
    << "unfix           phase\n"
    << "velocity        top set ${V2} 0.0 NULL units box\n"
    << "variable        x0 equal $(xcm(top,x):%.17g)\n"
    << "fix             phase all ave/time 1 1 1 v_slip v_mu v_H file record_${r}.lammps format \" %.17g\"\n"
    << "run             ${record_steps}\n"
    << "unfix           phase\n"
    << "velocity        top set ${V1} 0.0 NULL units box\n"
    << "next            r\n"
    << "jump            SELF realization\n"
    << "print           \"gouge: velocity step complete\"\n";
  return d.str();
}

}  // namespace gouge::lammps
