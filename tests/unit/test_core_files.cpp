// Files and messages at the core: temporaries that cannot be redirected, input paths that say what
// they name, and diagnostics that stay on one line whatever a path or a library puts in them.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"

namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class CoreFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pv_core_files_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path temporary_of(const std::string& name) const {
    std::string temporary(1, '.');  // appended: GCC 12 warns falsely on "." + string
    temporary.append(name).append(".tmp").append(std::to_string(::getpid()));
    return dir_ / temporary;
  }
  fs::path dir_;
};

TEST(Diagnostics, EscapeControlCharactersSoTheLineStaysOne) {
  EXPECT_EQ(pv::escape_control_characters(std::string("victim.txt\0.png", 15)), "victim.txt\\u0000.png");
  EXPECT_EQ(pv::escape_control_characters("a\nb\tc\rd\x7f"), "a\\nb\\tc\\rd\\u007f");
  EXPECT_EQ(pv::escape_control_characters("caf\xc3\xa9 \\n"), "caf\xc3\xa9 \\n");  // UTF-8 and backslashes as they are
  const pv::InputError e(std::string("dir/a\0b.json", 12), "/output/path", "\"x\ny\" is bad; expected z");
  EXPECT_EQ(std::string(e.what()), "dir/a\\u0000b.json: /output/path: \"x\\ny\" is bad; expected z");
  EXPECT_EQ(e.file(), std::string("dir/a\0b.json", 12));  // the raw parts stay for callers
}

TEST(Diagnostics, FoldLibraryMessagesIntoOneLine) {
  // libpng through OpenImageIO: several lines, a trailing break.
  EXPECT_EQ(pv::one_line("Read error: hit end of file in png reader\nPNG read error: IDAT: CRC error\n"),
            "Read error: hit end of file in png reader; PNG read error: IDAT: CRC error");
  EXPECT_EQ(pv::one_line("  one \r\n\r\n  two\t"), "one; two");
  EXPECT_EQ(pv::one_line("bell\a"), "bell\\u0007");
  EXPECT_EQ(pv::one_line(""), "");
  EXPECT_EQ(std::string(pv::RuntimeFailure("cannot write x: a\nb\n").what()), "cannot write x: a; b");
}

// The three shapes the readers used to write by hand, each now one call (issue 19).
TEST(Diagnostics, ContextIsAddedOneWay) {
  const pv::InputError mesh("dragon.ply", "line 3", "bad vertex; expected 3 numbers");
  const pv::InputError kept = pv::with_context(mesh, "mesh /meshes/0 of scene.json");
  EXPECT_EQ(kept.file(), "dragon.ply");
  EXPECT_EQ(kept.where(), "line 3");
  EXPECT_STREQ(kept.what(), "dragon.ply: line 3: bad vertex; expected 3 numbers (mesh /meshes/0 of scene.json)");

  // Told at the scene's field: a relative pointer continues it, another place is kept after the
  // message, and an error of another file keeps its whole diagnostic.
  const pv::InputError pointer("scene.json", "/view_points/2", "is outside the view");
  EXPECT_STREQ(pv::with_context(pointer, "scene.json", "/a/close_ups/0").what(),
               "scene.json: /a/close_ups/0/view_points/2: is outside the view");
  const pv::InputError click("scene.json", "OX", "repeated point");
  EXPECT_STREQ(pv::with_context(click, "scene.json", "/a/srfs/0/points").what(),
               "scene.json: /a/srfs/0/points: repeated point (OX)");
  const pv::InputError unplaced("scene.json", "", "no cuboid");
  EXPECT_STREQ(pv::with_context(unplaced, "scene.json", "/a/srfs/0/points").what(),
               "scene.json: /a/srfs/0/points: no cuboid");
  const pv::InputError image("view.png", "header", "cannot read the image");
  const pv::InputError told = pv::with_context(image, "om.json", "/views/0/image");
  EXPECT_EQ(told.file(), "om.json");
  EXPECT_EQ(told.where(), "/views/0/image");
  EXPECT_EQ(told.message(), "view.png: header: cannot read the image");
}

