// CSV round trips against the written values (to %.9g) and parse errors naming file and line.
#include <gtest/gtest.h>

#include "demcal/io/csv.hpp"
#include "temp_dir.hpp"

namespace demcal::io {
namespace {

TEST(Csv, RoundTrip) {
  testing::TempDir tmp;
  const std::string file = tmp.file("curve.csv");
  const std::vector<std::string> header = {"eps_1", "q [Pa]", "a,b"};
  const std::vector<std::vector<double>> cols = {
      {0.0, 0.001, 0.0025}, {0.0, 1.23456789e6, -3.5e5}, {1.0 / 3.0, 2.0, 1e-300}};
  EXPECT_EQ(to_csv({"x", "y"}, {{1.0, 2.5}, {1e-9, -4.0}}), "x,y\n1,1e-09\n2.5,-4\n");
  write_csv(file, header, cols);
  Table t = read_csv(file);
  EXPECT_EQ(t.names, header);
  ASSERT_EQ(t.columns.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    ASSERT_EQ(t.columns[c].size(), 3u);
    for (std::size_t r = 0; r < 3; ++r) {
      EXPECT_NEAR(t.columns[c][r], cols[c][r], 1e-8 * std::abs(cols[c][r])) << c << "," << r;
    }
  }
  EXPECT_EQ(t.rows(), 3u);
}

TEST(Csv, CommentsBlankLinesAndCrLf) {
  Table t = parse_csv("# measured, Lee 1992\r\n\r\neps, q\r\n0, 1\r\n 0.5 , 2e3\r\n", "m.csv");
  EXPECT_EQ(t.names, (std::vector<std::string>{"eps", "q"}));
  EXPECT_EQ(t.column("q"), (std::vector<double>{1.0, 2000.0}));
  EXPECT_THROW(t.column("p"), std::out_of_range);
}

TEST(Csv, ErrorsNameFileAndLine) {
  try {
    parse_csv("a,b\n1,2\n3\n", "m.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "m.csv:3: expected 2 fields, got 1");
  }
  try {
    parse_csv("a,b\n1,x\n", "m.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "m.csv:2: field 2 (\"b\") is not a number: \"x\"");
  }
  EXPECT_THROW(parse_csv("", "e.csv"), std::runtime_error);
  EXPECT_THROW(parse_csv("a,a\n", "d.csv"), std::runtime_error);
  EXPECT_THROW(read_csv("/nonexistent.csv"), std::runtime_error);
  EXPECT_THROW(to_csv({"a"}, {{1.0}, {2.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::io
