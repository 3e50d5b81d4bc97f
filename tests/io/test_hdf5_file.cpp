// H5Writer/H5Reader round trips against the values written (bitwise for doubles), the atomic
// commit protocol (nothing under the final name before commit, no temp file left without it),
// and error messages that name the file and the object.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "demcal/io/hdf5_file.hpp"
#include "temp_dir.hpp"

namespace demcal::io {
namespace {

namespace fs = std::filesystem;

TEST(Hdf5File, RoundTripsEverything) {
  testing::TempDir tmp;
  const std::string file = tmp.file("run.h5");
  const std::vector<double> q = {0.0, 1.5e6, -2.25, std::numeric_limits<double>::denorm_min(),
                                 1.0 / 3.0};
  const std::vector<long long> steps = {0, 1, -7, 1LL << 50};
  std::string long_text;
  for (int i = 0; i < 20000; ++i) long_text += "line " + std::to_string(i) + ": x: 1 MPa\n";
  {
    H5Writer w(file);
    w.write_series("curves/p100", "q", q);
    w.write_series("curves/p100", "empty", {});
    w.write_int_series("curves/p100", "step", steps);
    w.write_table("", "summary", {"sigma_3", "q_f", "phi"},
                  {{1e5, 2e5}, {3.1e5, 6.0e5}, {0.61, 0.6}});
    w.write_attr("", "title", "twin test");
    w.write_attr("curves/p100", "sigma_3", 1e5);
    w.write_attr("curves/p100", "seed", 42LL);
    w.write_attr("curves/p100", "n_balls", 5000);  // int goes through the integral template
    w.write_attr("curves/p100/q", "unit", "Pa");   // attribute on a dataset
    w.write_attr("curves/p100", "empty_text", "");
    w.write_attr("curves/p100", "sigma_3", 2e5);  // replaced
    w.write_string("input", "scene_yaml", long_text);
    w.write_string("input", "empty", "");
    w.create_group("a/b/c");
    w.commit();
  }
  H5Reader r(file);
  const auto q_back = r.read_series("curves/p100", "q");
  ASSERT_EQ(q_back.size(), q.size());
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(q_back[i], q[i]);  // bitwise
  EXPECT_TRUE(r.read_series("/curves/p100/", "empty").empty());
  EXPECT_EQ(r.read_int_series("curves/p100", "step"), steps);
  Table t = r.read_table("", "summary");
  EXPECT_EQ(t.names, (std::vector<std::string>{"sigma_3", "q_f", "phi"}));
  EXPECT_EQ(t.column("q_f"), (std::vector<double>{3.1e5, 6.0e5}));
  EXPECT_EQ(r.read_attr_string("", "title"), "twin test");
  EXPECT_EQ(r.read_attr_double("curves/p100", "sigma_3"), 2e5);
  EXPECT_EQ(r.read_attr_int("curves/p100", "seed"), 42);
  EXPECT_EQ(r.read_attr_int("curves/p100", "n_balls"), 5000);
  EXPECT_EQ(r.read_attr_string("curves/p100/q", "unit"), "Pa");
  EXPECT_EQ(r.read_attr_string("curves/p100", "empty_text"), "");
  EXPECT_EQ(r.read_string("input", "scene_yaml"), long_text);
  EXPECT_EQ(r.read_string("input", "empty"), "");
  EXPECT_TRUE(r.exists("a/b/c"));
  EXPECT_TRUE(r.exists("curves/p100/q"));
  EXPECT_FALSE(r.exists("curves/p200/q"));
  EXPECT_TRUE(r.has_attr("curves/p100", "seed"));
  EXPECT_FALSE(r.has_attr("curves/p100", "nope"));
  EXPECT_EQ(r.list("curves/p100"), (std::vector<std::string>{"q", "empty", "step"}));
  EXPECT_EQ(r.list(""), (std::vector<std::string>{"curves", "summary", "input", "a"}));
}

TEST(Hdf5File, RoundTripsMatricesAndFloatSeries) {
  testing::TempDir tmp;
  const std::string file = tmp.file("m.h5");
  const std::vector<double> d = {1.0, 2.0, 3.0, 4.0, 5.0, 1.0 / 3.0};  // 2 x 3
  const std::vector<float> f = {0.5f, -1.25f, 3.0e-3f, 7.0f, 1.0f / 3.0f, 1e30f,
                                0.0f, -0.0f,  2.0f,    4.0f, 8.0f,        16.0f};  // 4 x 3
  const std::vector<float> fs1 = {1.0f / 7.0f, 2.5f, -3.0f};
  {
    H5Writer w(file);
    w.write_matrix("m", "d", 2, 3, d);
    w.write_matrix("m", "f", 4, 3, f);
    w.write_matrix("m", "empty", 0, 3, std::vector<float>{});
    w.write_float_series("m", "s", fs1);
    EXPECT_THROW(w.write_matrix("m", "bad", 2, 2, d), std::runtime_error);  // 6 values != 4
    EXPECT_THROW(w.write_matrix("m", "d", 2, 3, d), std::runtime_error);    // exists
    w.commit();
  }
  H5Reader r(file);
  const Matrix md = r.read_matrix("m", "d");
  EXPECT_EQ(md.rows, 2u);
  EXPECT_EQ(md.cols, 3u);
  EXPECT_EQ(md.data, d);  // bitwise
  EXPECT_EQ(md(1, 2), 1.0 / 3.0);
  const Matrix mf = r.read_matrix("m", "f");
  ASSERT_EQ(mf.rows, 4u);
  ASSERT_EQ(mf.cols, 3u);
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_EQ(mf.data[i], static_cast<double>(f[i]));
  EXPECT_EQ(mf(0, 1), -1.25);
  const Matrix me = r.read_matrix("m", "empty");
  EXPECT_EQ(me.rows, 0u);
  EXPECT_EQ(me.cols, 3u);
  EXPECT_TRUE(me.data.empty());
  const auto s = r.read_series("m", "s");
  ASSERT_EQ(s.size(), fs1.size());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i], static_cast<double>(fs1[i]));
  EXPECT_THROW(r.read_series("m", "d"), std::runtime_error);  // 2-D, not a series
  EXPECT_THROW(r.read_matrix("m", "s"), std::runtime_error);  // 1-D, not a matrix
}

