// SPDX-License-Identifier: MIT
// dem_bench: the gouge side of bench/dem_vs_lammps.
//
//   dem_bench prepare --out DIR [--set KEY=VALUE ...]
//       Build the scene, compress it to P (experiments::prepare) and write, of exactly the same state:
//         DIR/prepared.chk   gouge checkpoint (Simulation::save)
//         DIR/lammps.data    LAMMPS data file (atom_style sphere; type 1 gouge, 2 bottom wall, 3 top wall)
//         DIR/prepared.json  counts, wall geometry, timings (for the driver and the LAMMPS deck variables)
//   dem_bench shear --checkpoint FILE --steps N [--threads T] [--sample S] [--block B] [--dt DT]
//                   [--series FILE] [--save FILE] [--start-at UNIX] [--warm-up-ms MS]
//       Load the checkpoint (optionally with the time step replaced by DT), shear N steps on T OpenMP
//       threads, sampling mu and H every S steps and writing one CSV row per B steps (block means, and the
//       block's wall time: block_seconds). --save: the state after the shear, as a checkpoint for --checkpoint.
//       --start-at: the shear loop starts at that wall-clock time (seconds since the epoch; for runs started
//       together in separate processes, the driver's host-ceiling pair).
//       --warm-up-ms: before the loop's clock starts, all T threads spin for MS milliseconds, so that the loop
//       begins with its OpenMP team formed and every CPU it runs on awake, as LAMMPS's timed loop begins after
//       its setup has run on every rank. Without it, a T > 1 loop's first 1000 steps here took ~15 % longer than
//       its others (the thread's creation and an idle vCPU's wake-up).
//       Prints a JSON summary: particle-steps per second of the shear loop only (and the wall time of its
//       fastest block of B steps), contacts per particle, and a hash of the final particle state (state_hash:
//       equal hashes = bit-identical trajectories).
//   dem_bench walls --checkpoint FILE --steps N [--threads T] [--rounds R]
//       The walls' state at every step, by step(1) calls and by run_probed, in alternating rounds (cmd_walls).
//
// Particle-steps are counted with the gouge grains only (wall grains excluded), identically for LAMMPS.
#include <gouge/lammps/data_file.hpp>
#include <gouge/dem/simulation.hpp>
#include <gouge/experiments/prepare.hpp>

#include <omp.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using gouge::dem::Scene;
using gouge::dem::Simulation;

[[noreturn]] void usage(const std::string& msg) {
    std::cerr << "dem_bench: " << msg << "\n"
              << "usage: dem_bench prepare --out DIR [--set KEY=VALUE ...]\n"
              << "       dem_bench shear --checkpoint FILE --steps N [--threads T] [--sample S] [--block B]"
                 " [--dt DT] [--series FILE] [--save FILE]\n"
                 "                       [--start-at UNIX] [--warm-up-ms MS]\n"
              << "       dem_bench walls --checkpoint FILE --steps N [--threads T] [--rounds R]\n";
    std::exit(2);
}

double to_double(const std::string& key, const std::string& v) {
    try {
        std::size_t pos = 0;
        const double d = std::stod(v, &pos);
        if (pos != v.size()) throw std::invalid_argument("trailing characters");
        return d;
    } catch (const std::exception&) {
        usage(key + " = '" + v + "' is not a number");
    }
}

