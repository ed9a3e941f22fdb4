#include "hostile_corpus.h"

#include "support/hand_made_images.h"
#include "support/test_files.h"

#include <pcl_terrain/common/cloud_io.h>

#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>
#include <sys/stat.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace pcl_terrain::test {
namespace {

namespace fs = std::filesystem;

class Corpus {
 public:
  Corpus(std::string dir, bool write) : dir_(std::move(dir)), write_(write) {}

  std::string file(const std::string& name, const std::string& bytes) const {
    const std::string p = dir_ + "/" + name;
    if (write_) {
      fs::create_directories(fs::path(p).parent_path());
      writeBytes(p, bytes);
    }
    return p;
  }
  std::string fifo(const std::string& name) const {
    const std::string p = dir_ + "/" + name;
    if (write_) ::mkfifo(p.c_str(), 0600);
    return p;
  }
  void directory(const std::string& name) const {
    if (write_) fs::create_directories(dir_ + "/" + name);
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  /// A file of size zero bytes that takes no disk space (a hole).
  std::string sparse(const std::string& name, std::uintmax_t size) const {
    const std::string p = dir_ + "/" + name;
    if (write_) {
      writeBytes(p, "");
      fs::resize_file(p, size);
    }
    return p;
  }

 private:
  std::string dir_;
  bool write_;
};

std::string pcdHeader(const std::string& data, std::uint64_t points,
                      const std::string& fields = "x y z", const std::string& size = "4 4 4",
                      const std::string& type = "F F F", const std::string& count = "1 1 1") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type +
         "\nCOUNT " + count + "\nWIDTH " + std::to_string(points) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " +
         data + "\n";
}

std::string floats(std::initializer_list<float> v) {
  std::string s(v.size() * 4, '\0');
  std::memcpy(s.data(), std::data(v), s.size());
  return s;
}

std::string u32(std::uint32_t v) {
  return std::string(reinterpret_cast<const char*>(&v), 4);
}

/// A binary_compressed PCD of n points at the origin, LZF-compressed as PCL writes it.
std::string compressedZeros(std::size_t n) {
  const std::string raw(n * 12, '\0');
  std::vector<char> packed(raw.size() / 16 + 1024);
  const unsigned size = pcl::lzfCompress(raw.data(), static_cast<unsigned>(raw.size()),
                                         packed.data(), static_cast<unsigned>(packed.size()));
  return pcdHeader("binary_compressed", n) + u32(size) +
         u32(static_cast<std::uint32_t>(raw.size())) + std::string(packed.data(), size);
}
/// A PNG of this header whose image data is raw_bytes zero bytes deflated.
std::string png(std::uint32_t w, std::uint32_t h, int depth, int colour, std::size_t raw_bytes) {
  return handMadePng(w, h, depth, colour, std::string(raw_bytes, '\0'));
}

std::string npy(const std::string& descr, const std::string& shape, const std::string& data) {
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape + ", }";
  while ((10 + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  const auto len = static_cast<std::uint16_t>(dict.size());
  return std::string("\x93NUMPY\x01\x00", 8) + char(len & 0xff) + char(len >> 8) + dict + data;
}

/// How the PLY variants of the reference cloud lay out their vertices (issue 30's list).
enum class PlyLayout { kBgrAfterXyz, kBlueBeforeXyz, kCameraBefore, kObjInfo10000 };

/// The points of cloud as a binary little-endian PLY of the given layout.
std::string plyOf(const pcl::PointCloud<pcl::PointXYZ>& cloud, PlyLayout layout) {
  std::string h = "ply\nformat binary_little_endian 1.0\n";
  std::string body;
  if (layout == PlyLayout::kObjInfo10000) h += "obj_info num_cols 10000\nobj_info num_rows 10000\n";
  if (layout == PlyLayout::kCameraBefore) {
    h += "element camera 1\nproperty float view_px\nproperty float view_py\nproperty float "
         "view_pz\n";
    body += floats({0.f, 0.f, 0.f});
  }
  h += "element vertex " + std::to_string(cloud.size()) + "\n";
  if (layout == PlyLayout::kBlueBeforeXyz) h += "property uchar blue\n";
  h += "property float x\nproperty float y\nproperty float z\n";
  if (layout == PlyLayout::kBgrAfterXyz)
    h += "property uchar blue\nproperty uchar green\nproperty uchar red\n";
  h += "end_header\n";
  for (const pcl::PointXYZ& p : cloud) {
    if (layout == PlyLayout::kBlueBeforeXyz) body += '\xff';
    body += floats({p.x, p.y, p.z});
    if (layout == PlyLayout::kBgrAfterXyz) body += "\xc8\x64\x32";
  }
  return h + body;
}

std::string nested(int depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

}  // namespace

std::vector<HostileCase> hostileCorpus(const std::string& dir, bool write) {
  const Corpus c(dir, write);
  const std::string good = c.path("good.pcd");  // written by the test from the simulator
  std::vector<HostileCase> cases;
  // A bad cloud for every cloud tool, a good one after it: the batch must go on.
  auto cloud = [&](const std::string& name, const std::string& input, const std::string& reason,
                   const std::string& tool = "pcl_terrain_classify") {
    std::vector<std::string> args = {"--json", input, good};
    if (tool == "pcl_terrain_stepfield" || tool == "pcl_terrain_map")
      args.insert(args.begin(), {"--sensor-height", "0.75", "--sensor-pitch", "40"});
    cases.push_back({name, tool, args, 1, reason, true, true});
  };
  const std::string xyz1 = floats({1.f, 2.f, 3.f});
  // Well-formed PLYs that PCL's reader aborted on or read wrongly (issue 30): each must give what
  // the same points give as a PCD (reference.pcd, unorganised like a PLY).
  pcl::PointCloud<pcl::PointXYZ> frame;
  if (write) {
    std::string error;
    if (!io::loadCloud(good, frame, error)) throw std::runtime_error(good + ": " + error);
    frame.width = static_cast<std::uint32_t>(frame.size());
    frame.height = 1;
    pcl::io::savePCDFileBinary(c.path("reference.pcd"), frame);
  }
  auto same = [&](const std::string& name, const std::string& file, PlyLayout layout,
                  const std::string& tool) {
    const std::string input = c.file(file, write ? plyOf(frame, layout) : "");
    // map merges each frame into the one before: the PLY alone, which must be read (not refused).
    const bool map = tool == "pcl_terrain_map";
    std::vector<std::string> args = {"--json", input};
    if (!map) args.push_back(c.path("reference.pcd"));
    if (tool == "pcl_terrain_stepfield" || map)
      args.insert(args.begin(), {"--sensor-height", "0.75", "--sensor-pitch", "40"});
    HostileCase k{name, tool, args, 0, map ? "\"blocks\"" : "\"file\"", false, true};
    k.same_as_reference = !map;
    cases.push_back(k);
  };
  for (const char* tool :
       {"pcl_terrain_classify", "pcl_terrain_ground", "pcl_terrain_stepfield", "pcl_terrain_map"})
    same(std::string("PlyColourAfterXyz_") + (tool + 12), "bgr_after_xyz.ply",
         PlyLayout::kBgrAfterXyz, tool);
  same("PlyBlueWithoutRed", "blue_without_red.ply", PlyLayout::kBlueBeforeXyz,
       "pcl_terrain_classify");
  for (const char* tool : {"pcl_terrain_classify", "pcl_terrain_ground"})
    same(std::string("PlyCameraBeforeVertices_") + (tool + 12), "camera_first.ply",
         PlyLayout::kCameraBefore, tool);
  same("PlyObjInfoClaims10000Square", "obj_info.ply", PlyLayout::kObjInfo10000,
       "pcl_terrain_classify");

  // --- PCD -------------------------------------------------------------------------------------
  cloud("PcdEmpty", c.file("empty.pcd", ""), "empty file");
  cloud("PcdText", c.file("text.pcd", "this is not a point cloud\n"), "not a PCD file");
  cloud("PcdNoData",
        c.file("nodata.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\n"),
        "no DATA line");
  // Binary data that begins "FIELDS\n": PCL 1.13 reads it as a header line and crashes; ours reads
  // it as the data it is, whose first float ("FIEL") is 5.2e7 m: refused as absurd.
  const std::string fields_body =
      c.file("fields_in_binary.pcd", pcdHeader("binary", 2) + "FIELDS\n" + std::string(17, '\0'));
  for (const char* tool :
       {"pcl_terrain_classify", "pcl_terrain_ground", "pcl_terrain_stepfield", "pcl_terrain_map"})
    cloud(std::string("PcdHeaderKeywordInBinary_") + (tool + 12), fields_body,
          "absurd coordinates: point 0", tool);
  const std::string lzf_claim =
      pcdHeader("binary_compressed", 178956970) + u32(16) + u32(2147483640u) + std::string(16, 'x');
  for (const char* tool : {"pcl_terrain_classify", "pcl_terrain_ground", "pcl_terrain_map"})
    cloud(std::string("PcdLzfClaims2GiB_") + (tool + 12), c.file("lzf_claims_2gib.pcd", lzf_claim),
          "cannot expand", tool);
  // Issue 30: a sparse compressed PCD of 49 MB took 8.3 GB. 8 M points of zeros in about 1 MB:
  // within LZF's 88x, beyond the decode budget (kCompressedDecodeFloor): refused before allocating.
  for (const char* tool : {"pcl_terrain_classify", "pcl_terrain_ground"})
    cloud(std::string("PcdCompressedBalloon_") + (tool + 12),
          c.file("balloon.pcd", write ? compressedZeros(8000000) : ""),
          "decoding would take 213 MiB, more than the limit of 192 MiB", tool);
  cloud("PcdLzfGarbage",
        c.file("lzf_garbage.pcd",
               pcdHeader("binary_compressed", 2) + u32(8) + u32(24) + std::string(8, '\xe0')),
        "corrupt");
  cloud("PcdLzfShortBlock",
        c.file("lzf_short.pcd", pcdHeader("binary_compressed", 2) + u32(64) + u32(24) + "ab"),
        "truncated");
  cloud("PcdAsciiWords",
        c.file("ascii_words.pcd", pcdHeader("ascii", 2) + "1 2 3\nfour five six\n"),
        "is not a number");
  cloud("PcdAsciiFewerRows",
        c.file("ascii_fewer.pcd", pcdHeader("ascii", 3) + "1.000 2.000 3.000\n"),
        "truncated: the ascii data has 1 rows");
  cloud("PcdAsciiMoreRows", c.file("ascii_more.pcd", pcdHeader("ascii", 1) + "1 2 3\n4 5 6\n"),
        "more rows");
  cloud("PcdAsciiShortRow",
        c.file("ascii_short.pcd", pcdHeader("ascii", 2) + "1 2 3\n4.000000 5.000000\n"),
        "has 2 values");
  cloud("PcdBinaryTruncated", c.file("binary_truncated.pcd", pcdHeader("binary", 4) + xyz1),
        "truncated");
  cloud("PcdClaimsBillionPoints", c.file("billion.pcd", pcdHeader("binary", 1000000000) + xyz1),
        "more than the limit");
  cloud("PcdNonUtf8Header",
        c.file(
            "nonutf8_header.pcd",
            "FIELDS x y z\xff\xfe\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n"),
        "no x/y/z fields");
  cloud("PcdWidthHeightMismatch",
        c.file("wh.pcd",
               "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 2\nPOINTS 5\nDATA ascii\n"),
        "WIDTH");
  cloud("PcdNegativeWidth",
        c.file("negw.pcd",
               "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH -1\nPOINTS 1\nDATA ascii\n1 2 3\n"),
        "WIDTH '-1'");
  cloud("PcdFloatOfSize3", c.file("size3.pcd", pcdHeader("ascii", 1, "x y z", "3 3 3") + "1 2 3\n"),
        "SIZE");
  cloud("PcdNoXyz", c.file("noxyz.pcd", pcdHeader("ascii", 1, "a b c") + "1 2 3\n"), "x");
  cloud("PcdHugeHeader", c.file("huge_header.pcd", "FIELDS " + std::string(2 << 20, 'x') + "\n"),
        "header");
  cloud("PcdBadViewpoint",
        c.file("viewpoint.pcd",
               "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nVIEWPOINT 0 0 nan 1 0 0 0\nPOINTS "
               "1\nDATA ascii\n1 2 3\n"),
        "VIEWPOINT");
  // Degenerate clouds (issue 30): well formed, no terrain in them; insufficient data in every tool.
  const std::string all_nan =
      c.file("allnan.pcd", pcdHeader("ascii", 2) + "nan nan nan\nnan nan nan\n");
  std::string repeated = pcdHeader("ascii", 500);
  for (int i = 0; i < 500; ++i) repeated += "1.5 0.25 -0.5\n";
  const std::string one_point = c.file("one_point_repeated.pcd", repeated);
  const std::string origin = c.file("origin.bin", std::string(16 * 1000, '\0'));
  for (const char* tool :
       {"pcl_terrain_classify", "pcl_terrain_ground", "pcl_terrain_stepfield", "pcl_terrain_map"}) {
    const std::string t = tool + 12;
    const auto degenerate = [&](const std::string& name, const std::string& input,
                                const std::string& reason) {
      cloud(name + "_" + t, input, "insufficient data: " + reason, tool);
      cases.back().exit_code = 0;
      // map keeps driving: its record's status is the run's, the frame's reason is in "grid".
      if (t != "map") cases.back().first_status = "insufficient_data";
    };
    degenerate("CloudAllNoReturns", all_nan, "no finite point (all 2 are no-returns)");
    degenerate("CloudOnePointRepeated", one_point,
               "all 500 finite points are the same point (1.5, 0.25, -0.5)");
    degenerate("CloudAllAtOrigin", origin, "all 1000 finite points are at the origin");
  }
  // 3 GB of zeros as KITTI .bin was 187 M points at the origin ("obstacle"): refused by size.
  cloud("KittiThreeGbOfZeros", c.sparse("zeros_3gb.bin", 3000000000ull),
        "more than the limit of 10000000 points");
  cloud("PcdAbsurdCoordinates", c.file("absurd.pcd", pcdHeader("ascii", 1) + "1e30 0 0\n"),
        "absurd coordinates");
  cloud("PcdInfinite", c.file("inf.pcd", pcdHeader("binary", 1) + floats({INFINITY, 0.f, 0.f})),
        "infinite x");
  cloud("PcdFifo", c.fifo("fifo.pcd"), "not a regular file");
  cloud("PcdMissing", c.path("missing.pcd"), "no such file");
  // Issue 30: both were "no such file"; the OS's reason is the one to give.
  cloud("PathNameTooLong", c.path(std::string(300, 'n') + ".pcd"), "File name too long");
  const std::string loop = c.path("loop_a.pcd");
  if (write) {
    fs::create_symlink(c.path("loop_b.pcd"), loop);
    fs::create_symlink(loop, c.path("loop_b.pcd"));
  }
  cloud("PathSymlinkLoop", loop, "Too many levels of symbolic links");
  cloud("CharacterDevice", "/dev/zero", "not a regular file");
  // --- PLY, KITTI .bin, NumPy, names -------------------------------------------------------------
  for (const char* tool : {"pcl_terrain_classify", "pcl_terrain_ground"})
    cloud(std::string("PlyGarbage_") + (tool + 12),
          c.file("garbage.ply", "ply\nthis is garbage\x01\x02"), "PLY", tool);
  cloud("PlyBadMagic", c.file("badmagic.ply", "plx\nformat ascii 1.0\n"), "not a PLY file");
  cloud("PlyTruncated",
        c.file("truncated.ply",
               "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float "
               "x\nproperty float y\nproperty float z\nend_header\n" +
                   xyz1),
        "truncated");
  cloud("PlyClaimsFourBillion",
        c.file("four_billion.ply",
               "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float "
               "x\nproperty float y\nproperty float z\nend_header\n" +
                   xyz1),
        "(limit 200000000)");
  cloud("PlyNoHeaderEnd",
        c.file("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"),
        "end_header");
  cloud("KittiOddSize", c.file("odd.bin", std::string(17, '\x01')), "not a multiple of 16");
  cloud("KittiEmpty", c.file("empty.bin", ""), "empty");
  cloud("NpyBadMagic", c.file("badmagic.npy", "NUMPY but not really"),
        "not a .npy file (bad magic)");
  cloud("NpyNonUtf8Descr", c.file("nonutf8_descr.npy", npy("<f\xff", "(1, 3)", xyz1)), "descr");
  cloud("NpyClaimsBillionRows", c.file("billion.npy", npy("<f4", "(1000000000, 3)", xyz1)),
        "exceeds the limit");
  cloud("NpyIntegerPoints", c.file("int.npy", npy("<i8", "(1, 3)", std::string(24, '\0'))),
        "dtype");
  cloud("NpyOneColumn", c.file("onecol.npy", npy("<f4", "(3, 1)", xyz1)), "3");
  cloud("UnknownExtension", c.file("cloud.xyz", "1 2 3\n"), "unsupported extension");
  c.directory("emptydir");
  cloud("DirectoryWithoutClouds", dir + "/emptydir", "no files with extension");
  cloud("NonUtf8FileName", c.file("bad\xff\xfename.pcd", "garbage"), "not a PCD file");
  // --- JSON side files and manifests -----------------------------------------------------------
  const std::vector<std::string> map = {"pcl_terrain_map", "--sensor-height", "0.75",
                                        "--sensor-pitch", "40"};
  auto side = [&](const std::string& name, const std::string& tool_args_file,
                  const std::string& option, const std::string& reason) {
    std::vector<std::string> a(map.begin() + 1, map.end());
    a.insert(a.end(), {option, tool_args_file, good});
    cases.push_back({name, "pcl_terrain_map", a, 2, reason, false, false});
  };
  side("DetectorsNestedDeep", c.file("deep_detectors.json", nested(5000)), "--detectors", "nest");
  side("DetectorsGarbage", c.file("garbage_detectors.json", "{ this is not json"), "--detectors",
       "detectors");
  side("RulesDuplicateKeys", c.file("dup_rules.json", R"({"rules": [], "rules": []})"), "--rules",
       "appears twice");
  side("RulesNotJson", c.file("rules.json", "\x01\x02\x03"), "--rules", "rules");
  side("RulesNonUtf8", c.file("rules_nonutf8.json", "{\"name\": \"\xff\xfe\"}"), "--rules",
       "UTF-8");
  // Issue 30: nlohmann's bare "number overflow" text, with no file or line.
  side("RulesNumberOverflow",
       c.file("rules_1e999.json", "{\n  \"rules\": [],\n  \"x\": 1e999\n}\n"), "--rules",
       "rules_1e999.json: line 3, column 8: number '1e999' is out of range");
  side("DetectorsNumberOverflow", c.file("detectors_1e999.json", "[1e999]"), "--detectors",
       "detectors_1e999.json: line 1, column 2: number '1e999' is out of range");
  // Issue 30: the trained rules were lost after every frame and the training had run.
  {
    std::vector<std::string> a(map.begin() + 1, map.end());
    a.insert(a.end(), {"--train", c.file("train.jsonl", "{}\n"), "--save-rules",
                       dir + "/no_such_dir/rules.json", good});
    cases.push_back({"SaveRulesMissingDirectory", "pcl_terrain_map", a, 2,
                     "no_such_dir' does not exist", false, false});
  }
  // Issue 30: absurd but finite numbers were taken, and 2^64 - 1 was quoted as -1.
  side(
      "DetectorsConfidenceAbsurd",
      c.file(
          "conf_detectors.json",
          R"({"format": "pcl_terrain.detectors", "version": 1, "min_confidence": 1e300, "detectors": []})"),
      "--detectors", "conf_detectors.json: key 'min_confidence' is 1e+300, must be in [0.0, 1.0]");
  side("RulesVersionWraps",
       c.file("rules_v2e64.json",
              R"({"format": "pcl_terrain.rdr", "version": 18446744073709551615, "rules": []})"),
       "--rules", "rules_v2e64.json: unsupported version 18446744073709551615");
  side("AttitudeFifo", c.fifo("attitude.jsonl"), "--attitude", "not a regular file");
  side("OdometryGarbage", c.file("odometry.jsonl", "not json\n"), "--odometry", "odometry");
  const std::vector<std::string> eval_run = {"--run", "--angle-resolution", "45"};
  auto eval = [&](const std::string& name, std::vector<std::string> a, int code,
                  const std::string& reason) {
    cases.push_back({name, "pcl_terrain_eval", std::move(a), code, reason, false, false});
  };
  eval("ManifestFifo", {"--run", c.fifo("manifest_fifo.jsonl")}, 1, "not a regular file");
  eval("ManifestNotJson", {"--run", c.file("m_garbage.jsonl", "garbage\n")}, 1, "line 1");
  eval("ManifestLongLine",
       {"--run", c.file("m_long.jsonl", "{\"file\": \"" + std::string(2 << 20, 'a') + "\"}\n")}, 1,
       "m_long.jsonl");
  eval("ManifestNestedDeep", {"--run", c.file("m_deep.jsonl", nested(5000) + "\n")}, 1, "nest");
  const std::string entry =
      R"({"class":"floor","passable":true,"sensor":"sr3000","sensor_height_m":0.5,"pitch_deg":20,"roll_deg":0,"frame":"sensor","dataset":"d","scene":"lab_floor","valid":true,"file":")";
  eval("ManifestNamesEmptyPcd",
       {"--run", "--angle-resolution", "45", "--json",
        c.file("m_empty.jsonl", entry + "empty.pcd\"}\n")},
       1, "empty file");
  eval("ManifestNamesGarbagePcd",
       {"--run", "--angle-resolution", "45", "--json",
        c.file("m_text.jsonl", entry + "text.pcd\"}\n")},
       1, "not a PCD file");
  eval("ManifestNamesHeaderKeywordPcd",
       {"--run", "--angle-resolution", "45", "--json",
        c.file("m_fields.jsonl", entry + "fields_in_binary.pcd\"}\n")},
       1, "absurd coordinates: point 0");
  eval("ResultsGarbage",
       {"--results", c.file("results.jsonl", "{\"file\": 3}\n"),
        c.file("m_ok.jsonl", entry + "good.pcd\"}\n")},
       1, "results.jsonl");
  // Issue 30: absurd numbers in a manifest or a results file are refused with the key and value.
  std::string tall = entry;
  const std::string height = "\"sensor_height_m\":0.5", pitch = "\"pitch_deg\":20";
  tall.replace(tall.find(height), height.size(), "\"sensor_height_m\":1e308");
  eval("ManifestMountAbsurd", {"--run", c.file("m_tall.jsonl", tall + "good.pcd\"}\n")}, 1,
       "m_tall.jsonl:1: sensor mount: height must be finite and within +-1000 m");
  std::string worded = entry;
  worded.replace(worded.find(pitch), pitch.size(), "\"pitch_deg\":\"20\"");
  eval("ManifestPitchAsText", {"--run", c.file("m_text_pitch.jsonl", worded + "good.pcd\"}\n")}, 1,
       "m_text_pitch.jsonl:1: 'pitch_deg' must be a number (is \"20\")");
  eval(
      "ResultsNegativePoints",
      {"--results",
       c.file(
           "results_neg.jsonl",
           R"({"file": "good.pcd", "status": "ok", "class": "floor", "passable": true, "points": -1})"
           "\n"),
       c.file("m_ok2.jsonl", entry + "good.pcd\"}\n")},
      1,
      "results_neg.jsonl:1: 'points' must be a whole number from 0 to 18446744073709551615 (is "
      "-1)");
  (void)eval_run;
  auto dataset = [&](const std::string& name, const std::string& spec, const std::string& reason) {
    cases.push_back({name,
                     "pcl_terrain_simulate",
                     {"--dataset", c.file(name + ".json", spec), "-o", dir + "/sim_" + name},
                     1,  // a bad spec is a failed input, not a usage error
                     reason,
                     false,
                     false});
  };
  const std::string scenes = R"(, "sensor": "sr3000", "scenes": [{"scene": "lab_floor", "count": )";
  dataset("DatasetEmptyName", R"({"name": "x", "datasets": [{"name": "")" + scenes + "1}]}]}",
          "name");
  dataset("DatasetNameEscapes", R"({"name": "x", "datasets": [{"name": "../x")" + scenes + "1}]}]}",
          "name");
  dataset("DatasetHugeCount", R"({"name": "x", "datasets": [{"name": "a")" + scenes + "1e300}]}]}",
          "count");
  // Found by fuzz_dataset_spec: a seed beyond 2^64 was cast from double (undefined behaviour).
  dataset("DatasetHugeSeed", R"({"seed": 7e30, "datasets": [{"name": "a")" + scenes + "1}]}]}",
          "'seed' must be a whole number");
  dataset("DatasetNegativeSeed", R"({"seed": -1, "datasets": [{"name": "a")" + scenes + "1}]}]}",
          "'seed' must be a whole number");
  // Issue 30: a mount 1e308 m high made empty snapshots, exit 0.
  dataset("DatasetMountAbsurd",
          R"({"datasets": [{"name": "a", "mount": {"height_m": 1e308})" + scenes + "1}]}]}",
          "dataset 'a': sensor mount: height must be finite and within +-1000 m");
  dataset("DatasetNestedDeep", nested(5000), "nest");
  dataset("DatasetNotJson", "{{{", "DatasetNotJson.json");
  // --- images for the texton classifier (the model is trained by the test) ----------------------
  auto image = [&](const std::string& name, const std::string& input, const std::string& reason) {
    cases.push_back({name,
                     "pcl_terrain_texton",
                     {"classify", "-m", dir + "/texton_model.json", input, dir + "/photos/a/0.png"},
                     1,
                     reason,
                     false,
                     false});
  };
  image("PngBadBitDepth", c.file("depth.png", png(16, 16, 4, 2, 16 * 25)), "bit depth 4");
  image("PngWidth2To31", c.file("wide.png", png(0x80000000u, 16, 8, 0, 100)), "IHDR size");
  image("PngPaletteWithoutPlte", c.file("noplte.png", png(16, 16, 8, 3, 16 * 17)), "without PLTE");
  image("PngDataEndsEarly", c.file("short.png", png(64, 64, 8, 2, 100)), "ends early");
  image(
      "PngCrcMismatch",
      [&] {
        std::string b = png(16, 16, 8, 0, 16 * 17);
        b[20] ^= 0x55;  // inside IHDR's data
        return c.file("crc.png", b);
      }(),
      "CRC");
  image("PngHuge", c.file("huge.png", png(40000, 40000, 8, 0, 100)), "too large");
  // Issue 30: each passed the checks and crashed texton (SIGSEGV) through VTK's PNG reader.
  image("PngBadAdler32", c.file("adler.png", pngWithBadAdler32()), "incorrect data check");
  image("PngUnknownCriticalChunk", c.file("crit.png", pngWithUnknownCriticalChunk()),
        "CRIT: unhandled critical chunk");
  image("PngSecondIhdr", c.file("ihdr2.png", pngWithSecondIhdr()), "IHDR: out of place");
  image("PngFilterByte5", c.file("filter5.png", pngWithFilterByte5()), "bad adaptive filter value");
  // Issue 30: 64 Mpx from a file of a few dozen bytes (a zlib bomb's header) went to the 8 GiB cap.
  image("Png8000SquareTinyFile", c.file("bomb.png", png(8000, 8000, 8, 0, 100)),
        "image too large for its file");
  image("JpegClaims40000Square", c.file("huge.jpg", jpegHeader(8, 40000, 40000, 3)), "too large");
  image("Jpeg12Bit", c.file("deep.jpg", jpegHeader(12, 16, 16, 3)), "12-bit");
  image("JpegCut", c.file("cut.jpg", jpegHeader(8, 16, 16, 3).substr(0, 7)), "truncated JPEG");
  image("ImageEmpty", c.file("empty.jpg", ""), "empty");
  image("ImageText", c.file("text.png", "not an image"), "not a PNG or JPEG");
  image("ImageFifo", c.fifo("fifo.png"), "not a regular file");
  auto model = [&](const std::string& name, const std::string& model_file,
                   const std::string& reason) {
    cases.push_back({name,
                     "pcl_terrain_texton",
                     {"classify", "-m", model_file, dir + "/photos/a/0.png"},
                     1,
                     reason,
                     false,
                     false});
  };
  model("ModelGarbage",
        c.file("model_garbage.json",
               "\x7f"
               "ELF"),
        "model_garbage.json");
  model("ModelTruncated", c.file("model_truncated.json", R"({"format": 2, "classes": [)"),
        "model_truncated.json");
  model("ModelMissing", c.path("no_model.json"), "no_model.json");
  model("ModelFifo", c.fifo("model_fifo.json"), "not a regular file");
  // Issue 30: version 4294967298 and 2.9 were read as 2.
  const std::string model_head = R"({"format": "pcl_terrain_texton_model", "version": )";
  model("ModelVersionFraction", c.file("model_v29.json", model_head + "2.9}"),
        "'version' must be a whole number from -2147483648 to 2147483647 (is 2.9)");
  model("ModelVersionWraps", c.file("model_v2e32.json", model_head + "4294967298}"),
        "(is 4294967298)");
  model("ModelNumberOverflow", c.file("model_1e999.json", model_head + "1e999}"),
        "line 1, column 51: number '1e999' is out of range");
  // --- fuzz findings (session 14) -------------------------------------------------------------
  // fuzz_dem: a 310-byte TIFF whose header claims 12291 x 11626 float32 pixels in one strip that
  // lies past the end of the file; loadDemGeoTiff sized its heights (571 MB) from the header before
  // GDAL could fail on row 0. Rebuilt here as a little-endian TIFF with the same claim (the
  // fuzzer's bytes are tests/fuzz/corpus/fuzz_dem/finding-oom-tiff-claims-12291x11626).
  {
    auto le = [](std::uint64_t v, int bytes) {
      std::string out;
      for (int b = 0; b < bytes; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xFF));
      return out;
    };
    auto f64 = [&](double v) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, 8);
      return le(bits, 8);
    };
    auto lyingTiff = [&](std::uint32_t w, std::uint32_t h) {
      const int entries = 11;
      const std::uint32_t extra = 8 + 2 + 12 * entries + 4;  // ModelPixelScale, then ModelTiepoint
      std::string ifd = le(entries, 2);
      auto entry = [&](int tag, int type, std::uint32_t count, std::uint32_t value) {
        ifd += le(tag, 2) + le(type, 2) + le(count, 4) + le(value, 4);
      };
      entry(256, 4, 1, w);              // ImageWidth
      entry(257, 4, 1, h);              // ImageLength
      entry(258, 3, 1, 32);             // BitsPerSample
      entry(259, 3, 1, 1);              // no compression
      entry(262, 3, 1, 1);              // BlackIsZero
      entry(273, 4, 1, 1u << 20);       // StripOffsets: 1 MiB, past the end
      entry(277, 3, 1, 1);              // SamplesPerPixel
      entry(278, 4, 1, h);              // RowsPerStrip: one strip
      entry(279, 4, 1, w * h * 4);      // StripByteCounts
      entry(33550, 12, 3, extra);       // ModelPixelScale
      entry(33922, 12, 6, extra + 24);  // ModelTiepoint
      ifd += le(0, 4);
      return std::string("II*\0", 4) + le(8, 4) + ifd + f64(1.0) + f64(1.0) + f64(0.0) + f64(0.0) +
             f64(0.0) + f64(0.0) + f64(500000.0) + f64(5400000.0) + f64(0.0);
    };
    // The fuzzer's claim (143 M nodes) is beyond the node budget: refused before any read.
    cases.push_back({"DemTiffClaims571MB",
                     "pcl_terrain_simulate",
                     {"--dem", c.file("dem_claims_571mb.tif", lyingTiff(12291, 11626)), "-o",
                      dir + "/sim_dem_claims"},
                     1,
                     "beyond the limit of 67108864 nodes",
                     false,
                     false});
    // 64 M nodes, the budget itself: read row by row, so the lie costs one row, not 256 MB.
    cases.push_back({"DemTiffClaims256MBWithinTheBudget",
                     "pcl_terrain_simulate",
                     {"--dem", c.file("dem_claims_256mb.tif", lyingTiff(8192, 8192)), "-o",
                      dir + "/sim_dem_claims_budget"},
                     1,
                     "cannot read GeoTIFF row 0",
                     false,
                     false});
  }
  // --- absurd arguments
  // ---------------------------------------------------------------------------
  auto usage = [&](const std::string& name, const std::string& tool, std::vector<std::string> a,
                   const std::string& reason) {
    a.push_back(good);
    cases.push_back({name, tool, std::move(a), 2, reason, false, false});
  };
  usage("ThreadsZero", "pcl_terrain_classify", {"--threads", "0"}, "--threads");
  usage("SensorHeightNan", "pcl_terrain_classify", {"--sensor-height", "nan"},
        "height must be finite");
  usage("RoiTwoValues", "pcl_terrain_classify", {"--roi", "1,2"}, "--roi");
  usage("ShardOutOfRange", "pcl_terrain_classify", {"--shard", "3/2"}, "--shard");
  usage("MaxRangeNegative", "pcl_terrain_ground", {"--max-range", "-5"}, "max");
  usage("CellSizeZero", "pcl_terrain_ground", {"--cell-size", "0"}, "cell");
  usage("StepfieldPitchAbsurd", "pcl_terrain_stepfield", {"--sensor-pitch", "1e300"}, "pitch");
  return cases;
}

}  // namespace pcl_terrain::test