TEST(Hdf5File, NothingUnderFinalNameBeforeCommit) {
  testing::TempDir tmp;
  const std::string file = tmp.file("log.h5");
  H5Writer w(file);
  w.write_series("", "x", {1.0, 2.0});
  EXPECT_FALSE(fs::exists(file));
  EXPECT_TRUE(fs::exists(w.temp_path()));
  EXPECT_EQ(w.temp_path().rfind(file + ".tmp.", 0), 0u);
  w.commit();
  EXPECT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(w.temp_path()));
  EXPECT_THROW(w.write_series("", "y", {1.0}), std::runtime_error);
}

TEST(Hdf5File, UncommittedWriterLeavesNothing) {
  testing::TempDir tmp;
  const std::string file = tmp.file("abandoned.h5");
  std::string temp;
  {
    H5Writer w(file);
    temp = w.temp_path();
    w.write_series("g", "x", {1.0});
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(Hdf5File, CommitReplacesPreviousFile) {
  testing::TempDir tmp;
  const std::string file = tmp.file("batch.h5");
  for (long long batch : {1LL, 2LL}) {
    H5Writer w(file);
    w.write_attr("", "batch", batch);
    w.commit();
  }
  EXPECT_EQ(H5Reader(file).read_attr_int("", "batch"), 2);
}

TEST(Hdf5File, ErrorsNameFileAndObject) {
  testing::TempDir tmp;
  const std::string file = tmp.file("e.h5");
  {
    H5Writer w(file);
    w.write_series("g", "x", {1.0});
    EXPECT_THROW(w.write_series("g", "x", {2.0}), std::runtime_error);    // exists
    EXPECT_THROW(w.write_series("g", "a/b", {2.0}), std::runtime_error);  // bad name
    EXPECT_THROW(w.write_table("g", "t", {"a", "b"}, {{1.0}, {1.0, 2.0}}), std::invalid_argument);
    EXPECT_THROW(w.write_attr("g", "big", std::string(70000, 'x')), std::runtime_error);
    w.commit();
  }
  H5Reader r(file);
  try {
    r.read_series("g", "missing");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "HDF5 file \"" + file + "\": no dataset \"/g/missing\"");
  }
  try {
    r.read_attr_double("g", "nope");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "HDF5 file \"" + file + "\": \"/g\" has no attribute \"nope\"");
  }
  EXPECT_THROW(r.read_table("", "g"), std::runtime_error);    // a group without "columns"
  EXPECT_THROW(r.read_string("g", "x"), std::runtime_error);  // not a string
  EXPECT_THROW(H5Reader(tmp.file("none.h5")), std::runtime_error);
  EXPECT_THROW(H5Writer(tmp.file("no/such/dir/x.h5")), std::runtime_error);
}

}  // namespace
}  // namespace demcal::io
