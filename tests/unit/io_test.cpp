// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "error_of.h"
#include "scratch_dir.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "autonav/app/tool.h"
#include "autonav/core/error.h"
#include "autonav/io/bench_results.h"
#include "autonav/io/files.h"
#include "autonav/io/formula_header.h"
#include "autonav/io/map_io.h"
#include "autonav/io/movingai.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/io/pairs_file.h"
#include "autonav/io/param_file.h"
#include "autonav/io/pgm.h"
#include "autonav/io/rational.h"
#include "autonav/io/scan_log.h"
#include "autonav/io/smt_response.h"

namespace autonav::io {
namespace {

using autonav::testing::ErrorOf;

TEST(PgmTest, BinaryRoundTrip) {
  PgmImage img{3, 2, 255, {0, 10, 20, 30, 254, 255}};
  std::stringstream s;
  WritePgm(s, img);
  PgmImage back = ReadPgm(s, "x.pgm");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.pixels, img.pixels);
}

TEST(PgmTest, AsciiWithCommentsAndMaxval) {
  std::istringstream s("P2\n# a comment\n2 1\n# another\n15\n0 15\n");
  PgmImage img = ReadPgm(s, "a.pgm");
  EXPECT_EQ(img.pixels, (std::vector<uint8_t>{0, 255}));
}

TEST(PgmTest, TruncatedAndMalformedNameTheFile) {
  std::istringstream truncated(std::string("P5\n4 4\n255\n") + std::string(5, '\0'));
  EXPECT_EQ(ErrorOf([&] { ReadPgm(truncated, "t.pgm"); }),
            "t.pgm:3: truncated pixel data: expected 16 bytes, got 5");
  std::istringstream bad("P6\n1 1\n255\n");
  EXPECT_EQ(ErrorOf([&] { ReadPgm(bad, "b.pgm"); }),
            "b.pgm:1: not a PGM file (expected magic P5 or P2)");
  std::istringstream huge("P5\n100000 100000\n255\n");
  EXPECT_NE(ErrorOf([&] { ReadPgm(huge, "h.pgm", 1000000); }).find("exceeds the limit"),
            std::string::npos);
}

TEST(MapYamlTest, ParsesFieldsAndReportsLines) {
  std::istringstream s("image: m.pgm\nresolution: 0.05\norigin: [-1, 2.5, 0]\nnegate: 1\n");
  MapYaml m = ParseMapYaml(s, "m.yaml");
  EXPECT_EQ(m.image, "m.pgm");
  EXPECT_DOUBLE_EQ(m.resolution, 0.05);
  EXPECT_DOUBLE_EQ(m.origin_x, -1);
  EXPECT_DOUBLE_EQ(m.origin_y, 2.5);
  EXPECT_TRUE(m.negate);
  std::istringstream missing("image: m.pgm\norigin: [0, 0, 0]\n");
  EXPECT_EQ(ErrorOf([&] { ParseMapYaml(missing, "m.yaml"); }), "m.yaml: missing 'resolution'");
  std::istringstream bad("image: m.pgm\nresolution: fast\norigin: [0, 0, 0]\n");
  EXPECT_EQ(ErrorOf([&] { ParseMapYaml(bad, "m.yaml"); }),
            "m.yaml:2: 'resolution' must be a number");
}

TEST(MapYamlTest, ImageRowZeroIsTheTopAndThresholdsClassify) {
  MapYaml y;
  y.resolution = 0.5;
  y.origin_x = 1;
  y.origin_y = 2;
  PgmImage img{2, 2, 255, {0, 254, 205, 255}};  // top row: occupied, free; bottom: unknown, free
  grid::Map map = MapFromImage(y, img);
  EXPECT_EQ(map.at(0, 1), grid::Cell::kOccupied);
  EXPECT_EQ(map.at(1, 1), grid::Cell::kFree);
  EXPECT_EQ(map.at(0, 0), grid::Cell::kUnknown);
  EXPECT_EQ(map.CellCenter(0, 1).x, 1.25);
  EXPECT_EQ(map.CellCenter(0, 1).y, 2.75);
  y.negate = true;  // now 0 is free and 255 occupied
  grid::Map neg = MapFromImage(y, img);
  EXPECT_EQ(neg.at(0, 1), grid::Cell::kFree);
  EXPECT_EQ(neg.at(1, 0), grid::Cell::kOccupied);
  EXPECT_EQ(MapToImage(map).pixels, (std::vector<uint8_t>{0, 254, 205, 254}));
}

TEST(MovingAiTest, ReadsTerrainBottomUp) {
  std::istringstream s("type octile\nheight 2\nwidth 3\nmap\n.@T\nGSW\n");
  grid::Map map = ReadMovingAiMap(s, "m.map");
  EXPECT_EQ(map.width(), 3);
  EXPECT_EQ(map.at(1, 1), grid::Cell::kOccupied);  // '@' on the top row
  EXPECT_EQ(map.at(0, 0), grid::Cell::kFree);      // 'G' on the bottom row
  EXPECT_EQ(map.at(2, 0), grid::Cell::kOccupied);  // water blocks a ground robot
  std::istringstream bad("type octile\nheight 2\nwidth 3\nmap\n.@T\nG?W\n");
  EXPECT_EQ(ErrorOf([&] { ReadMovingAiMap(bad, "m.map"); }),
            "m.map:6: unknown terrain character '?'");
}

TEST(ObstaclesCsvTest, RoundTripWithBounds) {
  core::Obstacles o;
  o.comments = {"method=cover", "bounds=0,0,10,5"};
  o.rects = {{1, 2, 3, 4.5}, {0, 0, 0.25, 0.125}};
  std::stringstream s;
  WriteObstacles(s, o);
  EXPECT_EQ(s.str(),
            "# method=cover\n# bounds=0,0,10,5\nid,xmin,ymin,xmax,ymax\n"
            "0,1,2,3,4.5\n1,0,0,0.25,0.125\n");
  core::Obstacles back = ReadObstacles(s, "o.csv");
  EXPECT_EQ(back.rects, o.rects);
  ASSERT_TRUE(back.bounds.has_value());
  EXPECT_EQ(*back.bounds, (core::Rect{0, 0, 10, 5}));
}

TEST(ObstaclesCsvTest, ErrorsNameLineAndColumn) {
  std::istringstream missing("id,xmin,ymin,xmax\n0,1,2,3\n");
  EXPECT_EQ(ErrorOf([&] { ReadObstacles(missing, "o.csv"); }),
            "o.csv:1: missing column 'ymax' in header");
  std::istringstream nan("id,xmin,ymin,xmax,ymax\n0,1,2,3,4\n1,1,abc,3,4\n");
  EXPECT_EQ(ErrorOf([&] { ReadObstacles(nan, "o.csv"); }),
            "o.csv:3: column 'ymin': 'abc' is not a number");
  std::istringstream shortrow("id,xmin,ymin,xmax,ymax\n0,1,2,3\n");
  EXPECT_EQ(ErrorOf([&] { ReadObstacles(shortrow, "o.csv"); }),
            "o.csv:2: expected 5 fields, got 4");
  std::istringstream empty("");
  EXPECT_EQ(ErrorOf([&] { ReadObstacles(empty, "o.csv"); }),
            "o.csv:1: empty file: expected a header row");
}

TEST(PlanCsvTest, RoundTripAndOrder) {
  core::Plan p{{{0, 0}, {1.5, -2}}};
  std::stringstream s;
  WritePlan(s, p);
  EXPECT_EQ(s.str(), "i,x,y\n0,0,0\n1,1.5,-2\n");
  EXPECT_EQ(ReadPlan(s, "p.csv").points, p.points);
  std::istringstream order("i,x,y\n0,0,0\n2,1,1\n");
  EXPECT_EQ(ErrorOf([&] { ReadPlan(order, "p.csv"); }),
            "p.csv:3: way-point index 2 out of order: expected 1");
  std::istringstream none("i,x,y\n");
  EXPECT_EQ(ErrorOf([&] { ReadPlan(none, "p.csv"); }), "p.csv:1: plan has no way-points");
}

}  // namespace
}  // namespace autonav::io

