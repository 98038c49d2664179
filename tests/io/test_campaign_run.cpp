// SPDX-License-Identifier: MIT
// gouge::io's campaign runs: the plan against the layer files already committed, campaign.json, a layer's file
// and the count still to run.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "gouge/io/campaign_run.hpp"
#include "gouge/io/errors.hpp"
#include "scratch.hpp"

using namespace gouge;
namespace fs = std::filesystem;

TEST_CASE("plan_campaign: groups checked, finished layers found, campaign.json and layer files", "[io][campaign_run]") {
  const fs::path dir = io::test::scratch_dir("campaign_run");
  std::ofstream(dir / "layer.toml") << "[geometry]\nL = 5\nH = 4\n[loading]\nP = 1e-2\n";
  std::ofstream(dir / "c.toml") << "scene = \"layer.toml\"\n[protocol]\nV1 = 1e-3\n"
                                << "[[group]]\nname = \"g\"\nV2 = [1e-2]\nlayers = 3\nfirst_seed = 7\n"
                                << "[[group]]\nname = \"h\"\nV2 = [1e-2]\nlayers = 1\nfirst_seed = 20\n";
  const std::string file = (dir / "c.toml").string();
  const fs::path out = dir / "out";
  CHECK_THROWS_WITH(io::plan_campaign(file, out, {"x"}, std::nullopt), "--group 'x' is not a group of " + file);
  CHECK_FALSE(fs::exists(out));

  const io::CampaignRun all = io::plan_campaign(file, out, {}, std::nullopt);
  CHECK(all.plan.todo.size() == 4);
  CHECK(all.plan.done == 0);
  CHECK(io::layers_remaining(all) == 4);
  std::ifstream is(out / "campaign.json");
  const nlohmann::json record = nlohmann::json::parse(is);
  CHECK(record["campaign"] == file);
  CHECK(record["groups"].size() == 2);
  CHECK(record["groups"][1]["first_seed"] == 20);

  const experiments::LayerJob job = all.plan.todo.front();
  CHECK(io::layer_tag(all, job) == "g/7");
  io::write_layer(all, job, experiments::LayerRecord{}, 1.5);
  CHECK(fs::exists(io::layer_path(out, all.groups[0], 7)));
  // The next run finds it; only group g, at most 2 layers of it now.
  const io::CampaignRun next = io::plan_campaign(file, out, {"g"}, 2);
  CHECK(next.plan.done == 1);
  REQUIRE(next.plan.todo.size() == 1);
  CHECK(io::layer_tag(next, next.plan.todo[0]) == "g/8");
  CHECK(io::layers_remaining(next) == 3);
  fs::remove_all(dir);
}

namespace {

// A campaign of one tiny layer (L = 4, H = 3) whose protocol runs in well under a second: two origins, two V2.
fs::path tiny_campaign(const fs::path& dir, const std::string& V2) {
  std::ofstream(dir / "layer.toml") << "[geometry]\nL = 4\nH = 3\n[loading]\nP = 1e-2\n"
                                    << "[preparation]\nmax_time = 600\nsettle_time = 10\n";
  std::ofstream(dir / "c.toml") << "scene = \"layer.toml\"\n[protocol]\nV1 = 1e-3\nV_prepare = 1e-2\n"
                                << "prepare_strain = 0.1\nsettle_slip = 0.1\ngate_slip = 0.1\ngate_batches = 4\n"
                                << "max_extensions = 0\ntrace_slip = 0.02\nbefore_slip = 0.05\nrecord_slip = 0.05\n"
                                << "record_time = 0\nlog_per_decade = 2\nuniform_samples = 3\norigins = 2\n"
                                << "origin_spacing = 0.04\nV2 = " << V2 << "\n"
                                << "[[group]]\nname = \"g\"\nlayers = 1\nfirst_seed = 3\n";
  return dir / "c.toml";
}

// Runs the planned layers with checkpoints; the checkpoint store throws after `kill_after` of them (a run killed
// right after writing one); written counts them.
experiments::LayerRunOutcome run_with_checkpoints(const io::CampaignRun& run, int kill_after, int& written) {
  written = 0;
  experiments::LayerRunEvents events;
  events.resume = [&](const experiments::LayerJob& job) { return io::resume_point(run, job); };
  events.checkpoint = [&](const experiments::LayerJob& job, const experiments::LayerCheckpoint& c, double s) {
    io::write_checkpoint(run, job, c, s);
    if (++written == kill_after) throw std::runtime_error("killed");
  };
  events.completed = [&](const experiments::LayerJob& job, int, const experiments::LayerRecord& r, double s) {
    io::write_layer(run, job, r, s);
  };
  return experiments::run_layers(run.specs, run.plan.todo, 1, events);
}

}  // namespace

