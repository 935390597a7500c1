#include "compare/json_compare.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace foldkit {

namespace {

using json = nlohmann::ordered_json;

std::string type_name(const json& j) {
  if (j.is_number()) return "number";
  return j.type_name();
}

std::string show(const json& j) {
  if (j.is_number_float()) {
    char buf[40];
    const double v = j.get<double>();
    std::snprintf(buf, sizeof buf, "%.15g", v);
    if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  std::string s = j.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

bool is_identifier(const std::string& k) {
  if (k.empty() || std::isdigit(static_cast<unsigned char>(k[0]))) return false;
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// jq-style path of member `key` below `path` ("" = the root).
std::string member_path(const std::string& path, const std::string& key) {
  if (is_identifier(key)) return path + "." + key;
  return (path.empty() ? std::string(".") : path) + "[" + json(key).dump() + "]";
}

struct Walker {
  const Tolerance& tol;
  std::size_t max;
  const std::vector<std::string>& ignore;
  JsonComparison r;

  void add(const std::string& path, const std::string& msg) {
    ++r.differences;
    if (r.reports.size() < max) r.reports.push_back((path.empty() ? "." : path) + ": " + msg);
  }
  bool ignored(const std::string& path, const std::string& key) const {
    for (const auto& p : ignore) {
      if (p.empty()) continue;
      if (p[0] == '.' ? (path == p || path.rfind(p + ".", 0) == 0 || path.rfind(p + "[", 0) == 0)
                      : key == p)
        return true;
    }
    return false;
  }

  void walk(const json& a, const json& b, const std::string& path) {
    if (a.is_number() && b.is_number()) {
      bool same;
      if (a.is_number_integer() && b.is_number_integer() && !a.is_number_float() &&
          !b.is_number_float()) {
        // Exact for integers beyond 2^53, within tolerance otherwise.
        same = (a.is_number_unsigned() && b.is_number_unsigned())
                   ? a.get<std::uint64_t>() == b.get<std::uint64_t>() ||
                         tol.close(a.get<double>(), b.get<double>())
                   : a.get<std::int64_t>() == b.get<std::int64_t>() ||
                         tol.close(a.get<double>(), b.get<double>());
      } else {
        same = tol.close(a.get<double>(), b.get<double>());
      }
      if (!same) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "%.3g", a.get<double>() - b.get<double>());
        add(path, show(a) + " vs " + show(b) + " (diff " + buf + ")");
      }
      return;
    }
    if (type_name(a) != type_name(b)) {
      add(path, type_name(a) + " " + show(a) + " vs " + type_name(b) + " " + show(b));
      return;
    }
    if (a.is_object()) {
      for (auto it = a.begin(); it != a.end(); ++it) {
        const std::string p = member_path(path, it.key());
        if (ignored(p, it.key())) continue;
        auto jt = b.find(it.key());
        if (jt == b.end()) {
          add(p, "only in the first file");
          continue;
        }
        walk(it.value(), jt.value(), p);
      }
      for (auto jt = b.begin(); jt != b.end(); ++jt) {
        const std::string p = member_path(path, jt.key());
        if (!a.contains(jt.key()) && !ignored(p, jt.key())) add(p, "only in the second file");
      }
      return;
    }
    if (a.is_array()) {
      if (a.size() != b.size())
        add(path, "array of " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) +
                      " elements");
      const std::size_t n = std::min(a.size(), b.size());
      for (std::size_t i = 0; i < n; ++i) {
        const std::string p = (path.empty() ? "." : path) + "[" + std::to_string(i) + "]";
        if (!ignored(p, "")) walk(a[i], b[i], p);
      }
      return;
    }
    if (a != b) add(path, show(a) + " vs " + show(b));
  }
};

}  // namespace

JsonComparison json_compare(const json& a, const json& b, const Tolerance& tol,
                            std::size_t max_reports, const std::vector<std::string>& ignore) {
  Walker w{tol, max_reports, ignore, {}};
  w.walk(a, b, "");
  return w.r;
}

}  // namespace foldkit