void set_scene_key(Scene& s, const std::string& key, const std::string& value) {
    const std::map<std::string, double*> dbl = {{"L", &s.L},
                                                {"H", &s.H},
                                                {"packing_fraction", &s.packing_fraction},
                                                {"P", &s.P},
                                                {"V", &s.V},
                                                {"wall_mass", &s.wall_mass},
                                                {"k", &s.k},
                                                {"k_t", &s.k_t},
                                                {"mu_e", &s.mu_e},
                                                {"zeta", &s.zeta},
                                                {"m", &s.m},
                                                {"dt", &s.dt},
                                                {"skin", &s.skin},
                                                {"max_overlap", &s.max_overlap},
                                                {"wall_jitter", &s.wall_jitter},
                                                {"insert_packing_fraction", &s.insert_packing_fraction},
                                                {"prepare_max_time", &s.prepare_max_time},
                                                {"settle_time", &s.settle_time},
                                                {"settle_pressure_tol", &s.settle_pressure_tol},
                                                {"settle_kinetic_energy", &s.settle_kinetic_energy},
                                                {"compress_speed_max", &s.compress_speed_max}};
    if (auto it = dbl.find(key); it != dbl.end()) {
        *it->second = to_double(key, value);
        return;
    }
    if (key == "n_grains") {
        s.n_grains = static_cast<std::int64_t>(to_double(key, value));
        return;
    }
    if (key == "seed") {
        s.seed = static_cast<std::uint64_t>(to_double(key, value));
        return;
    }
    usage("unknown scene key '" + key + "'");
}

double process_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// FNV-1a over the bytes of every per-particle array (positions, velocities, spins, forces, torques): equal
// hashes after the same steps from the same checkpoint mean bit-identical trajectories (builds, ISAs, threads).
std::uint64_t state_hash(const Simulation& sim) {
    std::uint64_t h = 1469598103934665603ull;
    auto add = [&h](std::span<const Eigen::Vector3d> a) {
        const auto* b = reinterpret_cast<const unsigned char*>(a.data());
        for (std::size_t q = 0; q < a.size() * sizeof(Eigen::Vector3d); ++q) h = (h ^ b[q]) * 1099511628211ull;
    };
    add(sim.positions());
    add(sim.velocities());
    add(sim.angular_velocities());
    add(sim.forces());
    add(sim.torques());
    return h;
}

// The wall clock (seconds since the epoch), so that runs in different processes can be set side by side.
double unix_seconds() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ------------------------------------------------------------------------------------------ prepare ----
// "--key value" pairs: each key's handler gets its value; an unknown key or a missing value is a usage error.
using Handlers = std::map<std::string, std::function<void(const std::string& key, const std::string& value)>>;
void parse_options(const std::vector<std::string>& args, const Handlers& handlers) {
    for (std::size_t a = 0; a < args.size(); ++a) {
        const auto h = handlers.find(args[a]);
        if (h == handlers.end()) usage("unknown option '" + args[a] + "'");
        if (a + 1 >= args.size()) usage(args[a] + " needs a value");
        h->second(args[a], args[a + 1]);
        ++a;
    }
}
template <class T>
auto number_into(T& out) {
    return [&out](const std::string& key, const std::string& v) { out = static_cast<T>(to_double(key, v)); };
}
auto text_into(std::string& out) {
    return [&out](const std::string&, const std::string& v) { out = v; };
}

void save_checkpoint(const Simulation& sim, const std::string& path) {
    std::ofstream chk(path, std::ios::binary);
    sim.save(chk);
    if (!chk) throw std::runtime_error("cannot write " + path);
}

