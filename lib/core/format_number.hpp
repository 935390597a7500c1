// A number as text with a printf format: the one place the tools' messages
// and summaries turn doubles into strings ("%.10g" for parameters, "%.3g"
// for estimates, "%.17g" for values that must round-trip).
#pragma once
#include <cstdio>
#include <string>

namespace foldkit {

inline std::string format_number(double v, const char* printf_format = "%.10g") {
  char b[64];
  std::snprintf(b, sizeof b, printf_format, v);
  return b;
}

}  // namespace foldkit
