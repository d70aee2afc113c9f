#include "dispatcher/io/placeholders.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "planner/pddl/front_end.h"

namespace fleetplan::dispatcher {

namespace {

using planner::lower;

// Where `keyword` ("(:init") starts outside comments, case-insensitively, allowing blanks
// between the parenthesis and the keyword; npos when absent. *end: just after the keyword.
std::size_t find_section(const std::string& text, const std::string& keyword, std::size_t* end) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ';') {
      i = text.find('\n', i);
      if (i == std::string::npos) return std::string::npos;
      continue;
    }
    if (text[i] != '(') continue;
    std::size_t j = i + 1;
    while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    if (lower(text.substr(j, keyword.size())) != keyword) continue;
    const std::size_t after = j + keyword.size();
    if (after < text.size() && !std::isspace(static_cast<unsigned char>(text[after])) &&
        text[after] != '(' && text[after] != ')' && text[after] != ';')
      continue;  // a longer keyword
    *end = after;
    return i;
  }
  return std::string::npos;
}

}  // namespace

TypeTree::TypeTree(const planner::pddl::DomainSignature& domain) {
  for (const auto& declaration : domain.types) {
    if (!parents_.count(declaration.name)) types_.push_back(declaration.name);
    auto& parents = parents_[declaration.name];
    parents.insert(parents.end(), declaration.parents.begin(), declaration.parents.end());
  }
  // Types only named as parents are types too.
  std::vector<std::string> more;
  for (const auto& [type, parents] : parents_) {
    for (const std::string& p : parents) {
      if (!parents_.count(p) && p != "object") more.push_back(p);
    }
  }
  for (const std::string& p : more) {
    if (!parents_.count(p)) {
      types_.push_back(p);
      parents_[p];
    }
  }
}

bool TypeTree::has(const std::string& type) const {
  return type == "object" || parents_.count(type) > 0;
}

bool TypeTree::is_subtype(const std::string& type, const std::string& ancestor) const {
  if (type == ancestor || ancestor == "object") return true;
  std::vector<std::string> work{type};
  std::set<std::string> seen;
  while (!work.empty()) {
    const std::string t = work.back();
    work.pop_back();
    if (!seen.insert(t).second) continue;
    if (t == ancestor) return true;
    if (const auto it = parents_.find(t); it != parents_.end()) {
      work.insert(work.end(), it->second.begin(), it->second.end());
    }
  }
  return false;
}

std::vector<std::string> TypeTree::lineage(const std::string& type) const {
  std::vector<std::string> out;
  for (std::string t = type; !t.empty() && t != "object";) {
    if (std::find(out.begin(), out.end(), t) != out.end()) break;  // a cycle: the parser's job
    out.push_back(t);
    const auto it = parents_.find(t);
    t = it == parents_.end() || it->second.empty() ? std::string() : it->second.front();
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<std::string> TypeTree::subtypes_of(const std::vector<std::string>& roots) const {
  std::vector<std::string> out;
  for (const std::string& t : types_) {
    for (const std::string& root : roots) {
      if (is_subtype(t, root)) {
        out.push_back(t);
        break;
      }
    }
  }
  return out;
}

std::vector<Placeholder> make_placeholders(
    const std::vector<std::pair<std::string, int>>& count_by_type) {
  std::vector<Placeholder> out;
  for (const auto& [type, count] : count_by_type) {
    for (int k = 1; k <= count; ++k) out.push_back({fmt::format("{}_{}", type, k), type});
  }
  return out;
}

std::string expand_template(const std::string& text, const std::string& name) {
  std::string out;
  const std::string key = "{name}";
  std::size_t from = 0;
  for (std::size_t at; (at = text.find(key, from)) != std::string::npos; from = at + key.size()) {
    out += text.substr(from, at - from) + name;
  }
  return out + text.substr(from);
}

PlaceholderText placeholder_text(const PlaceholderSet& set, const TypeTree& types,
                                 const std::set<std::string>& declared) {
  PlaceholderText out;
  // Objects grouped by type, in the set's order: "mobile_1 mobile_2 - mobile manipulator_1 - ..."
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> names;
  for (const Placeholder& p : set.robots) {
    if (declared.count(lower(p.name))) continue;
    if (!names.count(p.type)) order.push_back(p.type);
    names[p.type].push_back(p.name);
    for (const std::string& t : types.lineage(p.type)) {
      if (const auto it = set.init.find(t); it != set.init.end()) {
        out.init += (out.init.empty() ? "" : " ") + expand_template(it->second, p.name);
      }
    }
  }
  for (const std::string& type : order) {
    out.objects +=
        fmt::format("{}{} - {}", out.objects.empty() ? "" : " ", fmt::join(names[type], " "), type);
  }
  return out;
}

std::string add_to_problem(const std::string& problem, const PlaceholderText& text) {
  if (text.empty()) return problem;
  std::size_t init_end = 0;
  const std::size_t init = find_section(problem, ":init", &init_end);
  if (init == std::string::npos) return problem;
  std::size_t objects_end = 0;
  const std::size_t objects = find_section(problem, ":objects", &objects_end);
  std::vector<std::pair<std::size_t, std::string>> inserts;
  if (!text.init.empty()) inserts.emplace_back(init_end, " " + text.init);
  if (!text.objects.empty()) {
    if (objects == std::string::npos) {
      inserts.emplace_back(init, "(:objects " + text.objects + ") ");
    } else {
      inserts.emplace_back(objects_end, " " + text.objects);
    }
  }
  // The later position first, so that the earlier one stays valid.
  std::sort(inserts.begin(), inserts.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out = problem;
  for (const auto& [at, added] : inserts) out.insert(at, added);
  return out;
}

std::set<std::string> declared_objects(const std::string& problem_text) {
  std::set<std::string> out;
  try {
    for (const std::string& name : planner::pddl::declared_objects(
             planner::pddl::parse_problem(problem_text, "problem"))) {
      out.insert(name);
    }
  } catch (const planner::InputError&) {
    // The planner reports it with its position.
  }
  return out;
}

}  // namespace fleetplan::dispatcher