int cmd_prepare(const std::vector<std::string>& args) {
    Scene scene;
    std::string out;
    int threads = 0;
    parse_options(args, {{"--out", text_into(out)},
                         {"--threads", number_into(threads)},
                         {"--set", [&](const std::string&, const std::string& kv) {
                              const auto eq = kv.find('=');
                              if (eq == std::string::npos) usage("--set needs KEY=VALUE, got '" + kv + "'");
                              set_scene_key(scene, kv.substr(0, eq), kv.substr(eq + 1));
                          }}});
    if (out.empty()) usage("prepare needs --out DIR");
    if (threads > 0) omp_set_num_threads(threads);
    {
        std::error_code ec;  // a missing DIR is made (before the preparation, so that a bad path fails at once)
        std::filesystem::create_directories(out, ec);
        if (ec) throw std::runtime_error("--out " + out + ": cannot create the directory: " + ec.message());
    }

    const auto t0 = std::chrono::steady_clock::now();
    Simulation sim(scene);
    const bool settled = gouge::experiments::prepare(sim).settled;
    const double t_prepare = seconds_since(t0);

    save_checkpoint(sim, out + "/prepared.chk");

    const auto x = sim.positions();
    const std::size_t ng = sim.grains(), nb = sim.bottom_wall_grains(), nw = sim.wall_grains();
    const std::size_t nt = nw - nb, n = ng + nw;
    const Scene& s = sim.scene();
    const double m_top = s.wall_mass / static_cast<double>(nt);  // as lammps::write_data gives each top grain
    double z_top_mean = 0.0;
    for (std::size_t p = ng + nb; p < n; ++p) z_top_mean += x[p].z();
    z_top_mean /= static_cast<double>(nt);
    {
        std::ofstream d(out + "/lammps.data");
        gouge::lammps::write_data(
            d, sim, "gouge prepared packing (dem_bench prepare): types 1 gouge grain, 2 bottom wall, 3 top wall");
        if (!d) throw std::runtime_error("cannot write " + out + "/lammps.data");
    }
    std::ofstream j(out + "/prepared.json");
    j.precision(17);
    j << "{\n  \"settled\": " << (settled ? "true" : "false") << ",\n  \"prepare_seconds\": " << t_prepare
      << ",\n  \"prepare_steps\": " << sim.steps() << ",\n  \"threads\": " << omp_get_max_threads()
      << ",\n  \"grains\": " << ng << ",\n  \"bottom_wall_grains\": " << nb << ",\n  \"top_wall_grains\": " << nt
      << ",\n  \"top_grain_mass\": " << m_top << ",\n  \"L\": " << s.L << ",\n  \"P\": " << s.P << ",\n  \"V\": " << s.V
      << ",\n  \"dt\": " << s.dt << ",\n  \"skin\": " << s.skin << ",\n  \"k\": " << s.k << ",\n  \"k_t\": " << s.k_t
      << ",\n  \"mu_e\": " << s.mu_e << ",\n  \"zeta\": " << s.zeta << ",\n  \"wall_mass\": " << s.wall_mass
      << ",\n  \"seed\": " << s.seed << ",\n  \"H0\": " << sim.thickness() << ",\n  \"top_wall_z\": " << sim.top_wall_z()
      << ",\n  \"top_grain_mean_z\": " << z_top_mean << ",\n  \"H_offset_from_top_mean_z\": " << sim.thickness() - z_top_mean
      << ",\n  \"mu0\": " << sim.mu() << ",\n  \"contacts_per_particle0\": " << sim.contacts_per_particle() << "\n}\n";
    std::cout << "prepared " << ng << " grains + " << nw << " wall grains in " << t_prepare << " s (" << sim.steps()
              << " steps, settled=" << settled << "), H0 = " << sim.thickness() << "\n";
    return 0;
}

// -------------------------------------------------------------------------------------------- shear ----
// Load a checkpoint, optionally replacing the time step. The engine has no set_time_step(); the scene is
// serialised at a fixed place (magic, version, L, H, n_grains, packing_fraction, walls, P, V, wall_mass,
// k, k_t, mu_e, zeta, m, dt). We patch dt there and verify it through scene() after loading, so a change
// of the checkpoint layout fails loudly instead of silently running the wrong dt.
Simulation load_checkpoint(const std::string& path, double dt_new) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw std::runtime_error("cannot open checkpoint " + path);
    std::string bytes(static_cast<std::size_t>(in.tellg()), '\0');  // one read, not a character at a time
    in.seekg(0);
    if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
        throw std::runtime_error("cannot read checkpoint " + path);
    if (dt_new > 0.0) {
        constexpr std::size_t off = 8 + 4 + 4 * 8 + 1 + 8 * 8;
        std::istringstream probe(bytes, std::ios::binary);
        const double dt_old = Simulation::load(probe).scene().dt;
        double at = 0.0;
        if (bytes.size() < off + 8) throw std::runtime_error("checkpoint too short to patch dt");
        std::memcpy(&at, bytes.data() + off, 8);
        if (at != dt_old) throw std::runtime_error("checkpoint layout changed: cannot patch dt (bench needs update)");
        std::memcpy(bytes.data() + off, &dt_new, 8);
    }
    std::istringstream s(bytes, std::ios::binary);
    Simulation sim = Simulation::load(s);
    if (dt_new > 0.0 && sim.scene().dt != dt_new) throw std::runtime_error("dt patch did not take effect");
    return sim;
}

