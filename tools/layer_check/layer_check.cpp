// layer_check.cpp — see layer_check.h.
#include "tools/layer_check/layer_check.h"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace sds::tools {
namespace {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ';'))
    if (!item.empty()) out.push_back(item);
  return out;
}

fs::path normal(const fs::path& p) { return p.lexically_normal(); }

bool inside(const fs::path& p, const fs::path& dir) {
  const auto rel = p.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

// Each target with every target it reaches through its links (itself included), and
// every link item (layer or not) in that closure.
std::set<std::string> closure(const Manifest& m, const std::string& name) {
  std::map<std::string, const LayerTarget*> by_name;
  for (const LayerTarget& t : m.targets) by_name[t.name] = &t;
  std::set<std::string> seen;
  std::vector<std::string> todo = {name};
  while (!todo.empty()) {
    const std::string n = todo.back();
    todo.pop_back();
    if (!seen.insert(n).second) continue;
    if (auto it = by_name.find(n); it != by_name.end())
      for (const std::string& l : it->second->links) todo.push_back(l);
  }
  return seen;
}

}  // namespace

Manifest read_manifest(const std::string& text, const std::string& name) {
  Manifest m;
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const auto sp = line.find(' ');
    const std::string key = line.substr(0, sp), value = sp == std::string::npos ? "" : line.substr(sp + 1);
    auto bad = [&](const std::string& why) { return std::runtime_error(name + ":" + std::to_string(n) + ": " + why); };
    if (key == "target") {
      if (value.empty()) throw bad("target needs a name");
      m.targets.push_back({value, {}, {}, {}, {}});
      continue;
    }
    if (m.targets.empty()) throw bad("'" + key + "' before the first target");
    LayerTarget& t = m.targets.back();
    if (key == "dir") t.dir = value;
    else if (key == "sources") t.sources = split_list(value);
    else if (key == "links") t.links = split_list(value);
    else if (key == "forbid") t.forbid = split_list(value);
    else throw bad("unknown key '" + key + "' (target, dir, sources, links, forbid)");
  }
  return m;
}

std::vector<LayerViolation> check_layers(const Manifest& m, const fs::path& root_in, const fs::path& build_in) {
  const fs::path root = normal(fs::absolute(root_in)), build = normal(fs::absolute(build_in));
  std::vector<LayerViolation> out;
  std::map<fs::path, std::string> owner;
  for (const LayerTarget& t : m.targets)
    for (const std::string& s : t.sources) {
      const fs::path p = normal(fs::path(s).is_absolute() ? fs::path(s) : t.dir / s);
      if (auto [it, fresh] = owner.emplace(p, t.name); !fresh && it->second != t.name)
        out.push_back({p.lexically_relative(root).string() + ": in two targets, " + it->second + " and " + t.name});
    }
  static const std::regex include_re(R"re(^\s*#\s*include\s*"([^"]+)")re");
  for (const LayerTarget& t : m.targets) {
    const std::set<std::string> reach = closure(m, t.name);
    for (const std::string& f : t.forbid)
      if (reach.count(f)) out.push_back({t.name + ": links " + f + " (through its links), which it must not"});
    for (const std::string& s : t.sources) {
      const fs::path file = normal(fs::path(s).is_absolute() ? fs::path(s) : t.dir / s);
      if (inside(file, build)) continue;  // generated
      std::ifstream in(file);
      if (!in) {
        out.push_back({file.lexically_relative(root).string() + ": listed by " + t.name + " but cannot be read"});
        continue;
      }
      int n = 0;
      for (std::string line; std::getline(in, line);) {
        ++n;
        std::smatch mt;
        if (!std::regex_search(line, mt, include_re)) continue;
        const std::string inc = mt[1];
        fs::path p = normal(root / inc);
        if (!fs::exists(p)) p = normal(file.parent_path() / inc);
        if (!fs::exists(p) || !inside(p, root) || inside(p, build)) continue;  // system or generated
        const std::string where = file.lexically_relative(root).string() + ":" + std::to_string(n) + ": ";
        auto it = owner.find(p);
        if (it == owner.end()) {
          out.push_back({where + t.name + " includes \"" + inc + "\", which no target lists"});
        } else if (!reach.count(it->second)) {
          out.push_back({where + t.name + " includes \"" + inc + "\" of " + it->second + ", which " + t.name +
                         " does not link"});
        }
      }
    }
  }
  return out;
}

}  // namespace sds::tools
