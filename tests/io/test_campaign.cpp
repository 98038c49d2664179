// SPDX-License-Identifier: MIT
// gouge::io's campaign files: the campaign TOML into the runner's group specs, a layer record written and read
// back, and the layers of a campaign directory gathered per group.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "gouge/io/campaign.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"

using namespace gouge;
namespace fs = std::filesystem;

namespace {

fs::path campaign_dir(const std::string& name, const std::string& protocol) {
  const auto dir = fs::temp_directory_path() / ("gouge_test_io_campaign_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "layer.toml") << "[geometry]\nL = 5\nH = 4\n[loading]\nP = 1e-2\n";
  std::ofstream(dir / "c.toml") << "scene = \"layer.toml\"\nset = [\"loading.P=2e-2\"]\n[protocol]\n"
                                << protocol << "[[group]]\nname = \"g\"\nV2 = [1e-2, 3e-2]\nlayers = 2\nfirst_seed = 7\n";
  return dir;
}

experiments::Trace trace(double x0) {
  experiments::Trace t;
  t.x = {x0, x0 + 1};
  t.t = t.mu_top = t.mu_bottom = t.mu = t.H = t.v = {0.0, 1.0};
  return t;
}

}  // namespace

TEST_CASE("campaign: groups with the base scene, the overrides and the protocol", "[io]") {
  const auto dir = campaign_dir("read", "V1 = 1e-3\nrecord_slip = 0.5\n");
  const auto groups = io::read_campaign(dir / "c.toml");
  REQUIRE(groups.size() == 1);
  CHECK(groups[0].name == "g");
  CHECK(groups[0].spec.layers == 2);
  CHECK(groups[0].spec.first_seed == 7);
  CHECK(groups[0].spec.scene.P == 2e-2);
  CHECK(groups[0].spec.protocol.V1 == 1e-3);
  CHECK(groups[0].spec.protocol.V2 == std::vector<double>{1e-2, 3e-2});
  CHECK(groups[0].protocol_record == io::protocol_json(groups[0].spec.protocol));
  CHECK(io::campaign_help().find("[[group]]") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("campaign: a group's set replaces the campaign's set of the same key and keeps the others", "[io]") {
  const auto dir = campaign_dir("groupset", "V1 = 1e-3\n");
  std::ofstream(dir / "c.toml", std::ios::app)
      << "[[group]]\nname = \"h\"\nV2 = [1e-2]\nset = [\"loading.P=3e-2\", \"geometry.L=6\"]\n";
  const auto groups = io::read_campaign(dir / "c.toml");
  REQUIRE(groups.size() == 2);
  CHECK(groups[0].spec.scene.P == 2e-2);
  CHECK(groups[1].spec.scene.P == 3e-2);
  CHECK(groups[1].spec.scene.L == 6.0);
  CHECK(groups[0].spec.scene.L == 5.0);
  fs::remove_all(dir);
}

TEST_CASE("campaign: an unknown protocol key is refused naming it", "[io]") {
  const auto dir = campaign_dir("bad", "settle_slipp = 1\n");
  try {
    (void)io::read_campaign(dir / "c.toml");
    FAIL("no InputError");
  } catch (const io::InputError& e) {
    CHECK(std::string(e.what()).find("settle_slipp") != std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("campaign: a protocol value out of range names the group, with the key, value and range as data", "[io]") {
  const auto dir = campaign_dir("range", "V1 = 1e-2\n");  // the group's V2 holds 1e-2 = V1
  try {
    (void)io::read_campaign(dir / "c.toml");
    FAIL("no InputError");
  } catch (const io::InputError& e) {
    CHECK(e.key() == "V2");
    CHECK(e.value() == "0.01");
    CHECK(e.allowed().find("!= V1") != std::string::npos);
    CHECK(std::string(e.what()) == "group g: layer protocol 'V2' = 0.01 is out of range: allowed " + e.allowed());
  }
  fs::remove_all(dir);
}

TEST_CASE("campaign: a layer record round trip, and the finished layers of a directory", "[io]") {
  const auto dir = campaign_dir("layers", "V1 = 1e-3\n");
  const auto groups = io::read_campaign(dir / "c.toml");
  experiments::LayerRecord r;
  r.seed = 7;
  r.grains = 40;
  r.H_prepared = 4.2;
  r.gate.passed = true;
  r.v1 = trace(0.0);
  experiments::OriginRecord o;
  o.mu_before = 0.3;
  o.branches.push_back({1e-2, 0.5, trace(2.0)});
  r.origins.push_back(o);
  const nlohmann::json j = io::layer_json(groups[0], r, 3.5);
  const experiments::LayerRecord back = io::layer_from_json(j);
  CHECK(back.seed == 7);
  CHECK(back.grains == 40);
  CHECK(back.gate.passed);
  REQUIRE(back.origins.size() == 1);
  CHECK(back.origins[0].branches[0].after.x == r.origins[0].branches[0].after.x);

  const fs::path out = dir / "out";
  CHECK_FALSE(io::layer_done(io::layer_path(out, groups[0], 7), groups[0]));
  nlohmann::json campaign{{"groups", nlohmann::json::array()}};
  campaign["groups"].push_back({{"name", "g"},
                                {"scene", groups[0].scene_record},
                                {"protocol", groups[0].protocol_record},
                                {"layers", 2},
                                {"first_seed", 7}});
  io::atomic_write(out / "campaign.json", campaign.dump());
  io::atomic_write(io::layer_path(out, groups[0], 7), j.dump());
  CHECK(io::layer_done(io::layer_path(out, groups[0], 7), groups[0]));
  CHECK(io::is_campaign_dir(out.string()));
  nlohmann::json provenance;
  const auto layers = io::read_campaign_layers(out, provenance);
  REQUIRE(layers.size() == 1);
  CHECK(layers[0].layers.size() == 1);  // layer 8 not run yet
  CHECK(provenance["g"].size() == 1);
  // A layer made with another protocol is refused.
  auto other = groups[0];
  other.protocol_record["V1"] = 2e-3;
  CHECK_THROWS_AS(io::layer_done(io::layer_path(out, groups[0], 7), other), io::InputError);
  fs::remove_all(dir);
}
