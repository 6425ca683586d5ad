// The docs tell the truth about the programs and the tree. Every option that README.md, docs/*.md
// and services/*/README.md show for a program (a command line in a code block, or `swarm-x
// --option` in prose) must appear in that program's --help (its subcommands' included); every
// program they name must be built; every file path they name (deploy/..., libs/..., services/...,
// docs/..., tests/..., idl/..., ../shared/...) must exist. Placeholders (FILE, *, <...>, {...}) are
// not paths. Every configuration they show (a ```json block under a `<!-- config: KIND -->` line)
// must parse with the parser of its kind, which refuses unknown keys: a renamed key fails.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"
#include "swarm/devices/rssi_sampler.hpp"
#include "swarm/devices/vicon_tracker.hpp"
#include "swarm/planning/scenario.hpp"
#include "swarm/rssi/config.hpp"
#include "swarm/sensor/sensor_config.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kSource(SWARM_SOURCE_DIR);
const fs::path kBin(SWARM_BIN_DIR);

struct Line {
  std::string file;  ///< relative to the source tree
  int number = 0;
  std::string text;
  bool code = false;  ///< inside a fenced code block
};

/// The docs: README.md, docs/*.md and the services' READMEs, in name order.
std::vector<fs::path> doc_files() {
  std::vector<fs::path> files{kSource / "README.md"};
  for (const auto& e : fs::directory_iterator(kSource / "docs")) {
    if (e.path().extension() == ".md") files.push_back(e.path());
  }
  for (const auto& e : fs::directory_iterator(kSource / "services")) {
    if (fs::exists(e.path() / "README.md")) files.push_back(e.path() / "README.md");
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The docs line by line; in code blocks a line ending in '\' is joined with the next (one
/// command).
std::vector<Line> doc_lines() {
  const auto files = doc_files();
  std::vector<Line> out;
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string text;
    bool code = false;
    int number = 0;
    Line pending;
    while (std::getline(in, text)) {
      ++number;
      if (text.rfind("```", 0) == 0) {
        code = !code;
        continue;
      }
      if (code && !pending.text.empty()) {
        pending.text += " " + text;
      } else {
        pending = Line{fs::relative(f, kSource).string(), number, text, code};
      }
      if (code && !text.empty() && text.back() == '\\') {
        pending.text.pop_back();
        continue;
      }
      out.push_back(pending);
      pending = Line{};
    }
  }
  return out;
}

/// What a command prints (stdout and stderr).
std::string output_of(const std::string& command) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  pclose(p);
  return out;
}

/// A program's --help and the --help of each subcommand its help lists (CLI11's "Subcommands:").
std::string help_of(const std::string& program) {
  const std::string path = (kBin / program).string();
  std::string help = output_of(path + " --help");
  const auto at = help.find("Subcommands:");
  if (at != std::string::npos) {
    std::istringstream rest(help.substr(at));
    std::string line, all = help;
    std::getline(rest, line);
    while (std::getline(rest, line) && line.rfind("  ", 0) == 0) {
      std::istringstream words(line);
      std::string sub;
      words >> sub;
      if (!sub.empty()) all += output_of(path + " " + sub + " --help");
    }
    help = all;
  }
  return help;
}

bool names_option(const std::string& help, const std::string& option) {
  for (std::size_t at = help.find(option); at != std::string::npos;
       at = help.find(option, at + 1)) {
    const std::size_t end = at + option.size();
    const bool starts = at == 0 || help[at - 1] == ' ' || help[at - 1] == ',' ||
                        help[at - 1] == '[' || help[at - 1] == '\n';
    const bool ends = end == help.size() ||
                      !(std::isalnum(static_cast<unsigned char>(help[end])) || help[end] == '-');
    if (starts && ends) return true;
  }
  return false;
}

struct Mention {
  std::string where;  ///< file:line
  std::string program;
  std::string option;  ///< "" for the program itself
};

