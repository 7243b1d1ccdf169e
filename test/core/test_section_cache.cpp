// The persistent section lattice (section_cache.hpp, docs/reference/CACHE_FORMAT.md):
//  * a model that loads the lattice from a file gives exactly (bit for bit) the results of a model
//    that solves its sections, for every method; the reference is the uncached model itself;
//  * the file's contents are what the second model uses (an altered node changes its results);
//  * a corrupt, truncated, other-version, other-key or stale (re-solved node differs) file is
//    rejected with a warning naming the reason, the results equal the uncached ones and the file
//    is rewritten valid;
//  * any input of the key (here the water density and the drift-correction terms) changes the file;
//  * writes are atomic: concurrent writers leave one valid file and no temporary files.
// Every test uses its own temporary directory, never the user's cache.
#include <gtest/gtest.h>

#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <fstream>
#include <sstream>
#include <thread>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

using namespace drift_seakeeping::core;

namespace {

const HullDescription& s175Description() {
  static const HullDescription d = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return d;
}

// A fresh directory under $TMPDIR (or /tmp), removed with its files at the end of the test.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && base[0] ? base : "/tmp") + "/ds_cache_test_XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    for (const std::string& name : files()) std::remove((path_ + "/" + name).c_str());
    rmdir(path_.c_str());
  }
  const std::string& path() const { return path_; }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    if (DIR* dir = opendir(path_.c_str())) {
      while (const dirent* entry = readdir(dir))
        if (entry->d_name[0] != '.') out.push_back(entry->d_name);
      closedir(dir);
    }
    return out;
  }

 private:
  std::string path_;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A small model (10 strips, lattice as in production) with the cache in `directory` ("" = none);
// warnings are collected in `warnings`.
SeakeepingOptions options(const std::string& directory, std::vector<std::string>* warnings) {
  SeakeepingOptions o = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  o.strip_count = 10;
  o.cache.directory = directory;
  if (warnings) o.cache.warn = [warnings](const std::string& m) { warnings->push_back(m); };
  return o;
}

ShipCondition condition() {
  ShipCondition c;
  c.speed = 6.0;
  c.wave_heading = 150.0 * kPi / 180.0;
  c.drift_angle = 5.0 * kPi / 180.0;
  return c;
}

const std::vector<double> kOmegas = {0.3, 0.45, 0.6, 0.8, 1.0, 1.2};

MotionSet motionsOf(StripMethod method, const std::string& directory, std::vector<std::string>* warnings = nullptr) {
  SeakeepingModel model(s175Description(), options(directory, warnings));
  return model.motions(method, condition(), kOmegas);
}

// Bit-for-bit equality of two motion sets.
void expectIdentical(const MotionSet& a, const MotionSet& b) {
  ASSERT_EQ(a.frequencies.size(), b.frequencies.size());
  for (size_t i = 0; i < a.frequencies.size(); ++i)
    for (int mode = 0; mode < 5; ++mode) {
      EXPECT_EQ(a.frequencies[i].amplitude(mode), b.frequencies[i].amplitude(mode)) << "omega index " << i << " mode " << mode;
      EXPECT_EQ(a.frequencies[i].first_order(mode), b.frequencies[i].first_order(mode));
    }
}

// The single cache file of a directory after one model ran in it.
std::string onlyFile(const TemporaryDirectory& dir) {
  const std::vector<std::string> files = dir.files();
  EXPECT_EQ(files.size(), 1u);
  return files.empty() ? std::string() : dir.path() + "/" + files.front();
}

// The key stored in a file (for re-encoding altered contents in the format of CACHE_FORMAT.md).
std::string keyOf(const std::string& bytes) {
  std::uint64_t size;
  std::memcpy(&size, bytes.data() + 16, sizeof size);
  return bytes.substr(24, size);
}

bool mentions(const std::vector<std::string>& warnings, const std::string& word) {
  for (const std::string& w : warnings)
    if (w.find(word) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(SectionCache, CachedModelGivesIdenticalResults) {
  for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection}) {
    TemporaryDirectory dir;
    const MotionSet uncached = motionsOf(method, "");
    EXPECT_TRUE(dir.files().empty());
    std::vector<std::string> warnings;
    const MotionSet writing = motionsOf(method, dir.path(), &warnings);  // solves and writes
    // one file per database: asm (consistent) has its cuts, the ordinary strips of its
    // zero-speed residue and the cross-flow strips of its free-surface cross flow
    const std::vector<std::string> files = dir.files();
    EXPECT_EQ(files.size(), method == StripMethod::kAlternativeStrip ? 3u : 1u) << methodName(method);
    const MotionSet reading = motionsOf(method, dir.path(), &warnings);  // loads
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    expectIdentical(uncached, writing);
    expectIdentical(uncached, reading);
    for (const std::string& file : files) EXPECT_GT(readFile(dir.path() + "/" + file).size(), 1000u) << methodName(method);
  }
}

TEST(SectionCache, ResultsComeFromTheFile) {
  TemporaryDirectory dir;
  const MotionSet uncached = motionsOf(StripMethod::kStrip, dir.path());
  const std::string path = onlyFile(dir);
  const std::string bytes = readFile(path);
  auto nodes = decodeSectionLattice(bytes, keyOf(bytes), 10);
  ASSERT_GT(nodes.size(), 4u);
  // double the added mass of every strip at the first node (the spot check looks at the middle one)
  for (SectionFrequencyData& d : nodes.begin()->second) d.coefficients *= 2.0;
  writeFile(path, encodeSectionLattice(keyOf(bytes), nodes));
  std::vector<std::string> warnings;
  const MotionSet altered = motionsOf(StripMethod::kStrip, dir.path(), &warnings);
  EXPECT_TRUE(warnings.empty());
  double difference = 0.0;
  for (size_t i = 0; i < kOmegas.size(); ++i)
    difference = std::max(difference, std::abs(altered.frequencies[i].amplitude(1) - uncached.frequencies[i].amplitude(1)));
  EXPECT_GT(difference, 1e-6);
}