TEST_CASE("campaign checkpoints: a killed layer resumes and records what the uninterrupted run records",
          "[io][campaign_run][dem]") {
  const fs::path dir = io::test::scratch_dir("campaign_resume");
  const std::string file = tiny_campaign(dir, "[3e-3, 1e-2]").string();
  const fs::path out = dir / "out";
  // The uninterrupted layer, as its file holds it (wall time aside).
  const io::CampaignRun run = io::plan_campaign(file, out, {}, std::nullopt);
  REQUIRE(run.plan.todo.size() == 1);
  CHECK(run.resume.empty());
  const experiments::LayerJob job = run.plan.todo.front();
  const experiments::LayerRecord plain = experiments::run_layer(
      [&] {
        dem::Scene s = run.specs[0].scene;
        s.seed = job.seed;
        return s;
      }(),
      run.specs[0].protocol);
  const fs::path resume = io::checkpoint_path(out, run.groups[0], job.seed);
  const fs::path layer = io::layer_path(out, run.groups[0], job.seed);

  for (int kill_after : {1, 2, 4}) {  // after the pre-shear, at origin 0, at origin 1
    CAPTURE(kill_after);
    const io::CampaignRun first = io::plan_campaign(file, out, {}, std::nullopt);
    int written = 0;
    const experiments::LayerRunOutcome killed = run_with_checkpoints(first, kill_after, written);
    REQUIRE(killed.failures.size() == 1);
    CHECK_FALSE(fs::exists(layer));
    REQUIRE(fs::exists(resume));

    const io::CampaignRun again = io::plan_campaign(file, out, {}, std::nullopt);
    REQUIRE(again.resume.size() == 1);
    const experiments::LayerCheckpoint* from = io::resume_point(again, again.plan.todo.front());
    REQUIRE(from != nullptr);
    CHECK(from->seconds >= 0.0);
    CHECK(run_with_checkpoints(again, -1, written).finished == 1);
    CHECK(written == 6 - kill_after);  // of the layer's 6 (run_layer's test), those after the resumed one
    CHECK_FALSE(fs::exists(resume));   // removed with the layer's file written
    const experiments::LayerRecord resumed = io::layer_from_json(io::read_json_file(layer));
    CHECK(io::layer_json(run.groups[0], resumed, 0.0) == io::layer_json(run.groups[0], plain, 0.0));
    fs::remove(layer);
  }

  SECTION("a damaged checkpoint, or one of another protocol, is refused naming the file") {
    int written = 0;
    CHECK(run_with_checkpoints(io::plan_campaign(file, out, {}, std::nullopt), 2, written).failures.size() == 1);
    std::string bytes;
    {
      std::ifstream is(resume, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
    }
    auto refused = [&](const std::string& content, const std::string& why) {
      std::ofstream(resume, std::ios::binary) << content;
      CHECK_THROWS_WITH(io::plan_campaign(file, out, {}, std::nullopt),
                        Catch::Contains("layer checkpoint '" + resume.string() + "'") && Catch::Contains(why) &&
                            Catch::Contains("delete it to run that layer from its start"));
    };
    refused(bytes.substr(0, bytes.size() - 10), "bytes, its header says");
    std::string flipped = bytes;
    flipped[flipped.size() - 100] = static_cast<char>(flipped[flipped.size() - 100] ^ 0x10);
    refused(flipped, "CRC-32");
    refused("{\"format\": \"gouge", "is damaged");
    refused("", "it is empty");
    std::ofstream(resume, std::ios::binary) << bytes;
    const std::string other = tiny_campaign(dir, "[1e-2, 3e-3]").string();
    CHECK_THROWS_WITH(io::plan_campaign(other, out, {}, std::nullopt),
                      Catch::Contains("was made with another scene or protocol than group g"));
    tiny_campaign(dir, "[3e-3, 1e-2]");
    // A checkpoint beside a finished layer (killed between the two) is removed by the next plan.
    io::write_layer(io::plan_campaign(file, out, {}, std::nullopt), job, plain, 0.0);
    std::ofstream(resume, std::ios::binary) << bytes;
    CHECK(io::plan_campaign(file, out, {}, std::nullopt).plan.done == 1);
    CHECK_FALSE(fs::exists(resume));
  }
  fs::remove_all(dir);
}
