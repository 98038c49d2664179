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
