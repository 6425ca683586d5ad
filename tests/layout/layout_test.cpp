// The tree's layout rule for programs (issue 26): services/<name>/ is a program's main.cpp, its DDS
// wiring, its README and example configurations; what it does without DDS lives in libs/<name>/.
// So no service links another service's library, every source under a service's src/ talks to
// the bus, and every header under its include/ is the face of one of those sources.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kServices = fs::path(SWARM_SOURCE_DIR) / "services";

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> service_folders() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kServices)) {
    if (e.is_directory()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// "device-emulator" -> "swarm_device_emulator_service".
std::string service_library(const fs::path& folder) {
  std::string name = folder.filename().string();
  std::replace(name.begin(), name.end(), '-', '_');
  return "swarm_" + name + "_service";
}

TEST(Layout, NoServiceLinksAnotherServicesLibrary) {
  static const std::regex library(R"(\bswarm_[a-z_]+_service\b)");
  std::vector<std::string> wrong;
  for (const auto& folder : service_folders()) {
    const auto cmake = folder / "CMakeLists.txt";
    ASSERT_TRUE(fs::exists(cmake)) << cmake;
    const std::string text = text_of(cmake);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), library);
         it != std::sregex_iterator(); ++it) {
      if (it->str() != service_library(folder))
        wrong.push_back(fs::relative(cmake, kServices).string() + " names " + it->str());
    }
  }
  std::string report;
  for (const auto& w : wrong) report += w + "\n";
  EXPECT_TRUE(wrong.empty()) << report;
}

TEST(Layout, ServicesHoldTheirProgramAndItsDdsWiringOnly) {
  static const std::regex talks_to_the_bus(
      R"(#include "swarm/(dds/[a-z_]+|service/service_context)\.hpp")");
  static const std::regex include(R"re(#include "(swarm/[a-z_]+/[a-z_]+\.hpp|[a-z_]+\.hpp)")re");
  std::vector<std::string> wrong;
  std::size_t sources = 0;
  for (const auto& folder : service_folders()) {
    std::set<std::string> included;  // what the folder's sources include
    for (const auto& e : fs::recursive_directory_iterator(folder)) {
      if (!e.is_regular_file()) continue;
      const auto rel = fs::relative(e.path(), kServices).string();
      const auto in_folder = fs::relative(e.path(), folder);
      const std::string top = in_folder.begin()->string();
      const std::string ext = e.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp") {
        // The program's README, its example configurations, its build, the page of a script.
        if (top == "src" || top == "include") wrong.push_back(rel + ": not source code");
        continue;
      }
      const std::string text = text_of(e.path());
      std::smatch m;
      for (auto it = text.cbegin(); std::regex_search(it, text.cend(), m, include);
           it = m.suffix().first) {
        included.insert(m[1].str());
      }
      if (in_folder == "main.cpp") continue;
      if (top == "src" && ext == ".cpp") {
        ++sources;
        if (!std::regex_search(text, talks_to_the_bus))
          wrong.push_back(rel + ": talks to no DDS endpoint (pure code belongs in libs/)");
      } else if (top != "src" && top != "include") {
        wrong.push_back(rel + ": source outside main.cpp, src/ and include/");
      }
    }
    // Each header is the face of this folder's wiring: its own sources include it.
    for (const auto& e : fs::recursive_directory_iterator(folder)) {
      if (!e.is_regular_file() || e.path().extension() != ".hpp") continue;
      const auto in_folder = fs::relative(e.path(), folder);
      const std::string key = in_folder.begin()->string() == "include"
                                  ? fs::relative(e.path(), folder / "include").string()
                                  : e.path().filename().string();
      if (!included.count(key))
        wrong.push_back(fs::relative(e.path(), kServices).string() +
                        ": no source of its service includes it");
    }
  }
  std::string report;
  for (const auto& w : wrong) report += w + "\n";
  EXPECT_TRUE(wrong.empty()) << report;
  EXPECT_GT(sources, 8u) << "fewer wiring sources than the services have: is the walk right?";
}

}  // namespace
