// load_weights_file: the accepted syntax (separators, comments, signs, exponents, CRLF, BOM) and
// an InputError naming the file, and the line where there is one, for everything else.

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "mesh/weights_file.h"

namespace fs = std::filesystem;

namespace {

class WeightsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("polyview-weights-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir() const { return dir_; }

  // Expects InputError for `text` read as `count` values, naming the file and `where`.
  void expect_error(const std::string& text, std::size_t count, const std::string& where, const std::string& part) {
    const fs::path p = write("w.txt", text);
    expect_error_at(p, count, where, part);
  }
  static void expect_error_at(const fs::path& p, std::size_t count, const std::string& where, const std::string& part) {
    try {
      const std::vector<float> w = pv::load_weights_file(p, count);
      ADD_FAILURE() << "read " << w.size() << " values, expected InputError with '" << part << "'";
    } catch (const pv::InputError& e) {
      EXPECT_EQ(e.file(), p.string());
      EXPECT_EQ(e.where(), where) << e.what();
      EXPECT_NE(e.message().find(part), std::string::npos) << "'" << e.what() << "' lacks '" << part << "'";
    }
  }

 private:
  fs::path dir_;
};

}  // namespace

TEST_F(WeightsFile, ReadsNumbersBetweenSpacesCommasAndLines) {
  const std::string text = "# weights of camera 2\n0.5, 1\t2e-1\n\n+3 -1.5,  # the rest\n0,,7\r\n   .25";
  EXPECT_EQ(pv::load_weights_file(write("w.txt", text), 8),
            (std::vector<float>{0.5f, 1.0f, 0.2f, 3.0f, -1.5f, 0.0f, 7.0f, 0.25f}));
  EXPECT_EQ(pv::load_weights_file(write("bom.txt",
                                        "\xEF\xBB\xBF"
                                        "1 2\r\n3\r\n"),
                                  3),
            (std::vector<float>{1, 2, 3}));
  EXPECT_TRUE(pv::load_weights_file(write("empty.txt", "# nothing\n"), 0).empty());
  EXPECT_EQ(pv::load_weights_file(write("tight.txt", "4#comment right after\n5"), 2), (std::vector<float>{4, 5}));
}

TEST_F(WeightsFile, MissingOrNotAFileThrows) {
  expect_error_at(dir() / "nope.txt", 3, "", "file not found");
  expect_error_at(dir(), 3, "", "is a directory; expected a regular file (a weights file)");
}

TEST_F(WeightsFile, TokenThatIsNotANumberNamesItsLine) {
  expect_error("1 2\n3 abc 4\n", 4, "line 2", "not a number: 'abc'");
  expect_error("1\n# 2\n\n1.5f\n", 2, "line 4", "not a number: '1.5f'");
  expect_error("1;2\n", 2, "line 1", "not a number: '1;2'");
  expect_error("0x10\n", 1, "line 1", "not a number");
  expect_error("+\n", 1, "line 1", "not a number: '+'");
}

TEST_F(WeightsFile, NanInfinityAndOverflowNameTheirLine) {
  expect_error("1\n2\nnan\n", 3, "line 3", "NaN or infinite: 'nan'");
  expect_error("1, inf", 2, "line 1", "NaN or infinite");
  expect_error("1\r\n-Infinity\r\n", 2, "line 2", "NaN or infinite");
  expect_error("1e39\n", 1, "line 1", "out of float range: '1e39'");
  expect_error("1e400\n", 1, "line 1", "out of range");
}

TEST_F(WeightsFile, WrongCountSaysBothCounts) {
  std::string twelve;
  for (int i = 0; i < 12; ++i) twelve += "0.5\n";
  expect_error(twelve, 437645, "", "has 12 values; the meshes have 437645 vertices");
  expect_error("1 2 3", 1, "", "has 3 values; the meshes have 1 vertex");
  expect_error("", 2, "", "has 0 values; the meshes have 2 vertices");
}

TEST_F(WeightsFile, OversizedFileIsRefusedBeforeReading) {
  // Two values may take 2 * 64 bytes + 1 MiB; one byte more is refused, however it would parse.
  const std::size_t limit = 2 * pv::kWeightsFileBytesPerValue + pv::kWeightsFileSlackBytes;
  std::string text = "1 2" + std::string(limit - 3, ' ');
  EXPECT_EQ(pv::load_weights_file(write("at_limit.txt", text), 2), (std::vector<float>{1, 2}));
  expect_error(text + " ", 2, "", "weights file too large: " + std::to_string(limit + 1) + " bytes for 2 values");
}