int cmd_shear(const std::vector<std::string>& args) {
    std::string checkpoint, series, save;
    std::int64_t steps = 0, sample = 10, block = 1000;
    int threads = 1;
    double dt = 0.0, start_at = 0.0, warm_up_ms = 0.0;
    parse_options(args, {{"--checkpoint", text_into(checkpoint)},
                         {"--steps", number_into(steps)},
                         {"--threads", number_into(threads)},
                         {"--sample", number_into(sample)},
                         {"--block", number_into(block)},
                         {"--dt", number_into(dt)},
                         {"--series", text_into(series)},
                         {"--save", text_into(save)},
                         {"--start-at", number_into(start_at)},
                         {"--warm-up-ms", number_into(warm_up_ms)}});
    if (checkpoint.empty() || steps <= 0) usage("shear needs --checkpoint FILE and --steps N > 0");
    if (!(warm_up_ms >= 0.0 && warm_up_ms <= 10000.0)) usage("--warm-up-ms: allowed 0 to 10000");
    if (sample < 1 || block < sample || block % sample != 0) usage("need 1 <= sample, block a multiple of sample");
    omp_set_num_threads(threads);

    Simulation sim = load_checkpoint(checkpoint, dt);
    const double P = sim.scene().P, L = sim.scene().L;
    std::ofstream csv;
    if (!series.empty()) {
        csv.open(series);
        csv.precision(10);
        csv << "step,slip,mu,H,contacts_per_particle,block_seconds\n";
    }
    double mu_sum = 0.0, h_sum = 0.0, cpa_sum = 0.0;
    std::int64_t n_samp = 0, n_rows = 0, since_row = 0;
    const std::int64_t step0 = sim.steps();
    // the fastest block of `block` steps (its wall time, from one row to the next): on a shared machine, a figure
    // for A/B comparisons that bursts of other work reach less than the whole loop's time
    double min_block = std::numeric_limits<double>::infinity();
    auto t_row = std::chrono::steady_clock::now();
    // The walls' state of every step comes with run_probed; the team stops only for the rows (every `block`
    // steps, for the contact count), not at every sample.
    auto observe = [&](const Simulation& s) {
        for (const gouge::dem::WallProbe& p : s.probes()) {
            if ((p.step - step0) % sample != 0) continue;
            mu_sum += -p.wall_force_x / (P * L * L);
            h_sum += p.thickness;
            ++n_samp;
            since_row += sample;
            if (since_row < block) continue;
            // a row: p is the newest probe (rows come every `block` steps, as the observer), s its state
            const auto now = std::chrono::steady_clock::now();
            const double block_seconds = std::chrono::duration<double>(now - t_row).count();
            min_block = std::min(min_block, block_seconds);
            const double cpa = s.contacts_per_particle();
            cpa_sum += cpa;
            ++n_rows;
            if (csv.is_open())
                csv << p.step - step0 << ',' << p.slip << ',' << mu_sum / static_cast<double>(n_samp) << ','
                    << h_sum / static_cast<double>(n_samp) << ',' << cpa << ',' << block_seconds << '\n';
            mu_sum = h_sum = 0.0;
            n_samp = 0;
            since_row = 0;
            t_row = std::chrono::steady_clock::now();  // the row's own work (cpa, csv) is not the next block's
        }
    };
    const std::int64_t rebuilds0 = sim.neighbour_rebuilds();
    if (start_at > 0.0) {
        if (unix_seconds() > start_at)
            usage("--start-at " + std::to_string(start_at) + " had passed when the loop was ready");
        std::this_thread::sleep_until(std::chrono::system_clock::time_point(
            std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(start_at))));
    }
    if (warm_up_ms > 0.0) {
#pragma omp parallel num_threads(threads)
        {
            const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double, std::milli>(warm_up_ms);
            while (std::chrono::steady_clock::now() < until) {
            }
        }
    }
    const double cpu0 = process_cpu_seconds();  // (after the warm-up: the loop's CPU time only)
    const double unix0 = unix_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    t_row = t0;
    const std::int64_t done = sim.run_probed(steps, observe, block);
    const double wall = seconds_since(t0);
    const double unix1 = unix_seconds();
    const double cpu = process_cpu_seconds() - cpu0;
    if (!save.empty()) save_checkpoint(sim, save);
    const double ps = static_cast<double>(sim.grains()) * static_cast<double>(done) / wall;
    std::cout.precision(10);
    std::cout << "{\"code\": \"gouge\", \"threads\": " << threads << ", \"steps\": " << done
              << ", \"dt\": " << sim.scene().dt << ", \"grains\": " << sim.grains()
              << ", \"wall_grains\": " << sim.wall_grains() << ", \"loop_seconds\": " << wall << ", \"cpu_seconds\": " << cpu
              << ", \"particle_steps_per_second\": " << ps << ", \"block_steps\": " << block
              << ", \"min_block_seconds\": " << (n_rows ? min_block : wall)
              << ", \"loop_start_unix\": " << std::setprecision(17) << unix0 << ", \"loop_end_unix\": " << unix1
              << std::setprecision(10) << ", \"contacts_per_particle\": "
              << (n_rows ? cpa_sum / static_cast<double>(n_rows) : sim.contacts_per_particle())
              << ", \"neighbour_rebuilds\": " << sim.neighbour_rebuilds() - rebuilds0 << ", \"slip\": " << sim.slip()
              << ", \"final_H\": " << sim.thickness() << ", \"state_hash\": \"" << std::hex << state_hash(sim) << std::dec
              << "\"}\n";
    return 0;
}

