#pragma once
// Headless Chromium (Debian's /usr/bin/chromium) as the test's browser: load the page, let it
// run its scripts and WebSocket for a while, and dump the DOM (or take a screenshot). Plus a
// reader for the rows the page writes (data-* attributes) so tests assert on what a person sees.
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace swarm::test {

class Chromium {
 public:
  /// `prefix` runs the browser through another program, e.g. `ip netns exec NS` to open a page
  /// served inside a simulated lab host.
  explicit Chromium(std::string work_dir, std::vector<std::string> prefix = {})
      : dir_(std::move(work_dir)), prefix_(std::move(prefix)) {}

  /// The DOM after `budget_ms` of the page's (virtual) time; "" when Chromium failed.
  std::string dump_dom(const std::string& url, int budget_ms) {
    return run({"--dump-dom", url}, budget_ms).out();
  }
  /// A PNG of the page at `width` x `height`; true when the file was written.
  bool screenshot(const std::string& url, const std::string& png, int width, int height,
                  int budget_ms) {
    run({"--screenshot=" + png,
         "--window-size=" + std::to_string(width) + "," + std::to_string(height),
         "--hide-scrollbars", url},
        budget_ms);
    return std::ifstream(png).good();
  }

 private:
  ChildProcess& run(std::vector<std::string> args, int budget_ms) {
    std::vector<std::string> argv = prefix_;
    const std::vector<std::string> browser{SWARM_CHROMIUM,
                                           "--headless",
                                           "--no-sandbox",
                                           "--disable-gpu",
                                           "--disable-dev-shm-usage",
                                           "--no-first-run",
                                           "--user-data-dir=" + dir_ + "/chromium-profile",
                                           "--virtual-time-budget=" + std::to_string(budget_ms)};
    argv.insert(argv.end(), browser.begin(), browser.end());
    argv.insert(argv.end(), args.begin(), args.end());
    last_ = std::make_unique<ChildProcess>(argv, std::vector<std::string>{},
                                           dir_ + "/chromium-" + std::to_string(runs_++));
    if (last_->wait(std::chrono::seconds(60)) == ChildProcess::kTimedOut) last_->signal(SIGKILL);
    return *last_;
  }
  std::string dir_;
  std::vector<std::string> prefix_;
  int runs_ = 0;
  std::unique_ptr<ChildProcess> last_;
};

/// The rows of class `cls` ("robot", "service"): their data-* attributes by name.
inline std::vector<std::map<std::string, std::string>> rows(const std::string& dom,
                                                            const std::string& cls) {
  std::vector<std::map<std::string, std::string>> out;
  const std::regex tag("<tr class=\"" + cls + "\"([^>]*)>");
  const std::regex attr(R"re(data-([a-z]+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), tag); it != std::sregex_iterator();
       ++it) {
    std::map<std::string, std::string> row;
    const std::string attrs = (*it)[1];
    for (auto a = std::sregex_iterator(attrs.begin(), attrs.end(), attr);
         a != std::sregex_iterator(); ++a) {
      row[(*a)[1]] = (*a)[2];
    }
    out.push_back(row);
  }
  return out;
}

/// The value of attribute `name` on the element with id `id`, or "".
inline std::string attribute(const std::string& dom, const std::string& id,
                             const std::string& name) {
  std::smatch m;
  const std::regex re("id=\"" + id + "\"[^>]*" + name + "=\"([^\"]*)\"");
  return std::regex_search(dom, m, re) ? std::string(m[1]) : std::string();
}

/// The text of the element with id `id` (up to its first tag), or "".
inline std::string text_of(const std::string& dom, const std::string& id) {
  std::smatch m;
  const std::regex re("id=\"" + id + "\"[^>]*>([^<]*)<");
  return std::regex_search(dom, m, re) ? std::string(m[1]) : std::string();
}

/// True when the service rows show the six services of a search healthy and fresh.
inline bool six_services_healthy(const std::vector<std::map<std::string, std::string>>& services) {
  std::set<std::string> ok;
  for (const auto& s : services) {
    if (s.at("level") == "HEALTH_OK" && s.at("stale") == "false") ok.insert(s.at("service"));
  }
  for (const char* role : {"recorder", "localization", "gateway", "rssi", "planner", "optimizer"}) {
    if (!ok.count(role)) return false;
  }
  return true;
}

/// What the page showed while a run went on.
struct PageWatch {
  std::string last_live;     ///< the last DOM that showed robots ("" if none did)
  bool saw_healthy = false;  ///< some DOM showed the six services healthy
  int dumps = 0;
  int exit_code = ChildProcess::kTimedOut;  ///< of the watched run
};

/// Loads the page again and again until `run` exits (then waits up to `timeout` for it);
/// `on_live` sees every DOM that shows robots.
inline PageWatch watch_page_until_exit(
    Chromium& chromium, const std::string& url, ChildProcess& run, std::chrono::seconds timeout,
    const std::function<void(const std::string&)>& on_live = {}) {
  PageWatch w;
  while ((w.exit_code = run.wait(std::chrono::milliseconds(0))) == ChildProcess::kTimedOut) {
    const auto dom = chromium.dump_dom(url, 1500);
    ++w.dumps;
    if (rows(dom, "robot").empty()) continue;
    w.last_live = dom;
    w.saw_healthy = w.saw_healthy || six_services_healthy(rows(dom, "service"));
    if (on_live) on_live(dom);
  }
  if (w.exit_code == ChildProcess::kTimedOut) w.exit_code = run.wait(timeout);
  return w;
}

}  // namespace swarm::test
