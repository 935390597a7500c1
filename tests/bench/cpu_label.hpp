// The CPU model name from /proc/cpuinfo, for the labels of the Google
// benchmarks (every figure names its machine). A header, not a .cpp: every
// tests/bench/*.cpp is a benchmark program of its own.
#pragma once
#include <cstdio>
#include <cstring>
#include <string>

inline std::string cpu_model_name() {
  std::string model = "unknown CPU";
  if (FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f))
      if (std::strncmp(line, "model name", 10) == 0) {
        const char* c = std::strchr(line, ':');
        model = c ? std::string(c + 2) : std::string(line);
        if (!model.empty() && model.back() == '\n') model.pop_back();
        break;
      }
    std::fclose(f);
  }
  return model;
}
