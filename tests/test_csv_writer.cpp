// CsvRunWriter: exact round trip, finish/fail/destructor file states, no stale results.
#include <catch2/catch.hpp>

#include "kanegen/output/csv_writer.hpp"

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using kanegen::CsvRunWriter;

namespace {

// A fresh empty directory per test case, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("kanegen_csv_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(path)) names.insert(entry.path().filename().string());
    return names;
  }
};

std::vector<std::string> read_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string field; std::getline(ss, field, ',');) fields.push_back(field);
  return fields;
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

TEST_CASE("csv: header and numbers round-trip bit-exact", "[output]") {
  TempDir dir;
  const std::string final_path = (dir.path / "run.csv").string();
  const std::vector<std::string> columns = {"t", "q1", "y_1"};
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> rows = {
      {0.0, -0.0, 1.0},
      {0.1, 1.0 / 3.0, 2.0 / 3.0},
      {3.141592653589793, -1e-300, 4.9406564584124654e-324},           // denormal minimum
      {1.7976931348623157e308, 2.2250738585072014e-308, 123456789.0},  // largest, smallest normal
      {std::nextafter(1.0, 2.0), std::nextafter(0.1, 0.0), -inf},
  };
  {
    CsvRunWriter writer(final_path, columns);
    CHECK(writer.partial_path() == (dir.path / "run.partial.csv").string());
    for (const auto& r : rows) writer.row(r.data(), r.size());
    CHECK(writer.rows_written() == static_cast<long>(rows.size()));
    writer.finish();
  }
  const auto lines = read_lines(final_path);
  REQUIRE(lines.size() == rows.size() + 1);
  CHECK(lines[0] == "t,q1,y_1");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto fields = split(lines[i + 1]);
    REQUIRE(fields.size() == columns.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      CAPTURE(i, j, fields[j]);
      char* end = nullptr;
      const double parsed = std::strtod(fields[j].c_str(), &end);
      CHECK(*end == '\0');
      CHECK(bits(parsed) == bits(rows[i][j]));  // also tells -0.0 from 0.0
    }
  }
  SECTION("NaN is written as nan and reads back as NaN") {
    TempDir d2;
    const std::string path = (d2.path / "nan.csv").string();
    CsvRunWriter writer(path, {"a"});
    const double nan = std::nan("");
    writer.row(&nan, 1);
    writer.finish();
    const auto nan_lines = read_lines(path);
    REQUIRE(nan_lines.size() == 2);
    CHECK(std::isnan(std::strtod(nan_lines[1].c_str(), nullptr)));
  }
}

TEST_CASE("csv: column names with commas or quotes are quoted", "[output]") {
  TempDir dir;
  const std::string final_path = (dir.path / "q.csv").string();
  CsvRunWriter writer(final_path, {"t", "force, N", "say \"hi\""});
  const double v[3] = {1, 2, 3};
  writer.row(v, 3);
  writer.finish();
  CHECK(read_lines(final_path)[0] == "t,\"force, N\",\"say \"\"hi\"\"\"");
}

TEST_CASE("csv: finish() leaves only the final file", "[output]") {
  TempDir dir;
  const std::string final_path = (dir.path / "run.csv").string();
  CsvRunWriter writer(final_path, {"t", "x"});
  const double v[2] = {0.5, 1.5};
  writer.row(v, 2);
  // While running, only the partial file exists, and the header is already on disk.
  CHECK(dir.files() == std::set<std::string>{"run.partial.csv"});
  CHECK(read_lines(writer.partial_path()).at(0) == "t,x");
  writer.finish();
  CHECK(dir.files() == std::set<std::string>{"run.csv"});
  const auto lines = read_lines(final_path);
  REQUIRE(lines.size() == 2);
  CHECK(lines[1] == "0.5,1.5");
  CHECK_THROWS_AS(writer.row(v, 2), std::logic_error);
  writer.fail("too late");  // a no-op after finish
  CHECK(dir.files() == std::set<std::string>{"run.csv"});
}

TEST_CASE("csv: fail() keeps only the partial file, with the reason", "[output]") {
  TempDir dir;
  const std::string final_path = (dir.path / "run.csv").string();
  {
    CsvRunWriter writer(final_path, {"t", "x"});
    const double v[2] = {0.25, -2};
    writer.row(v, 2);
    writer.fail("right-hand side failed at t = 0.3 s:\nmass matrix singular");
    CHECK_THROWS_AS(writer.row(v, 2), std::logic_error);
  }
  CHECK(dir.files() == std::set<std::string>{"run.partial.csv"});
  const auto lines = read_lines(dir.path / "run.partial.csv");
  REQUIRE(lines.size() == 3);
  CHECK(lines[1] == "0.25,-2");
  CHECK(lines[2] == "# failed: right-hand side failed at t = 0.3 s: mass matrix singular");  // one line
}

TEST_CASE("csv: a writer destroyed without finish() behaves like fail(interrupted)", "[output]") {
  TempDir dir;
  const std::string final_path = (dir.path / "run.csv").string();
  {
    CsvRunWriter writer(final_path, {"t"});
    const double v = 1;
    writer.row(&v, 1);
  }
  CHECK(dir.files() == std::set<std::string>{"run.partial.csv"});
  const auto lines = read_lines(dir.path / "run.partial.csv");
  REQUIRE(lines.size() == 3);
  CHECK(lines[1] == "1");
  CHECK_THAT(lines[2], Catch::StartsWith("# failed: interrupted"));
}

TEST_CASE("csv: an older final file of the same name does not survive a failed run", "[output]") {
  TempDir dir;
  const fs::path final_path = dir.path / "run.csv";
  const fs::path partial_path = dir.path / "run.partial.csv";
  std::ofstream(final_path) << "t\n42\n";
  std::ofstream(partial_path) << "stale partial\n";
  {
    CsvRunWriter writer(final_path.string(), {"t"});
    CHECK_FALSE(fs::exists(final_path));  // removed as soon as the new run starts (a SIGKILL cannot keep it)
    writer.fail("diverged");
  }
  CHECK(dir.files() == std::set<std::string>{"run.partial.csv"});
  const auto lines = read_lines(partial_path);
  REQUIRE(lines.size() == 2);  // the stale partial file was replaced, not appended to
  CHECK(lines[0] == "t");
  CHECK(lines[1] == "# failed: diverged");
}

TEST_CASE("csv: a path without an extension and bad arguments", "[output]") {
  TempDir dir;
  CHECK(CsvRunWriter::partial_path_for((dir.path / "out").string()) == (dir.path / "out.partial").string());
  CHECK(CsvRunWriter::partial_path_for("a/b/run.csv") == "a/b/run.partial.csv");
  CHECK_THROWS_AS(CsvRunWriter((dir.path / "no_such_dir" / "run.csv").string(), {"t"}), std::runtime_error);
  CsvRunWriter writer((dir.path / "run.csv").string(), {"t", "x"});
  const double v[3] = {1, 2, 3};
  CHECK_THROWS_AS(writer.row(v, 3), std::invalid_argument);
  writer.finish();
  CHECK(dir.files() == std::set<std::string>{"run.csv"});
  CHECK(read_lines(dir.path / "run.csv").size() == 1);  // header only
}
