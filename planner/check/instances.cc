#include "planner/check/instances.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <tuple>

#include "planner/lifted_task.h"

namespace fleetplan::planner::check {

namespace {

namespace fs = std::filesystem;

bool is_pddl(const fs::path& p) {
  return p.extension() == ".pddl";
}

bool names_domain(const fs::path& p) {
  return p.filename().string().find("domain") != std::string::npos;
}

// The domain file of `problem` in the IPC layouts, or an empty path.
fs::path ipc_domain_of(const fs::path& problem) {
  const fs::path dir = problem.parent_path();
  const std::string stem = problem.stem().string();
  const std::string prefix = stem.substr(0, stem.find('-'));
  const std::string number = stem.substr(std::min(stem.find('-'), stem.size()));  // "-N"
  for (const fs::path& candidate :
       {dir / (prefix + "-domain.pddl"), dir / ("domain_" + problem.filename().string()),
        dir / ("domain-" + problem.filename().string()), dir / (stem + "-domain.pddl"),
        dir / "domain.pddl", dir.parent_path() / "domain.pddl",
        dir.parent_path() / "domains" / ("domain" + number + ".pddl")}) {
    if (fs::exists(candidate)) return candidate;
  }
  fs::path only;  // a folder with one domain file of another name
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!is_pddl(entry.path()) || !names_domain(entry.path())) continue;
    if (!only.empty()) return {};
    only = entry.path();
  }
  return only;
}

// The name after `keyword` in the first 4 KB of a PDDL file: "(domain NAME" or "(:domain NAME".
std::string declared_name(const fs::path& file, const std::string& keyword) {
  std::ifstream in(file);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  head = lower(head);
  std::smatch m;
  if (!std::regex_search(head, m, std::regex("\\(\\s*" + keyword + "\\s+([^\\s()]+)"))) return "";
  return m[1];
}

// Groups problem files by domain; keeps the `per_domain` smallest of each.
class Collector {
 public:
  Collector(std::string folder, int per_domain) : folder_(std::move(folder)), n_(per_domain) {}
  void add(const std::string& domain, const fs::path& domain_file, const fs::path& problem) {
    groups_[domain].push_back({fs::file_size(problem), problem, domain_file});
  }
  std::vector<BenchmarkInstance> take() {
    std::vector<BenchmarkInstance> out;
    for (auto& [domain, problems] : groups_) {
      std::sort(problems.begin(), problems.end());
      for (int i = 0; i < n_ && i < static_cast<int>(problems.size()); ++i) {
        const Entry& e = problems[i];
        out.push_back({folder_, domain, e.problem.stem().string(), e.domain_file, e.problem});
      }
    }
    return out;
  }

 private:
  struct Entry {
    std::uintmax_t size;
    fs::path problem, domain_file;
    bool operator<(const Entry& o) const {
      return std::tie(size, problem) < std::tie(o.size, o.problem);
    }
  };
  std::string folder_;
  int n_;
  std::map<std::string, std::vector<Entry>> groups_;
};

std::vector<fs::path> subfolders(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory()) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// problems/D/*.pddl go with domains/D; other problems (problems/e2e/...) with the domain whose
// declared name their (:domain NAME) gives, when exactly one has it.
void repository_instances(const fs::path& root, const std::string& filter, Collector& out) {
  std::map<std::string, std::vector<fs::path>> by_name;  // declared name -> domain folders
  for (const fs::path& d : subfolders(root / "domains")) {
    if (fs::exists(d / "domain.pddl"))
      by_name[declared_name(d / "domain.pddl", "domain")].push_back(d);
  }
  for (const auto& entry : fs::recursive_directory_iterator(root / "problems")) {
    const fs::path& p = entry.path();
    if (!entry.is_regular_file() || !is_pddl(p)) continue;
    fs::path domain = root / "domains" / p.parent_path().filename();
    if (!fs::exists(domain / "domain.pddl")) {
      const auto it = by_name.find(declared_name(p, ":domain"));
      if (it == by_name.end() || it->second.size() != 1) continue;
      domain = it->second.front();
    }
    const std::string name = domain.filename().string();
    if (!filter.empty() && name.find(filter) == std::string::npos) continue;
    out.add(name, domain / "domain.pddl", p);
  }
}

void ipc_instances(const fs::path& root, const std::string& filter, Collector& out) {
  for (const fs::path& dir : subfolders(root)) {
    const std::string name = dir.filename().string();
    if (!filter.empty() && name.find(filter) == std::string::npos) continue;
    const fs::path problems = fs::is_directory(dir / "instances") ? dir / "instances" : dir;
    for (const auto& entry : fs::directory_iterator(problems)) {
      const fs::path& p = entry.path();
      if (!entry.is_regular_file() || !is_pddl(p) || names_domain(p)) continue;
      const fs::path domain = ipc_domain_of(p);
      if (!domain.empty()) out.add(name, domain, p);
    }
  }
}

}  // namespace

std::vector<BenchmarkInstance> find_instances(const std::string& folder, int per_domain,
                                              const std::string& filter) {
  const fs::path root = folder;
  Collector collector(folder, per_domain);
  if (fs::is_directory(root / "domains") && fs::is_directory(root / "problems")) {
    repository_instances(root, filter, collector);
  } else {
    ipc_instances(root, filter, collector);
  }
  return collector.take();
}

}  // namespace fleetplan::planner::check
