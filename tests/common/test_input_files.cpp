/// \file test_input_files.cpp
/// \brief expandInputs() order and filtering, shard() arithmetic, parseShard() errors.

#include "io_test_utils.h"

#include <pcl_terrain/common/input_files.h>

#include <filesystem>
#include <set>
#include <stdexcept>

namespace {

using pcl_terrain::io::expandInputs;
using pcl_terrain::io::parseShard;
using pcl_terrain::io::shard;

class InputFiles : public pcl_terrain_test::TempDirTest {};

TEST_F(InputFiles, DirectoriesRecurseSortedAndFiltered) {
  // Created out of order so that a directory-order listing would differ from the sorted one.
  for (const char* f : {"d/sub/c.bin", "d/b.pcd", "d/x.pcd.bin", "d/a.PCD", "d/sub/z.txt",
                        "d/sub/deep/e.ply", "d/.out.pcd.123.0.tmp"})
    write(f, "x");
  const auto list = expandInputs({path("d")}, {".pcd", "bin", ".PLY"});
  EXPECT_TRUE(list.errors.empty());
  const std::vector<std::string> expected = {path("d/a.PCD"), path("d/b.pcd"), path("d/sub/c.bin"),
                                             path("d/sub/deep/e.ply"), path("d/x.pcd.bin")};
  EXPECT_EQ(list.files, expected);
  // Same result on a second run.
  EXPECT_EQ(expandInputs({path("d")}, {".pcd", "bin", ".PLY"}).files, expected);
  // Narrower filter.
  EXPECT_EQ(expandInputs({path("d")}, {".pcd.bin"}).files,
            std::vector<std::string>{path("d/x.pcd.bin")});
}

TEST_F(InputFiles, FilesAsGivenMissingAndEmptyDirectories) {
  const std::string txt = write("notes.txt", "x");
  const std::string pcd = write("z.pcd", "x");
  std::filesystem::create_directories(path("empty"));
  const auto list = expandInputs({pcd, path("missing.pcd"), txt, path("empty")}, {".pcd"});
  // Argument order is kept; an unknown extension is left for the loader to report.
  EXPECT_EQ(list.files, (std::vector<std::string>{pcd, txt}));
  ASSERT_EQ(list.errors.size(), 2u);
  EXPECT_EQ(list.errors[0].first, path("missing.pcd"));
  EXPECT_EQ(list.errors[0].second, "no such file or directory");
  EXPECT_EQ(list.errors[1].first, path("empty"));
  EXPECT_EQ(list.errors[1].second, "no files with extension .pcd in directory");
}

TEST_F(InputFiles, LinksToOneFileAreTakenOnceWithANote) {
  const std::string file = write("d/a.pcd", "x");
  for (const char* link : {"d/l1.pcd", "d/l2.pcd", "d/sub/l3.pcd"}) {
    std::filesystem::create_directories(std::filesystem::path(path(link)).parent_path());
    std::filesystem::create_symlink(file, path(link));
  }
  write("d/b.pcd", "y");
  const auto list = expandInputs({path("d")}, {".pcd"});
  EXPECT_TRUE(list.errors.empty());
  EXPECT_EQ(list.files, (std::vector<std::string>{path("d/a.pcd"), path("d/b.pcd")}));
  ASSERT_EQ(list.notes.size(), 1u);
  EXPECT_EQ(list.notes[0].first, path("d"));
  EXPECT_EQ(list.notes[0].second,
            "3 paths are other links to a file already listed, taken once "
            "(e.g. '" +
                path("d/l1.pcd") + "' is '" + path("d/a.pcd") + "')");
  // No links, no note.
  EXPECT_TRUE(expandInputs({path("d/sub")}, {".pcd"}).notes.empty());
}

TEST(Shard, RoundRobinCoversEveryFileOnce) {
  std::vector<std::string> files;
  for (int i = 0; i < 10; ++i) files.push_back("f" + std::to_string(i));
  EXPECT_EQ(shard(files, 0, 3), (std::vector<std::string>{"f0", "f3", "f6", "f9"}));
  EXPECT_EQ(shard(files, 2, 3), (std::vector<std::string>{"f2", "f5", "f8"}));
  EXPECT_EQ(shard(files, 0, 1), files);
  EXPECT_TRUE(shard(files, 11, 12).empty());
  std::multiset<std::string> all;
  for (int k = 0; k < 4; ++k)
    for (const auto& f : shard(files, k, 4)) all.insert(f);
  EXPECT_EQ(all, std::multiset<std::string>(files.begin(), files.end()));
  EXPECT_THROW(shard(files, 3, 3), std::invalid_argument);
  EXPECT_THROW(shard(files, -1, 3), std::invalid_argument);
  EXPECT_THROW(shard(files, 0, 0), std::invalid_argument);
}

TEST(Shard, ParseValidAndInvalid) {
  const auto s = parseShard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(parseShard("0/1").count, 1);
  for (const char* bad :
       {"4/4", "-1/4", "1/0", "a/b", "1", "1/2/3", "", "/4", "1/", " 1/4", "1/99999999999"}) {
    SCOPED_TRACE(bad);
    try {
      parseShard(bad);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "shard '" + std::string(bad) + "': need k/N with integers 0 <= k < N, e.g. 0/4");
    }
  }
}

}  // namespace
