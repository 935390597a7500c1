#include "render/gnuplot_chart.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

extern char** environ;

namespace foldkit {

namespace {
std::string find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::istringstream in(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(in, dir, ':')) {
    if (dir.empty()) continue;
    const std::string p = dir + "/gnuplot";
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

// gnuplot single-quoted string: only the quote itself needs doubling.
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

struct TempDir {
  std::string path;
  TempDir() {
    const char* t = std::getenv("TMPDIR");
    std::string templ = std::string(t && *t ? t : "/tmp") + "/foldkit-chart-XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) throw Error("cannot create a temporary folder in " + templ);
    path = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                          "#ff7f0e", "#17becf", "#8c564b", "#7f7f7f"};
}  // namespace

bool gnuplot_available() {
  return !find_gnuplot().empty();
}

void gnuplot_chart(const Chart& chart, const std::string& png_path) {
  with_context("drawing chart " + png_path, [&] {
    if (chart.series.empty()) throw Error("nothing to plot");
    for (const ChartSeries& s : chart.series) {
      if (s.x.empty() || s.x.size() != s.y.size())
        throw Error("series '" + s.title + "' has " + std::to_string(s.x.size()) + " x and " +
                    std::to_string(s.y.size()) + " y values");
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
          throw Error("series '" + s.title + "' has a non-finite value at " + std::to_string(i));
    }
    const std::string exe = find_gnuplot();
    if (exe.empty())
      throw Error("gnuplot is not on PATH (install it, e.g. apt-get install gnuplot-nox)");
    TempDir tmp;
    std::ostringstream gp;
    gp.precision(17);
    gp << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
       << "  set terminal pngcairo size " << chart.width << "," << chart.height
       << " enhanced font 'Sans,11'\n"
       << "} else {\n  set terminal png size " << chart.width << "," << chart.height << "\n}\n"
       << "set output " << quote(tmp.path + "/chart.png") << "\n"
       << "set title " << quote(chart.title) << " noenhanced\n"
       << "set xlabel " << quote(chart.xlabel) << " noenhanced\n"
       << "set ylabel " << quote(chart.ylabel) << " noenhanced\n"
       << "set key top left box opaque noenhanced\nset grid\n";
    gp << "plot ";
    for (std::size_t i = 0; i < chart.series.size(); ++i) {
      const ChartSeries& s = chart.series[i];
      const std::string dat = tmp.path + "/s" + std::to_string(i) + ".dat";
      std::ofstream out(dat);
      out.precision(17);
      for (std::size_t k = 0; k < s.x.size(); ++k) out << s.x[k] << " " << s.y[k] << "\n";
      if (!out) throw Error("cannot write " + dat);
      const char* colour = kPalette[static_cast<std::size_t>(std::abs(s.colour)) % 8];
      gp << (i ? ", \\\n     " : "") << quote(dat) << " using 1:2 "
         << (s.style == ChartSeries::Style::Points ? "with points pt 7 ps 1.2" : "with lines lw 2")
         << " lc rgb '" << colour << "' title " << quote(s.title);
    }
    gp << "\n";
    const std::string script = tmp.path + "/chart.gp", log = tmp.path + "/gnuplot.log";
    {
      std::ofstream out(script);
      out << gp.str();
      if (!out) throw Error("cannot write " + script);
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> argv = {const_cast<char*>(exe.c_str()), const_cast<char*>(script.c_str()),
                               nullptr};
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw Error("cannot run " + exe + ": " + std::strerror(rc));
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
      if (errno != EINTR) throw Error("waiting for gnuplot failed");
    std::string messages;
    {
      std::ifstream in(log);
      std::ostringstream s;
      s << in.rdbuf();
      messages = s.str();
    }
    struct stat st;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                    ::stat((tmp.path + "/chart.png").c_str(), &st) == 0 && st.st_size > 0;
    if (!ok)
      throw Error("gnuplot failed" +
                  (WIFEXITED(status) ? " (exit " + std::to_string(WEXITSTATUS(status)) + ")"
                                     : std::string(" (killed by a signal)")) +
                  (messages.empty() ? std::string() : ": " + messages));
    write_file_atomic(png_path, read_file(tmp.path + "/chart.png"));
  });
}

}  // namespace foldkit