/// The programs a line runs and the options that follow each, up to the end of its command (see
/// the stops below) or the next program.
std::vector<Mention> mentions(const Line& line) {
  static const std::regex program(R"((^|[\s`(/])(swarm-[a-z0-9]+(?:-[a-z0-9]+)*)(?=[\s`]|$))");
  static const std::regex option(R"((^|\s|\[)(--[a-z][a-z0-9-]*))");
  std::vector<Mention> out;
  const std::string& t = line.text;
  std::vector<std::pair<std::size_t, std::string>> found;
  for (auto it = std::sregex_iterator(t.begin(), t.end(), program); it != std::sregex_iterator();
       ++it) {
    found.emplace_back(static_cast<std::size_t>(it->position(2)), (*it)[2].str());
  }
  for (std::size_t i = 0; i < found.size(); ++i) {
    const auto& [at, name] = found[i];
    // A program is named bare or from a bin/ folder (build/bin/swarm-x); /tmp/swarm-x is a file.
    if (at > 0 && t[at - 1] == '/' && (at < 4 || t.compare(at - 4, 4, "bin/") != 0)) continue;
    // Names of this project that are not programs.
    if (name == "swarm-search") continue;  // the CMake target of the launcher and the services
    // Inline code outside code blocks: only what sits inside backticks is a command.
    if (!line.code) {
      const auto before = std::count(t.begin(), t.begin() + static_cast<long>(at), '`');
      if (before % 2 == 0) continue;
    }
    std::size_t end = i + 1 < found.size() ? found[i + 1].first : t.size();
    // A command in prose ends with its backtick ("a|b" inside it is a choice); in a code block at
    // a pipe, a ';', an '&&' or a comment.
    const std::vector<std::string> stops = line.code
                                               ? std::vector<std::string>{" | ", ";", "&&", " #"}
                                               : std::vector<std::string>{"`"};
    for (const auto& stop : stops) {
      const auto s = t.find(stop, at + name.size());
      if (s != std::string::npos) end = std::min(end, s);
    }
    const std::string where = line.file + ":" + std::to_string(line.number);
    out.push_back({where, name, ""});
    const std::string segment = t.substr(at + name.size(), end - at - name.size());
    for (auto it = std::sregex_iterator(segment.begin(), segment.end(), option);
         it != std::sregex_iterator(); ++it) {
      out.push_back({where, name, (*it)[2].str()});
    }
  }
  return out;
}

TEST(Docs, EveryOptionShownForAProgramIsInItsHelp) {
  std::map<std::string, std::string> helps;
  std::set<std::string> missing_programs;
  std::vector<std::string> wrong;
  int checked = 0;
  for (const auto& line : doc_lines()) {
    for (const auto& m : mentions(line)) {
      if (!fs::exists(kBin / m.program)) {
        if (missing_programs.insert(m.program).second) {
          wrong.push_back(m.where + ": " + m.program + " is not a program of this build");
        }
        continue;
      }
      if (m.option.empty()) continue;
      // Options a program takes but keeps out of its --help, for its own use.
      if (m.program == "swarm-launch" && m.option == "--check-dds-profile")
        continue;  // lab_run.hpp
      auto [it, fresh] = helps.try_emplace(m.program);
      if (fresh) it->second = help_of(m.program);
      ++checked;
      if (!names_option(it->second, m.option)) {
        wrong.push_back(m.where + ": " + m.program + " " + m.option + " is not in its --help");
      }
    }
  }
  std::string report;
  for (const auto& w : wrong) report += w + "\n";
  EXPECT_TRUE(wrong.empty()) << wrong.size() << " of the docs' program options do not exist:\n"
                             << report;
  EXPECT_GT(checked, 100) << "the docs show fewer program options than expected: is the parser "
                             "still finding them?";
  std::printf("%d options of %zu programs checked against their --help\n", checked, helps.size());
}

TEST(Docs, EveryPathTheyNameExists) {
  static const std::regex path(
      R"((^|[\s`(\[])((?:\.\./shared|deploy|libs|services|docs|tests|idl|firmware)/[A-Za-z0-9_./+-]*[A-Za-z0-9_/]))");
  std::vector<std::string> wrong;
  int checked = 0;
  for (const auto& line : doc_lines()) {
    const std::string& t = line.text;
    for (auto it = std::sregex_iterator(t.begin(), t.end(), path); it != std::sregex_iterator();
         ++it) {
      const std::string p = (*it)[2].str();
      const std::size_t after = static_cast<std::size_t>(it->position(2)) + p.size();
      // A placeholder or a pattern, not a path: FILE, OUT, *, {a,b}, <x>.
      if (after < t.size() && std::string("*{<").find(t[after]) != std::string::npos) continue;
      if (p.find("FILE") != std::string::npos || p.find("OUT") != std::string::npos) continue;
      ++checked;
      if (!fs::exists(kSource / p))
        wrong.push_back(line.file + ":" + std::to_string(line.number) + ": " + p);
    }
  }
  std::string report;
  for (const auto& w : wrong) report += w + "\n";
  EXPECT_TRUE(wrong.empty()) << wrong.size() << " paths the docs name do not exist:\n" << report;
  EXPECT_GT(checked, 100);
  std::printf("%d paths checked\n", checked);
}

