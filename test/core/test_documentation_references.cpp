// Every test, document and figure that the code and the docs quote must exist in the repository
// (a clone has nothing else): test names (a test/core or test/ros source of that name, or a test
// registered under it in CMakeLists.txt, or a Python test function in test/), document paths
// directly under docs/ and relative markdown links, figures under docs/figures, and no citation of
// the external formulation note that the project started from (its content is
// docs/theory/FORMULATION.md). Paths in docs/'s audience folders (docs/theory/, docs/reference/,
// docs/validation/) are checked by scripts/check_doc_links.py (test_doc_links). The check is
// exact: any missing target fails with the file and line that quotes it. Names followed by ".py" are tests of other
// projects quoted as sources (our tests are C++ and rostest files), so they are not looked up.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(DS_CONFIG_DIR).parent_path();

// Files a reader opens: sources, scripts, build files, docs and interface files.
bool isQuotingFile(const fs::path& path) {
  static const std::set<std::string> extensions = {".cpp", ".hpp", ".h", ".py", ".sh", ".md", ".txt",
                                                   ".launch", ".test", ".msg", ".srv", ".yaml", ".cfg"};
  return extensions.count(path.extension().string()) > 0 || path.filename() == "run";
}

bool isSkippedDirectory(const fs::path& path) {
  const std::string name = path.filename().string();
  return name == ".git" || name == "build" || name == "out" || name.rfind("build-", 0) == 0 ||
         name == "corpus" || name == "data";  // test/data: reference tables, not prose
}

std::vector<fs::path> quotingFiles() {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(kRoot); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && isSkippedDirectory(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && isQuotingFile(it->path())) files.push_back(it->path());
  }
  return files;
}

struct Quote {
  fs::path file;
  int line = 0;
  std::string target;
};

std::vector<Quote> findQuotes(const std::vector<fs::path>& files, const std::regex& pattern, int group) {
  std::vector<Quote> quotes;
  for (const fs::path& file : files) {
    std::ifstream in(file);
    std::string text;
    for (int number = 1; std::getline(in, text); ++number)
      for (std::sregex_iterator m(text.begin(), text.end(), pattern), end; m != end; ++m)
        quotes.push_back({file, number, (*m)[group].str()});
  }
  return quotes;
}

std::string where(const Quote& q) {
  return fs::relative(q.file, kRoot).string() + ":" + std::to_string(q.line) + " quotes '" + q.target + "'";
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A test name exists as a source in test/core or test/ros, or is registered in CMakeLists.txt.
bool testExists(const std::string& name) {
  for (const char* dir : {"test/core", "test/ros", "test"})
    for (const char* ext : {".cpp", ".hpp", ".py", ".test"})
      if (fs::exists(kRoot / dir / (name + ext))) return true;
  static const std::string cmake = readFile(kRoot / "CMakeLists.txt");
  if (std::regex_search(cmake, std::regex("\\b" + name + "\\b"))) return true;
  // Python test functions (rostest scripts such as test/ros/test_master_restart.py)
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / "test"))
    if (entry.path().extension() == ".py" && readFile(entry.path()).find("def " + name + "(") != std::string::npos)
      return true;
  return false;
}

// Words that look like test names but are other identifiers (ROS package.xml tags, CMake
// variables, gtest macros' arguments, fixtures' helpers).
bool isOtherIdentifier(const std::string& name) {
  static const std::set<std::string> others = {"test_depend", "test_data", "test_sections", "test_helpers",
                                               "test_file"};  // a CMake loop variable (fuzz/)
  return others.count(name) > 0;
}

}  // namespace

TEST(DocumentationReferences, QuotedTestsExist) {
  const auto quotes = findQuotes(quotingFiles(), std::regex("\\b(test_[a-z0-9_]*[a-z0-9])\\b(?!\\.py)"), 1);
  ASSERT_FALSE(quotes.empty());  // the README and docs quote tests: the scan itself must work
  for (const Quote& q : quotes)
    if (!isOtherIdentifier(q.target)) EXPECT_TRUE(testExists(q.target)) << where(q);
}

TEST(DocumentationReferences, QuotedDocumentsExist) {
  const auto files = quotingFiles();
  const auto paths = findQuotes(files, std::regex("\\b(docs/[A-Za-z0-9_]+\\.md)\\b"), 1);
  ASSERT_FALSE(paths.empty());
  for (const Quote& q : paths) EXPECT_TRUE(fs::exists(kRoot / q.target)) << where(q);
  // relative markdown links inside docs/ and the README: (NAME.md) or (NAME.md#anchor)
  for (const Quote& q : findQuotes(files, std::regex("\\]\\(([A-Za-z0-9_./]+\\.md)(#[^)]*)?\\)"), 1)) {
    if (q.file.extension() != ".md") continue;
    EXPECT_TRUE(fs::exists(q.file.parent_path() / q.target)) << where(q);
  }
}

TEST(DocumentationReferences, QuotedFiguresExist) {
  const auto quotes = findQuotes(quotingFiles(), std::regex("\\b(figures/[A-Za-z0-9_]+\\.png)\\b"), 1);
  ASSERT_FALSE(quotes.empty());
  for (const Quote& q : quotes) {
    // scripts write figures into docs/figures or out/...; docs quote them relative to docs/
    const bool exists = fs::exists(kRoot / "docs" / q.target) || fs::exists(q.file.parent_path() / q.target);
    if (q.file.extension() == ".md") EXPECT_TRUE(exists) << where(q);
  }
}

TEST(DocumentationReferences, NoCitationOfTheExternalTheoryNote) {
  // The original note is not part of the repository; its content is docs/theory/FORMULATION.md.
  for (const Quote& q : findQuotes(quotingFiles(), std::regex("(?:^|[^A-Za-z_])(THEORY\\.md)"), 1))
    ADD_FAILURE() << where(q) << ": cite docs/theory/FORMULATION.md instead";
}
