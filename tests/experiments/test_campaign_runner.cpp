// SPDX-License-Identifier: MIT
// The campaign runner: which layers are still to run and in what order, and the worker pool on tiny layers.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "gouge/experiments/campaign_runner.hpp"
#include "tiny_layer.hpp"

namespace ge = gouge::experiments;

namespace {
std::vector<ge::LayerGroupSpec> groups_of(std::vector<int> layers) {
  std::vector<ge::LayerGroupSpec> g(layers.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    g[i].layers = layers[i];
    g[i].first_seed = 100 * (i + 1);
  }
  return g;
}
std::vector<std::pair<std::size_t, std::uint64_t>> pairs(const std::vector<ge::LayerJob>& jobs) {
  std::vector<std::pair<std::size_t, std::uint64_t>> out;
  for (const auto& j : jobs) out.emplace_back(j.group, j.seed);
  return out;
}
}  // namespace

TEST_CASE("plan_layers: interleaved across groups, finished layers counted, a cap per group", "[campaign]") {
  const auto groups = groups_of({3, 1, 2});
  const auto none = [](std::size_t, std::uint64_t) { return false; };
  const ge::LayerPlan all = ge::plan_layers(groups, {}, std::nullopt, none);
  CHECK(all.done == 0);
  CHECK(pairs(all.todo) ==
        std::vector<std::pair<std::size_t, std::uint64_t>>{{0, 100}, {1, 200}, {2, 300}, {0, 101}, {2, 301}, {0, 102}});
  // Finished layers are done, also those past the cap; the cap leaves the rest for a later run.
  const auto some = [](std::size_t g, std::uint64_t seed) { return (g == 0 && seed == 102) || (g == 2 && seed == 300); };
  const ge::LayerPlan capped = ge::plan_layers(groups, {}, 1, some);
  CHECK(capped.done == 2);
  CHECK(pairs(capped.todo) == std::vector<std::pair<std::size_t, std::uint64_t>>{{0, 100}, {1, 200}});
  // Only the selected groups, and finished is asked only about them.
  std::set<std::size_t> asked;
  const ge::LayerPlan only = ge::plan_layers(groups, {false, true, false}, std::nullopt, [&](std::size_t g, std::uint64_t) {
    asked.insert(g);
    return false;
  });
  CHECK(pairs(only.todo) == std::vector<std::pair<std::size_t, std::uint64_t>>{{1, 200}});
  CHECK(asked == std::set<std::size_t>{1});
}

TEST_CASE("run_layers: every job completed once, the same records on one worker or two", "[campaign][dem]") {
  std::vector<ge::LayerGroupSpec> groups(1);
  groups[0].scene = ge::test::tiny_scene();
  groups[0].protocol = ge::test::tiny_protocol();
  groups[0].layers = 2;
  groups[0].first_seed = 5;
  const ge::LayerPlan plan = ge::plan_layers(groups, {}, std::nullopt, {});
  REQUIRE(plan.todo.size() == 2);
  std::map<int, std::map<std::uint64_t, ge::LayerRecord>> records;  // workers -> seed -> record
  for (int workers : {1, 2}) {
    std::set<std::string> phases;
    ge::LayerRunEvents events;
    events.progress = [&](const ge::LayerJob&, int worker, const ge::LayerProgress& p) {
      CHECK(worker < workers);
      phases.insert(p.phase);
    };
    events.completed = [&](const ge::LayerJob& job, int, const ge::LayerRecord& r, double seconds) {
      CHECK(seconds >= 0.0);
      CHECK(records[workers].emplace(job.seed, r).second);
    };
    const ge::LayerRunOutcome out = ge::run_layers(groups, plan.todo, workers, events);
    CHECK(out.finished == 2);
    CHECK(out.failures.empty());
    CHECK(phases.count("done") == 1);
  }
  REQUIRE(records[1].size() == 2);
  REQUIRE(records[2].size() == 2);
  for (std::uint64_t seed : {5u, 6u}) {
    CHECK(records[1][seed].seed == seed);
    CHECK(records[1][seed].v1.H == records[2][seed].v1.H);  // bit-identical whatever the worker
    CHECK(records[1][seed].origins.front().branches.front().after.mu ==
          records[2][seed].origins.front().branches.front().after.mu);
  }
  CHECK(records[1][5].v1.H != records[1][6].v1.H);  // the seeds differ
}

TEST_CASE("run_layers: a failing layer is reported with its job, and no further layer starts", "[campaign][dem]") {
  std::vector<ge::LayerGroupSpec> groups(1);
  groups[0].scene = ge::test::tiny_scene();
  groups[0].scene.P = 1.0;  // the compression blows up
  groups[0].protocol = ge::test::tiny_protocol();
  groups[0].layers = 3;
  const ge::LayerPlan plan = ge::plan_layers(groups, {}, std::nullopt, {});
  int completed = 0;
  ge::LayerRunEvents events;
  events.completed = [&](const ge::LayerJob&, int, const ge::LayerRecord&, double) { ++completed; };
  const ge::LayerRunOutcome out = ge::run_layers(groups, plan.todo, 1, events);
  CHECK(completed == 0);
  CHECK(out.finished == 0);
  REQUIRE(out.failures.size() == 1);  // one worker: the first failure stops the queue
  CHECK(out.failures[0].first.seed == groups[0].first_seed);
  CHECK_THAT(out.failures[0].second, Catch::Contains("overlap"));
}

TEST_CASE("run_layers: an exception of any type from the events is a reported failure", "[campaign][dem]") {
  std::vector<ge::LayerGroupSpec> groups(1);
  groups[0].scene = ge::test::tiny_scene();
  groups[0].protocol = ge::test::tiny_protocol();
  groups[0].layers = 2;
  const ge::LayerPlan plan = ge::plan_layers(groups, {}, std::nullopt, {});
  ge::LayerRunEvents events;
  events.completed = [&](const ge::LayerJob&, int, const ge::LayerRecord&, double) { throw 42; };
  const ge::LayerRunOutcome out = ge::run_layers(groups, plan.todo, 2, events);
  CHECK(out.finished == 0);
  REQUIRE_FALSE(out.failures.empty());
  CHECK_THAT(out.failures[0].second, Catch::Contains("not a std::exception"));
}