namespace autonav::io {
namespace {

using autonav::testing::ScratchDir;

TEST(OutputFileTest, AppearsOnlyOnCommit) {
  std::string path = ::testing::TempDir() + "/autonav_output_test.txt";
  std::remove(path.c_str());
  {
    OutputFile out(path);
    out.stream() << "partial";
  }  // destroyed uncommitted: nothing may remain
  EXPECT_EQ(ErrorOf([&] { ReadAll(path); }).find("cannot open"), path.size() + 2);
  {
    OutputFile out(path);
    out.stream() << "whole";
    out.Commit();
  }
  EXPECT_EQ(ReadAll(path), "whole");
  std::remove(path.c_str());
}

TEST(OutputFileTest, DevicesAreWrittenInPlace) {
  OutputFile out("/dev/null");
  out.stream() << "discarded";
  out.Commit();
  struct stat st;
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));  // not replaced by a regular file
}

std::vector<std::string> Names(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputBatchTest, EveryOutputAppearsAtTheBatchsCommit) {
  const ScratchDir scratch("batch_commit");
  const std::string& dir = scratch.path();
  OutputBatch batch;
  {
    OutputFile a(dir + "/a.txt"), b(dir + "/b.txt");
    a.stream() << "a";
    b.stream() << "b";
    a.Commit();
    b.Commit();
  }
  EXPECT_EQ(Names(dir).size(), 2u);  // the two temporaries, nothing in place yet
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.txt"));
  batch.Commit();
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(ReadAll(dir + "/b.txt"), "b");
}