/// A configuration a doc shows: the ```json block right under a `<!-- config: KIND -->` line.
struct ShownConfig {
  std::string where;  ///< file:line of the marker
  std::string kind;
  std::string text;
};

std::vector<ShownConfig> shown_configs() {
  static const std::regex marker(R"(^<!-- config: ([a-z0-9-]+) -->$)");
  std::vector<ShownConfig> out;
  for (const auto& f : doc_files()) {
    std::ifstream in(f);
    std::string text;
    int number = 0;
    std::optional<ShownConfig> open;  // a marker seen, its block not yet closed
    bool in_block = false;
    while (std::getline(in, text)) {
      ++number;
      std::smatch m;
      if (!in_block && std::regex_match(text, m, marker)) {
        open = ShownConfig{fs::relative(f, kSource).string() + ":" + std::to_string(number),
                           m[1].str(), ""};
      } else if (open && !in_block && text.rfind("```json", 0) == 0) {
        in_block = true;
      } else if (open && in_block && text.rfind("```", 0) == 0) {
        out.push_back(*open);
        open.reset();
        in_block = false;
      } else if (open && in_block) {
        open->text += text + "\n";
      } else if (open && !text.empty()) {
        ADD_FAILURE() << open->where << ": the config marker is not right above a ```json block";
        open.reset();
      }
    }
  }
  return out;
}

/// Parses `shown` with its kind's parser; "" when it parses, else why not.
std::string parse_problem(const ShownConfig& shown) {
  // A block of members ("key": {...}) is shown as part of its object.
  std::string text = shown.text;
  if (text.find_first_not_of(" \n") != std::string::npos &&
      text[text.find_first_not_of(" \n")] == '"')
    text =
        "{" + std::string(shown.kind == "rssi-xbee" ? "\"backend\": \"xbee\", " : "") + text + "}";
  swarm::test::TempDir dir;
  const auto file = dir.write("shown.json", text);
  try {
    const auto root = swarm::ConfigNode::load_file(file);
    const std::string& k = shown.kind;
    if (k == "vicon") {
      swarm::devices::parse_vicon_config(root);
    } else if (k == "xbee-rssi") {
      swarm::devices::parse_rssi_config(root);
    } else if (k == "sensor") {
      swarm::sensor::parse_sensor_config(root.child("sensor"));
    } else if (k == "obstacle-map") {
      swarm::planning::load_obstacle_map(file);  // a map file: its top level's keys checked too
    } else if (k == "scenario") {
      // Its map_file is written relative to the example scenarios' folder.
      swarm::planning::parse_scenario(root, kSource / "deploy/maps/examples");
    } else if (k == "rssi-xbee") {  // the rssi service's xbee section, with backend "xbee"
      swarm::rssi::parse_config(root);
    } else {
      return "unknown kind " + k + " (see shown_configs() in tests/docs/docs_test.cpp)";
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Docs, EveryConfigurationTheyShowParses) {
  std::vector<std::string> wrong;
  const auto shown = shown_configs();
  for (const auto& c : shown) {
    const auto problem = parse_problem(c);
    if (!problem.empty()) wrong.push_back(c.where + " (" + c.kind + "): " + problem);
  }
  std::string report;
  for (const auto& w : wrong) report += w + "\n";
  EXPECT_TRUE(wrong.empty()) << wrong.size() << " configurations the docs show do not parse:\n"
                             << report;
  EXPECT_GE(shown.size(), 6u) << "fewer configurations marked than the docs show";
  std::printf("%zu configurations parsed\n", shown.size());
}

// The check above can fail: in each configuration shown, the first key inside its first object
// renamed is refused, naming the new name.
TEST(Docs, ARenamedKeyInAShownConfigurationIsCaught) {
  for (auto renamed : shown_configs()) {
    const auto at = renamed.text.find('"', renamed.text.find('{'));
    ASSERT_NE(at, std::string::npos) << renamed.where;
    renamed.text.insert(at + 1, "renamed_");
    EXPECT_NE(parse_problem(renamed).find("renamed_"), std::string::npos) << renamed.where << ":\n"
                                                                          << renamed.text;
  }
}

}  // namespace
