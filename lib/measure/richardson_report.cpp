// Ladder text in, JSON / TSV out (richardson_report.hpp).
#include "measure/richardson_report.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/format_number.hpp"

namespace foldkit {

namespace {
// Whole-token number; false when the token is not exactly one number.
bool parse_double(const std::string& token, double* out) {
  const char* b = token.data();
  const char* e = b + token.size();
  auto [ptr, ec] = std::from_chars(b, e, *out);
  return ec == std::errc() && ptr == e;
}

nlohmann::ordered_json number_or_null(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}
}  // namespace

std::vector<LadderPoint> ladder_from_text(const std::string& text, const std::string& source,
                                          LadderSize size) {
  std::vector<LadderPoint> out;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string where = source + ":" + std::to_string(lineno);
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    std::istringstream cells(line);
    std::vector<std::string> tok;
    for (std::string t; cells >> t;) tok.push_back(t);
    double a = 0, v = 0;
    if (tok.size() != 2 || !parse_double(tok[0], &a) || !parse_double(tok[1], &v))
      throw Error(where + ": expected two numbers (size and value), got '" + line + "'");
    if (!std::isfinite(v)) throw Error(where + ": value " + tok[1] + " is not finite");
    double h = a;
    if (size == LadderSize::Count3d) {
      if (!(a >= 1) || !std::isfinite(a))
        throw Error(where + ": cell count " + tok[0] + " is not a number >= 1");
      h = std::cbrt(1.0 / a);
    } else if (!(a > 0) || !std::isfinite(a)) {
      throw Error(where + ": mesh size " + tok[0] + " is not a positive number");
    }
    out.push_back({h, v});
  }
  if (out.size() < 3)
    throw Error(source + ": need at least 3 meshes, got " + std::to_string(out.size()));
  return out;
}

nlohmann::ordered_json richardson_json(const std::vector<LadderPoint>& points,
                                       const std::vector<RichardsonTriple>& triples) {
  nlohmann::ordered_json j;
  j["points"] = nlohmann::ordered_json::array();
  for (const LadderPoint& p : points) j["points"].push_back({{"h", p.h}, {"value", p.value}});
  j["triples"] = nlohmann::ordered_json::array();
  for (const RichardsonTriple& t : triples) {
    nlohmann::ordered_json x;
    x["h_fine"] = t.fine.h;
    x["h_mid"] = t.mid.h;
    x["h_coarse"] = t.coarse.h;
    x["value_fine"] = t.fine.value;
    x["value_mid"] = t.mid.value;
    x["value_coarse"] = t.coarse.value;
    x["r21"] = t.r21;
    x["r32"] = t.r32;
    x["status"] = t.status;
    x["order"] = number_or_null(t.order);
    x["extrapolated"] = number_or_null(t.extrapolated);
    x["rel_change"] = number_or_null(t.rel_change);
    x["rel_error_extrapolated"] = number_or_null(t.rel_error_extrapolated);
    x["gci_fine"] = number_or_null(t.gci_fine);
    x["iterations"] = t.iterations;
    j["triples"].push_back(x);
  }
  if (!triples.empty()) {
    j["finest"] = j["triples"].back();
    j["change_finest"] = number_or_null(triples.back().rel_change);
  }
  return j;
}

std::string richardson_tsv(const std::vector<RichardsonTriple>& triples) {
  std::string s =
      "h_fine\th_mid\th_coarse\tvalue_fine\tvalue_mid\tvalue_coarse\tstatus\torder\t"
      "extrapolated\trel_change\tgci_fine\n";
  auto n = [](double v) { return std::isfinite(v) ? format_number(v, "%.10g") : "nan"; };
  for (const RichardsonTriple& t : triples)
    s += n(t.fine.h) + "\t" + n(t.mid.h) + "\t" + n(t.coarse.h) + "\t" + n(t.fine.value) + "\t" +
         n(t.mid.value) + "\t" + n(t.coarse.value) + "\t" + t.status + "\t" + n(t.order) + "\t" +
         n(t.extrapolated) + "\t" + n(t.rel_change) + "\t" + n(t.gci_fine) + "\n";
  return s;
}

}  // namespace foldkit