TEST(OutputBatchTest, AnUncommittedBatchLeavesNothing) {
  const ScratchDir scratch("batch_discard");
  const std::string& dir = scratch.path();
  {
    OutputBatch batch;
    OutputFile a(dir + "/a.txt");
    a.stream() << "a";
    a.Commit();
    // A later output fails: the run ends with an error and the batch is never committed.
  }
  EXPECT_TRUE(Names(dir).empty());
}

TEST(OutputFileTest, ALongLegalNameStillGetsATemporary) {
  const ScratchDir scratch("long_name");
  const std::string& dir = scratch.path();
  const std::string name(254, 'n');
  OutputFile out(dir + "/" + name);
  out.stream() << "x";
  out.Commit();
  EXPECT_EQ(Names(dir), std::vector<std::string>{name});
}

TEST(CheckDistinctPathsTest, OutputsThatAreOneFileAreRefused) {
  const ScratchDir scratch("distinct");
  const std::string& dir = scratch.path();
  { std::ofstream(dir + "/in.csv") << "x"; }
  std::filesystem::create_directories(dir + "/sub");
  EXPECT_EQ(ErrorOf([&] {
              CheckDistinctPaths({}, {{"-o", dir + "/m.pgm"}, {"--trajectory", dir + "/m.pgm"}});
            }),
            dir + "/m.pgm: given as both -o and --trajectory; each output needs a file of its own");
  EXPECT_NE(ErrorOf([&] {
              CheckDistinctPaths({}, {{"-o", dir + "/x"}, {"--stats", dir + "/sub/../x"}});
            }).find("given as both -o and --stats"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] {
              CheckDistinctPaths({{"the map", dir + "/in.csv"}}, {{"-o", dir + "/in.csv"}});
            }),
            dir + "/in.csv: -o would overwrite the input the map");
  // Different files, stdout, devices and absent options are fine.
  EXPECT_EQ(ErrorOf([&] {
              CheckDistinctPaths({{"the map", dir + "/in.csv"}, {"--poses", ""}},
                                 {{"-o", dir + "/a"},
                                  {"--stats", "-"},
                                  {"--trajectory", "-"},
                                  {"x", "/dev/null"},
                                  {"y", "/dev/null"},
                                  {"z", ""}});
            }),
            "");
}

TEST(ReadAllTest, AFileBeyondTheLimitIsRefused) {
  const ScratchDir scratch("read_limit");
  const std::string& dir = scratch.path();
  { std::ofstream(dir + "/big") << std::string((1 << 20) + 1, 'x'); }
  EXPECT_EQ(ErrorOf([&] { ReadAll(dir + "/big", 1 << 20); }),
            dir + "/big: larger than 1 MiB, the limit for this input");
  EXPECT_EQ(ReadAll(dir + "/big", 2 << 20).size(), (1u << 20) + 1);
}

TEST(StreamReaderTest, ParamsAndScanLogsReadFromStreams) {
  std::istringstream params("beams: 19\nrange-noise: [1, 2]\n");
  std::vector<ParamEntry> entries = ReadParams(params, "p.yaml");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].value, "1,2");
  EXPECT_EQ(entries[1].line, 2);
  std::istringstream bad("beams: [\n");
  EXPECT_EQ(ErrorOf([&] { ReadParams(bad, "p.yaml"); }).rfind("p.yaml:", 0), 0u);
  std::istringstream log(
      "ODOM 1 2 0 0 0 0 5 host 5\nRAWLASER1 0 -1.5 3 1 8 0.01 0 2 1 2 0 6 h 6\n");
  ScanLog scans = ReadScanLog(log, "l.clf");
  ASSERT_EQ(scans.scans.size(), 1u);
  EXPECT_EQ(scans.scans[0].robot_pose.x, 1);  // RAWLASER1 takes the last odometry pose
  EXPECT_EQ(scans.odometry_messages, 1);
}

