// SPDX-License-Identifier: MIT
// Sweep grids: cases, overrides, order, shards, refusals, and the pool that runs cases (with a stand-in runner).
#include <catch2/catch.hpp>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "gouge/dem/errors.hpp"
#include "gouge/experiments/sweep.hpp"

using namespace gouge;
using namespace gouge::experiments;

namespace {
SweepGrid two_by_three() {
  SweepGrid g;
  g.fixed = {{"step.realizations", "2"}};
  g.axes = {{"loading.P", {"1e-2", "2e-2"}}, {"step.V2", {"1e-3", "3e-3", "1e-2"}}};
  return g;
}
dem::InvalidParameter refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const dem::InvalidParameter& e) {
    return e;
  }
  return dem::InvalidParameter("accepted");
}
}  // namespace

TEST_CASE("expand: the Cartesian product, the last axis fastest, ids from the values", "[sweep]") {
  const SweepGrid g = two_by_three();
  const std::vector<SweepCase> cases = expand(g);
  REQUIRE(cases.size() == 6);
  std::set<std::vector<std::pair<std::string, std::string>>> seen;
  for (std::size_t n = 0; n < cases.size(); ++n) {
    CHECK(cases[n].index == n);
    REQUIRE(cases[n].values.size() == 2);
    CHECK(cases[n].values[0] == std::pair<std::string, std::string>{"loading.P", g.axes[0].values[n / 3]});
    CHECK(cases[n].values[1] == std::pair<std::string, std::string>{"step.V2", g.axes[1].values[n % 3]});
    seen.insert(cases[n].values);
  }
  CHECK(seen.size() == 6);
  CHECK(cases[4].id == "c0004_P=2e-2_V2=3e-3");
  CHECK(case_overrides(g, cases[4]) == std::vector<std::string>{"step.realizations=2", "loading.P=2e-2", "step.V2=3e-3"});
}

TEST_CASE("an id keeps only characters safe in a folder name", "[sweep]") {
  SweepGrid g;
  g.axes = {{"output.name", {"\"a b/c\""}}};
  CHECK(expand(g).front().id == "c0000_name=_a_b_c_");
}

TEST_CASE("order_axes: the named axes first, the rest as given; a name not in the grid is refused", "[sweep]") {
  const SweepGrid g = two_by_three();
  const auto axes = order_axes(g.axes, {"step.V2"});
  REQUIRE(axes.size() == 2);
  CHECK(axes[0].key == "step.V2");
  CHECK(axes[1].key == "loading.P");
  const auto e = refusal([&] { (void)order_axes(g.axes, {"loading.Q"}); });
  CHECK(e.field() == "order");
  CHECK(e.value() == "loading.Q");
  CHECK(refusal([&] { (void)order_axes(g.axes, {"step.V2", "step.V2"}); }).field() == "order");
}

TEST_CASE("validate(SweepGrid): a key both fixed and varied, an empty axis, a repeated axis, no axis", "[sweep]") {
  SweepGrid g = two_by_three();
  CHECK_NOTHROW(validate(g));
  g.fixed.emplace_back("step.V2", "5e-3");
  const auto both = refusal([&] { validate(g); });
  CHECK(both.field() == "grid.step.V2");
  CHECK(both.value() == "[1e-3, 3e-3, 1e-2]");
  CHECK_THAT(both.allowed(), Catch::Contains("not in both"));
  CHECK_THROWS_AS(expand(g), dem::InvalidParameter);  // expand validates first
  g = two_by_three();
  g.axes[1].values.clear();
  CHECK(refusal([&] { validate(g); }).field() == "grid.step.V2");
  g = two_by_three();
  g.axes.push_back(g.axes[0]);
  CHECK(refusal([&] { validate(g); }).field() == "grid.loading.P");
  g.axes.clear();
  CHECK(refusal([&] { validate(g); }).field() == "grid");
}

TEST_CASE("shard: the shards partition the cases", "[sweep]") {
  const auto cases = expand(two_by_three());
  std::set<std::size_t> all;
  for (int i = 0; i < 4; ++i)
    for (const auto& c : shard(cases, i, 4)) {
      CHECK(c.index % 4 == static_cast<std::size_t>(i));
      CHECK(all.insert(c.index).second);
    }
  CHECK(all.size() == cases.size());
  CHECK(refusal([&] { (void)shard(cases, 4, 4); }).field() == "shard");
}

TEST_CASE("run_cases: finished cases are skipped, the rest run up to jobs at once, failures listed", "[sweep]") {
  const auto cases = expand(two_by_three());
  std::mutex m;
  std::set<std::size_t> ran;
  std::atomic<int> now{0}, most{0};
  std::vector<SweepProgress> reports;
  SweepRunner r;
  r.finished = [](const SweepCase& c) { return c.index == 0 || c.index == 5; };
  r.run = [&](const SweepCase& c) {
    const int n = ++now;
    for (int seen = most.load(); n > seen && !most.compare_exchange_weak(seen, n);) {
    }
    std::this_thread::yield();
    --now;
    std::lock_guard<std::mutex> g(m);
    ran.insert(c.index);
    return c.index == 3 ? 3 : 0;
  };
  r.progress = [&](const SweepProgress& p) { reports.push_back(p); };
  const SweepOutcome out = run_cases(cases, 2, r);
  CHECK(out.skipped == 2);
  CHECK(out.finished == 4);
  CHECK(ran == std::set<std::size_t>{1, 2, 3, 4});
  CHECK(most.load() <= 2);
  REQUIRE(out.failed.size() == 1);
  CHECK(out.failed[0].first.index == 3);
  CHECK(out.failed[0].second == 3);
  CHECK_FALSE(out.stopped);
  REQUIRE(reports.size() == 5);  // at the start and after each case
  CHECK(reports.front().done == 2);
  CHECK(reports.front().total == 6);
  CHECK(reports.back().done == 6);
  CHECK(reports.back().failed == 1);
}

TEST_CASE("run_cases: a fatal status stops the sweep once; a runner's exception is rethrown", "[sweep]") {
  const auto cases = expand(two_by_three());
  int stops = 0;
  std::vector<std::size_t> ran;
  SweepRunner r;
  r.run = [&](const SweepCase& c) {
    ran.push_back(c.index);
    return c.index == 1 ? 2 : 0;
  };
  r.fatal = [](int status) { return status == 2; };
  r.stop = [&] { ++stops; };
  const SweepOutcome out = run_cases(cases, 1, r);
  CHECK(out.stopped);
  CHECK(out.fatal_case.index == 1);
  CHECK(out.fatal_status == 2);
  CHECK(stops == 1);
  CHECK(ran == std::vector<std::size_t>{0, 1});  // one job: nothing starts after the fatal case
  r.run = [](const SweepCase&) -> int { throw std::runtime_error("cannot start"); };
  CHECK_THROWS_WITH(run_cases(cases, 2, r), "cannot start");
}