TEST_F(CoreFiles, InputPathsSayWhatTheyAre) {
  std::ofstream(dir_ / "file.txt") << "x";
  EXPECT_EQ(pv::not_a_regular_file(dir_ / "file.txt"), "");
  EXPECT_EQ(pv::not_a_regular_file(dir_), "is a directory");
  EXPECT_EQ(pv::not_a_regular_file(dir_ / "none"), "file not found");
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(pv::not_a_regular_file(dir_ / "fifo"), "is a FIFO");
  EXPECT_EQ(pv::not_a_regular_file("/dev/null"), "is a character device");
  fs::create_symlink(dir_ / "none", dir_ / "dangling");
  EXPECT_EQ(pv::not_a_regular_file(dir_ / "dangling"), "is a symbolic link to nothing");
  fs::create_symlink(dir_ / "file.txt", dir_ / "link");
  EXPECT_EQ(pv::not_a_regular_file(dir_ / "link"), "");
  EXPECT_EQ(pv::regular_file_problem(dir_), dir_.string() + " is a directory");
  EXPECT_EQ(pv::regular_file_problem(dir_ / "none"), "file not found: " + (dir_ / "none").string());
  try {
    pv::require_regular_file(dir_, "a scene file");
    ADD_FAILURE() << "a directory was accepted";
  } catch (const pv::InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": is a directory; expected a regular file (a scene file)");
  }
}

// A link planted under the temporary's name (".f.png.tmpPID") made the writer overwrite the link's
// target: the temporary must be a new file, whatever is there.
TEST_F(CoreFiles, APlantedTemporaryLinkIsNeverFollowed) {
  const fs::path victim = dir_ / "victim.txt", target = dir_ / "f.png";
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, temporary_of("f.png"));
  pv::write_bytes_atomically(target, "new bytes", "the image");
  EXPECT_EQ(read_all(victim), "precious");
  EXPECT_EQ(read_all(target), "new bytes");
  EXPECT_TRUE(fs::is_symlink(temporary_of("f.png")));  // someone else's file: left alone
  // A dangling link, which O_CREAT alone would follow to create its target.
  const fs::path created = dir_ / "created.txt";
  fs::create_symlink(created, temporary_of("g.png"));
  pv::write_bytes_atomically(dir_ / "g.png", "g", "the image");
  EXPECT_FALSE(fs::exists(created));
  EXPECT_EQ(read_all(dir_ / "g.png"), "g");
}

TEST_F(CoreFiles, APlantedTemporaryFileIsKeptAndAnotherNameUsed) {
  std::ofstream(temporary_of("r.json")) << "someone's";
  ::chmod(temporary_of("r.json").c_str(), 0444);
  pv::write_text_atomically(dir_ / "r.json", "{}\n", "the record");
  EXPECT_EQ(read_all(dir_ / "r.json"), "{}\n");
  EXPECT_EQ(read_all(temporary_of("r.json")), "someone's");
  // Nothing else is left: only the planted file and the target.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_))
    entries += e.path().filename().string().find("r.json") != std::string::npos;
  EXPECT_EQ(entries, 2);
}

TEST_F(CoreFiles, AReplacedTargetLinkIsReplacedNotFollowed) {
  const fs::path victim = dir_ / "victim.txt", target = dir_ / "f.png";
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, target);
  pv::write_bytes_atomically(target, "frame", "the image");
  EXPECT_EQ(read_all(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(target));
  EXPECT_EQ(read_all(target), "frame");
}

TEST(TemporaryNames, TellTheirOwner) {
  EXPECT_EQ(pv::temporary_owner(".f.png.tmp123", "f.png"), 123);
  EXPECT_EQ(pv::temporary_owner(".f.png.tmp123-4", "f.png"), 123);
  EXPECT_EQ(pv::temporary_owner(".f.png.tmp123-", "f.png"), -1);
  EXPECT_EQ(pv::temporary_owner(".f.png.tmp12a", "f.png"), -1);
  EXPECT_EQ(pv::temporary_owner(".g.png.tmp123", "f.png"), -1);
  EXPECT_EQ(pv::temporary_owner("f.png", "f.png"), -1);
}

}  // namespace