// The findings of fuzz/ and the resource limits (docs/fuzzing.md).

TEST(FuzzFindingTest, ErrorsPrintOnOneLine) {
  // Messages quote bytes of bad files; the tools print them with control characters escaped.
  EXPECT_EQ(app::OneLine("f.csv:3: '0.05\r\x0f' is not a number"),
            "f.csv:3: '0.05\\r\\x0f' is not a number");
  EXPECT_EQ(app::OneLine("a\nb\tc\x7f"), "a\\nb\\tc\\x7f");
  EXPECT_EQ(app::OneLine(std::string(5000, 'x')).size(), 1003u);
  // Bytes of a binary file that are no UTF-8 are escaped too; UTF-8 text stays as it is.
  EXPECT_EQ(app::OneLine("m.map:1: '\x89PNG' in \xc3\xa9t\xc3\xa9/\xe2\x82\xac.map \xc3"),
            "m.map:1: '\\x89PNG' in \xc3\xa9t\xc3\xa9/\xe2\x82\xac.map \\xc3");
}

TEST(FuzzFindingTest, FormulaHeaderCountsAreCheckedBeforeConversion) {
  // fuzz/regressions/formula_header: obstacles=2147483648 was converted to int unchecked.
  std::istringstream in(
      "; autonav: encoding=lra-faces steps=1 start=1,1 goal=0,0 max_step=2 inflate=0 margin=0 "
      "bounds=0,0,2,2 obstacles=2147483648\n");
  EXPECT_EQ(ErrorOf([&] { ReadFormulaHeader(in, "f.smt2"); }),
            "f.smt2:1: header field 'obstacles' must be a non-negative integer");
}

TEST(ResourceLimitTest, PgmBeyondTheCellLimitIsRefusedFromItsHeader) {
  std::istringstream huge("P5\n100000 100000\n255\n");
  EXPECT_EQ(ErrorOf([&] { ReadPgm(huge, "h.pgm"); }),
            "h.pgm:2: image of 100000x100000 pixels exceeds the limit of 2000000000 cells "
            "(--max-cells)");
  // Sides whose product overflows 64 bits are refused too, not wrapped around.
  std::istringstream overflow("P2\n999999999999 999999999999\n255\n");
  EXPECT_NE(ErrorOf([&] { ReadPgm(overflow, "o.pgm"); }).find("exceeds the limit"),
            std::string::npos);
  std::istringstream small("P5\n20 20\n255\n");
  EXPECT_NE(ErrorOf([&] { ReadPgm(small, "s.pgm", 399); }).find("limit of 399 cells"),
            std::string::npos);
}

TEST(ResourceLimitTest, PgmPixelsAreStoredAsTheyArrive) {
  // 1.6e9 pixels promised, 10 given: the error comes after reading what is there (the reader
  // allocates in steps, not the promised 1.6 GB first).
  std::istringstream truncated("P5\n40000 40000\n255\n" + std::string(10, '\x7f'));
  EXPECT_EQ(ErrorOf([&] { ReadPgm(truncated, "t.pgm"); }),
            "t.pgm:3: truncated pixel data: expected 1600000000 bytes, got 10");
  // An image larger than the first step reads whole.
  const int side = 1025;  // 1025^2 > 2^20 pixels, the first step
  std::string pixels(static_cast<size_t>(side) * side, '\0');
  for (size_t k = 0; k < pixels.size(); ++k) pixels[k] = static_cast<char>(k % 251);
  std::istringstream big("P5\n1025 1025\n255\n" + pixels);
  PgmImage image = ReadPgm(big, "big.pgm");
  ASSERT_EQ(image.pixels.size(), pixels.size());
  EXPECT_TRUE(std::equal(image.pixels.begin(), image.pixels.end(), pixels.begin(),
                         [](uint8_t a, char b) { return a == static_cast<uint8_t>(b); }));
}

