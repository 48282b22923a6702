// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "autonav/core/error.h"
#include "autonav/io/map_io.h"
#include "autonav/io/movingai.h"
#include "autonav/io/movingai_scen.h"
#include "autonav/plan/scenario_run.h"

namespace autonav {
namespace {

const std::string kData = AUTONAV_TEST_DATA "/movingai/";

std::string ScenError(const std::string& text) {
  std::istringstream in(text);
  try {
    io::ReadMovingAiScen(in, "t.scen");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string MapError(const std::string& text) {
  std::istringstream in(text);
  try {
    io::ReadMovingAiMap(in, "t.map");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MovingAiScenTest, ReadsQueries) {
  std::istringstream in(
      "version 1\n"
      "0\tmaps/dao/den011d.map\t247\t167\t103\t39\t102\t37\t2.41421\r\n"
      "3\tmaps/dao/den011d.map\t247\t167\t1\t2\t3\t4\t12\n");
  io::Scenario s = io::ReadMovingAiScen(in, "t.scen");
  ASSERT_EQ(s.queries.size(), 2u);
  const io::ScenQuery& q = s.queries[0];
  EXPECT_EQ(q.bucket, 0);
  EXPECT_EQ(q.map, "maps/dao/den011d.map");
  EXPECT_EQ(q.map_width, 247);
  EXPECT_EQ(q.map_height, 167);
  EXPECT_EQ(q.start_x, 103);
  EXPECT_EQ(q.start_y, 39);
  EXPECT_EQ(q.goal_x, 102);
  EXPECT_EQ(q.goal_y, 37);
  EXPECT_DOUBLE_EQ(q.optimum, 2.41421);
  EXPECT_EQ(q.line, 2);
  EXPECT_EQ(s.queries[1].line, 3);
  EXPECT_EQ(io::ScenarioMapPath("data/den011d.map.scen", s), "data/den011d.map");
  EXPECT_EQ(io::ScenarioMapPath("den011d.map.scen", s), "den011d.map");
}

TEST(MovingAiScenTest, BadLinesNameTheLine) {
  const std::string ok = "0\tm.map\t4\t4\t0\t0\t1\t1\t1.41421\n";
  EXPECT_EQ(ScenError("version 1\n" + ok + "0\tm.map\t4\t4\t0\t0\t1\n"),
            "t.scen:3: expected 9 fields (bucket, map, width, height, start x, start y, goal x, "
            "goal y, optimal length), got 7");
  EXPECT_EQ(ScenError("0\tm.map\t4\t4\tzero\t0\t1\t1\t1\n"),
            "t.scen:1: start x 'zero' is not an integer");
  EXPECT_EQ(ScenError("0\tm.map\t4\t4\t0\t-1\t1\t1\t1\n"), "t.scen:1: start y -1 is negative");
  EXPECT_EQ(ScenError("0\tm.map\t4\t4\t0\t0\t1\t1\tfar\n"),
            "t.scen:1: optimal length 'far' is not a non-negative number");
  EXPECT_EQ(ScenError(ok + "0\tother.map\t4\t4\t0\t0\t1\t1\t1\n"),
            "t.scen:2: map 'other.map' differs from 'm.map' of line 1");
  EXPECT_EQ(ScenError("version 2\n" + ok),
            "t.scen:1: unsupported scenario version '2' (expected 1)");
  EXPECT_EQ(ScenError("version 1\n"), "t.scen:1: scenario has no queries");
}

TEST(MovingAiMapTest, BadMapsNameTheLine) {
  EXPECT_EQ(MapError("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
            "t.map:6: row has 2 cells, expected 3");
  EXPECT_EQ(MapError("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"),
            "t.map:6: unknown terrain character 'x'");
  EXPECT_EQ(MapError("type octile\nheight 3\nwidth 3\nmap\n...\n...\n"),
            "t.map:6: truncated map: expected 3 rows, got 2");
  EXPECT_EQ(MapError("type octile\nheight 3\nwidth\nmap\n"),
            "t.map:3: expected 'width <positive integer>'");
}

TEST(MovingAiMapTest, FirstRowIsTheTop) {
  grid::Map map = io::ReadMap(kData + "tiny.map");
  EXPECT_EQ(map.width(), 10);
  EXPECT_EQ(map.height(), 8);
  // MovingAI (2, 0) is '@' (top row), (0, 7) is '@' (bottom row), (0, 0) is free.
  EXPECT_EQ(map.at(2, 7), grid::Cell::kOccupied);
  EXPECT_EQ(map.at(0, 0), grid::Cell::kOccupied);
  EXPECT_EQ(map.at(0, 7), grid::Cell::kFree);
}

io::Scenario LoadScen(const std::string& name, grid::Map* map) {
  io::Scenario s = io::ReadMovingAiScenFile(kData + name);
  *map = io::ReadMap(io::ScenarioMapPath(kData + name, s));
  return s;
}

// The hand-made scenario's optima come from a separate brute-force search; the start of query 1
// would be blocked if the rows were not flipped.
TEST(ScenarioRunTest, TinyScenarioIsOptimalForEveryOptimalPlanner) {
  grid::Map map;
  io::Scenario s = LoadScen("tiny.map.scen", &map);
  for (std::string algo : {"astar", "dijkstra", "jps"}) {
    plan::ScenarioOptions o;
    o.algo = algo;
    plan::ScenarioReport r = plan::RunScenario(o, s, map, "tiny.map");
    EXPECT_EQ(r.queries, 9) << algo;
    EXPECT_EQ(r.optimal, 9) << algo;
    EXPECT_NEAR(r.mean_ratio, 1.0, 1e-6) << algo;
  }
  plan::ScenarioOptions o;
  o.algo = "bfs";
  plan::ScenarioReport bfs = plan::RunScenario(o, s, map, "tiny.map");
  EXPECT_EQ(bfs.fewest_steps, 9);
  EXPECT_NE(plan::ScenarioSummary(bfs).find("queries=9 fewest_steps=9 optimal="),
            std::string::npos);
}

TEST(ScenarioRunTest, RealMapCutIsOptimal) {
  grid::Map map;
  io::Scenario s = LoadScen("den011d.map.scen", &map);
  for (std::string algo : {"astar", "jps"}) {
    plan::ScenarioOptions o;
    o.algo = algo;
    plan::ScenarioReport r = plan::RunScenario(o, s, map, "den011d.map");
    EXPECT_EQ(r.queries, 78);
    EXPECT_EQ(r.optimal, 78) << algo;
  }
}

TEST(ScenarioRunTest, QueriesThatDoNotFitTheMapAreInputErrors) {
  grid::Map map = io::ReadMap(kData + "tiny.map");
  auto error = [&](const std::string& line) {
    std::istringstream in(line);
    io::Scenario s = io::ReadMovingAiScen(in, "t.scen");
    try {
      plan::RunScenario(plan::ScenarioOptions{}, s, map, "tiny.map");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("0\ttiny.map\t10\t9\t0\t0\t1\t0\t1\n"),
            "t.scen:1: query is for a 10x9 map but tiny.map is 10x8");
  EXPECT_EQ(error("0\ttiny.map\t10\t8\t0\t0\t10\t0\t1\n"),
            "t.scen:1: goal (10, 0) lies outside tiny.map");
  EXPECT_EQ(error("0\ttiny.map\t10\t8\t2\t0\t1\t0\t1\n"),
            "t.scen:1: start (2, 0) is blocked in tiny.map");
}

}  // namespace
}  // namespace autonav