// One way of damaging a valid file, the word its warning must contain.
struct Damage {
  const char* name;
  const char* reason;
  std::function<std::string(const std::string&)> apply;
};

TEST(SectionCache, DamagedOrStaleFilesAreRebuilt) {
  const std::vector<Damage> damages = {
      {"flipped byte", "checksum", [](std::string b) { b[b.size() / 2] ^= 0x10; return b; }},
      {"truncated", "checksum", [](const std::string& b) { return b.substr(0, b.size() / 2); }},
      {"truncated header", "magic", [](const std::string& b) { return b.substr(0, 10); }},
      {"empty", "magic", [](const std::string&) { return std::string(); }},
      {"other format version", "version", [](std::string b) { b[8] = 99; return b; }},
      {"other key", "key mismatch",
       [](const std::string& b) {
         auto nodes = decodeSectionLattice(b, keyOf(b), 10);
         return encodeSectionLattice(keyOf(b) + "x", nodes);
       }},
      {"stale contents", "re-solved node differs",
       [](const std::string& b) {  // as if written by code whose sections differ by 1e-6
         auto nodes = decodeSectionLattice(b, keyOf(b), 10);
         for (auto& [index, data] : nodes)
           for (SectionFrequencyData& d : data) d.coefficients *= 1.000001;
         return encodeSectionLattice(keyOf(b), nodes);
       }},
  };
  TemporaryDirectory dir;
  const MotionSet uncached = motionsOf(StripMethod::kStrip, "");
  motionsOf(StripMethod::kStrip, dir.path());
  const std::string path = onlyFile(dir);
  const std::string valid = readFile(path);
  for (const Damage& damage : damages) {
    SCOPED_TRACE(damage.name);
    writeFile(path, damage.apply(valid));
    std::vector<std::string> warnings;
    expectIdentical(uncached, motionsOf(StripMethod::kStrip, dir.path(), &warnings));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_TRUE(mentions(warnings, damage.reason)) << warnings.front();
    EXPECT_EQ(readFile(path), valid);  // rebuilt: the same bytes as the first valid file
  }
}

TEST(SectionCache, KeyCoversTheInputs) {
  SeakeepingModel model(s175Description(), options("", nullptr));
  const StripSet strips = model.strips(StripMethod::kStrip, 0.0);
  const SectionSolverOptions section = model.options().section;
  const Water water;
  const std::string base = sectionCacheKey(strips, section, water, 0.1, radiationNodeSolverTag());
  Water denser = water;
  denser.density = 1000.0;
  SectionSolverOptions finer = section;
  finer.panels.panels += 2;
  DriftCorrectionTerms terms, without_convective;
  without_convective.convective_pressure = false;
  StripSet moved = strips;
  moved.strips[3].contour.pieces[0].points[1].y() += 1e-9;
  const std::vector<std::string> others = {
      sectionCacheKey(strips, section, denser, 0.1, radiationNodeSolverTag()),
      sectionCacheKey(strips, finer, water, 0.1, radiationNodeSolverTag()),
      sectionCacheKey(strips, section, water, 0.11, radiationNodeSolverTag()),
      sectionCacheKey(moved, section, water, 0.1, radiationNodeSolverTag()),
      sectionCacheKey(strips, section, water, 0.1, firstOrderNodeSolverTag(terms)),
      sectionCacheKey(strips, section, water, 0.1, firstOrderNodeSolverTag(without_convective)),
  };
  for (const std::string& key : others) {
    EXPECT_NE(key, base);
    EXPECT_NE(sectionCacheFileName(key), sectionCacheFileName(base));
  }
}

TEST(SectionCache, ConcurrentWritersLeaveOneValidFile) {
  TemporaryDirectory dir;
  motionsOf(StripMethod::kStrip, dir.path());
  const std::string path = onlyFile(dir);
  const std::string bytes = readFile(path);
  const std::string key = keyOf(bytes);
  const auto nodes = decodeSectionLattice(bytes, key, 10);
  SectionCacheOptions o;
  o.directory = dir.path();
  const SectionCacheFile file(o, key);
  std::vector<std::thread> writers;
  for (int t = 0; t < 4; ++t)
    writers.emplace_back([&] {
      for (int i = 0; i < 5; ++i) EXPECT_TRUE(file.store(nodes));
    });
  for (auto& w : writers) w.join();
  EXPECT_EQ(dir.files().size(), 1u);  // no temporary file left behind
  EXPECT_EQ(readFile(path), bytes);
}

TEST(SectionCache, UnwritableDirectoryWarnsAndStillComputes) {
  TemporaryDirectory dir;
  const std::string blocked = dir.path() + "/file";
  writeFile(blocked, "not a directory");
  std::vector<std::string> warnings;
  expectIdentical(motionsOf(StripMethod::kStrip, ""), motionsOf(StripMethod::kStrip, blocked + "/cache", &warnings));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(mentions(warnings, "cannot be created"));
}