TEST(ResourceLimitTest, MovingAiBeyondTheCellLimitIsRefusedFromItsHeader) {
  std::istringstream huge("type octile\nheight 100000\nwidth 100000\nmap\n");
  EXPECT_EQ(ErrorOf([&] { ReadMovingAiMap(huge, "h.map"); }),
            "h.map:4: map of 100000x100000 cells exceeds the limit of 2000000000 cells "
            "(--max-cells)");
  std::istringstream overflow(
      "type octile\nheight 9000000000000000000\nwidth 9000000000000000000\nmap\n");
  EXPECT_NE(ErrorOf([&] { ReadMovingAiMap(overflow, "o.map"); }).find("exceeds the limit"),
            std::string::npos);
  std::istringstream promised("type octile\nheight 40000\nwidth 40000\nmap\n");
  EXPECT_EQ(ErrorOf([&] { ReadMovingAiMap(promised, "p.map"); }),
            "p.map:4: truncated map: expected 40000 rows, got 0");
}

TEST(ResourceLimitTest, MovingAiRowsBeyondTheFirstStepKeepTheirPlace) {
  const int side = 1025;  // allocated after row 1023 (2^20 cells of rows); row 1024 goes in last
  std::string text = "type octile\nheight 1025\nwidth 1025\nmap\n";
  for (int row = 0; row < side; ++row) {
    for (int i = 0; i < side; ++i) text += (row + i) % 3 == 0 ? '@' : '.';
    text += '\n';
  }
  std::istringstream in(text);
  grid::Map map = ReadMovingAiMap(in, "big.map");
  for (int row : {0, 1, 1023, 1024}) {
    for (int i : {0, 1, 2, 1024}) {
      const grid::Cell want = (row + i) % 3 == 0 ? grid::Cell::kOccupied : grid::Cell::kFree;
      EXPECT_EQ(map.at(i, side - 1 - row), want) << "row " << row << " column " << i;
    }
  }
}

TEST(FuzzFindingTest, NumbersWithLeadingZerosAreDecimal) {
  // fuzz/regressions/smt_response: "09" threw std::invalid_argument from GMP, which took the
  // leading 0 for an octal prefix; "0.75" read as octal 075 / 100 = 0.61.
  mpq_class q;
  ASSERT_TRUE(ParseRational("0.75", &q));
  EXPECT_EQ(q, mpq_class(3, 4));
  ASSERT_TRUE(ParseRational("010", &q));
  EXPECT_EQ(q, 10);
  ASSERT_TRUE(ParseRational("-07/08", &q));
  EXPECT_EQ(q, mpq_class(-7, 8));
  SmtResponse r = ParseSmtResponse("sat\n((x_0 0.09) (y_0 (/ 09.0 010.0)))\n", "r.txt");
  EXPECT_EQ(*r.Find("x_0")->number, 0.09);
  EXPECT_EQ(*r.Find("y_0")->number, 0.9);
}

TEST(FuzzFindingTest, ParameterNamesMustBeNames) {
  // fuzz/regressions/param_file: a key that is a list threw yaml-cpp's TypedBadConversion.
  std::istringstream in("beams: 19\n[1, 2]: 3\n");
  EXPECT_EQ(ErrorOf([&] { ReadParams(in, "p.yaml"); }),
            "p.yaml:2: expected a flag name before ':'");
}

TEST(FuzzFindingTest, AlgebraicNumbersBeyondTheLimitsAreRefused) {
  // fuzz/regressions/smt_response: (^ (^ (+ x 1) 1000) 1000) expanded a degree-10^6 polynomial
  // (a timeout), and roots of degree 999, or of degree 32 with 100-digit coefficients, took
  // seconds to isolate. Up to degree 16 and 128-bit numbers they are read.
  auto read = [](const std::string& value) {
    return ParseSmtResponse("sat\n((x " + value + "))\n", "r.txt");
  };
  const std::string beyond = "algebraic number beyond degree 16 or 128-bit ";
  EXPECT_NE(ErrorOf([&] {
              read("(root-obj (^ (^ (+ x 1) 1000) 1000) 1)");
            }).find("r.txt:2: " + beyond + "coefficients (unsupported)"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { read("(root-obj (* (^ x 9) (^ x 8)) 1)"); }).find(beyond),
            std::string::npos);
  const std::string two129 = "680564733841876926926749214863536422912";  // 2^129
  EXPECT_NE(ErrorOf([&] { read("(root-obj (+ (^ x 2) (- " + two129 + ")) 1)"); }).find(beyond),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              read("(_ real_algebraic_number <1*x^17 + (-3), (1, 2)>)");
            }).find(beyond + "numbers (unsupported)"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              read("(_ real_algebraic_number <1*x^2 + (-2), (1, " + two129 + ")>)");
            }).find(beyond),
            std::string::npos);
  EXPECT_NEAR(*read("(root-obj (+ (^ x 16) (- 2)) 1)").Find("x")->number, -std::pow(2, 1 / 16.0),
              1e-15);
}