// The walls' state at every step, two ways, in alternating rounds from the same state: N calls of step(1)
// reading mu() and thickness() after each (what the velocity-step loops did), and run_probed in observer calls
// every 1000 steps. One JSON line per run; equal sums = the same trajectory.
int cmd_walls(const std::vector<std::string>& args) {
    std::string checkpoint;
    std::int64_t steps = 0, rounds = 3;
    int threads = 1;
    parse_options(args, {{"--checkpoint", text_into(checkpoint)},
                         {"--steps", number_into(steps)},
                         {"--threads", number_into(threads)},
                         {"--rounds", number_into(rounds)}});
    if (checkpoint.empty() || steps <= 0 || rounds < 1)
        usage("walls needs --checkpoint FILE, --steps N > 0, --rounds R >= 1");
    omp_set_num_threads(threads);
    std::cout.precision(10);
    for (std::int64_t r = 0; r < rounds; ++r) {
        for (const char* way : {"step1", "run_probed"}) {
            Simulation sim = load_checkpoint(checkpoint, 0.0);
            double mu = 0.0, H = 0.0;
            const auto t0 = std::chrono::steady_clock::now();
            if (way[0] == 's') {
                for (std::int64_t n = 0; n < steps; ++n) {
                    sim.step(1);
                    mu += sim.mu();
                    H += sim.thickness();
                }
            } else {
                sim.run_probed(
                    steps,
                    [&](const Simulation& s) {
                        for (const gouge::dem::WallProbe& p : s.probes()) mu += p.mu, H += p.thickness;
                    },
                    1000);
            }
            const double wall = seconds_since(t0);
            std::cout << "{\"way\": \"" << way << "\", \"round\": " << r << ", \"threads\": " << threads
                      << ", \"steps\": " << steps << ", \"loop_seconds\": " << wall << ", \"mu_sum\": " << mu
                      << ", \"H_sum\": " << H << ", \"state_hash\": \"" << std::hex << state_hash(sim) << std::dec
                      << "\"}\n";
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) usage("missing command");
    const std::string cmd = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    try {
        if (cmd == "prepare") return cmd_prepare(args);
        if (cmd == "shear") return cmd_shear(args);
        if (cmd == "walls") return cmd_walls(args);
        usage("unknown command '" + cmd + "'");
    } catch (const gouge::dem::PhysicsFailure& e) {
        std::cerr << "dem_bench: physics failure: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "dem_bench: " << e.what() << "\n";
        return 2;
    }
}