TEST(ResourceLimitTest, GridsCostOneBytePerCell) {
  static_assert(sizeof(grid::Cell) == 1);
  grid::Map map(300, 200, 0.05, {0, 0});
  EXPECT_EQ(map.cells().size(), 60000u);
  EXPECT_EQ(map.cells().capacity() * sizeof(grid::Cell), 60000u);
}

TEST(BenchResultsTest, RowsRoundTripAndHeadersAreSkipped) {
  ResultRow r;
  r.map = "maps/m.yaml";
  r.query = "7";
  r.planner = "astar";
  r.repeat = 2;
  r.start = {0.5, 1.25};
  r.goal = {3, -4};
  r.status = "ok";
  r.length = 5.5;
  r.optimum = 5.5;
  r.ratio = 1;
  r.seconds = 0.000123;
  r.setup_seconds = 0.5;
  r.expanded = 42;
  r.peak_rss_kb = 4096;
  std::string line = FormatResultRow(r);
  EXPECT_EQ(line, "maps/m.yaml,7,astar,2,0.5,1.25,3,-4,ok,5.5,5.5,1,0.000123,0.5,42,4096");
  ResultRow empty = r;
  empty.status = "no-path";
  empty.length = empty.ratio = empty.seconds = empty.setup_seconds = std::nullopt;
  empty.expanded = empty.peak_rss_kb = std::nullopt;
  std::istringstream in(ResultHeader() + "\n" + line + "\n\n" + ResultHeader() + "\n" +
                        FormatResultRow(empty) + "\n");
  std::vector<ResultRow> rows = ReadResults(in, "r.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(FormatResultRow(rows[0]), line);
  EXPECT_EQ(FormatResultRow(rows[1]), FormatResultRow(empty));
  EXPECT_FALSE(rows[1].length);

  std::istringstream bad_status(line + "\n" +
                                std::string(line).replace(line.find(",ok,"), 4, ",done,"));
  EXPECT_EQ(ErrorOf([&] { ReadResults(bad_status, "r.csv"); }),
            "r.csv:2: status: expected ok, no-path, invalid, timeout or error, got 'done'");
  std::istringstream short_row("m,1,astar\n");
  EXPECT_NE(ErrorOf([&] { ReadResults(short_row, "r.csv"); }).find("r.csv:1: expected 16 fields"),
            std::string::npos);
  std::istringstream bad_number(std::string(line).replace(line.find("5.5"), 3, "x"));
  EXPECT_EQ(ErrorOf([&] { ReadResults(bad_number, "r.csv"); }),
            "r.csv:1: length: expected a number, got 'x'");
  std::istringstream repeat_0(std::string(line).replace(line.find(",2,"), 3, ",0,"));
  EXPECT_EQ(ErrorOf([&] { ReadResults(repeat_0, "r.csv"); }),
            "r.csv:1: repeat: expected a number from 1 to 1000000000, got '0'");
  std::istringstream negative(std::string(line).replace(line.find(",42,"), 4, ",-1,"));
  EXPECT_EQ(ErrorOf([&] { ReadResults(negative, "r.csv"); }),
            "r.csv:1: expanded: expected a number from 0 up, got '-1'");
}

TEST(PairsFileTest, ReadsPairs) {
  std::istringstream in(
      "# name map start goal steps max_step inflate\n"
      "\n"
      "A-E maps/environment-1.yaml 1,1 9,9 8 2 0.2\n");
  std::vector<PairsQuery> q = ReadPairs(in, "p.txt");
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].name, "A-E");
  EXPECT_EQ(q[0].map, "maps/environment-1.yaml");
  EXPECT_EQ(q[0].start, (core::Vec2{1, 1}));
  EXPECT_EQ(q[0].goal, (core::Vec2{9, 9}));
  EXPECT_EQ(q[0].steps, 8);
  EXPECT_EQ(q[0].max_step, 2);
  EXPECT_EQ(q[0].line, 3);
  EXPECT_EQ(q[0].inflate, 0.2);
  std::istringstream bad("A maps/e.yaml 1,1 9 8 2 0.2\n");
  EXPECT_EQ(ErrorOf([&] { ReadPairs(bad, "p.txt"); }), "p.txt:1: goal: expected X,Y, got '9'");
}

}  // namespace
}  // namespace autonav::io
