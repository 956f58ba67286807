#include "pantopt/app/report_gnuplot.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"

extern char** environ;

namespace pantopt::app {
namespace {

namespace fs = std::filesystem;

constexpr double kGnuplotTimeoutS = 120.0;

bool is_executable(const fs::path& path) {
  return ::access(path.c_str(), X_OK) == 0 && fs::is_regular_file(path);
}

std::string find_gnuplot() {
  if (const char* given = std::getenv("PANTOPT_GNUPLOT"); given && *given) {
    if (!is_executable(given))
      throw Error(std::string("$PANTOPT_GNUPLOT '") + given + "' is not an executable program");
    return given;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "gnuplot";
    if (is_executable(candidate)) return candidate.string();
  }
  throw Error(
      "gnuplot was not found on PATH: `pantopt report` draws its plots with gnuplot; install it "
      "(Debian: apt-get install gnuplot-nox) or name the program in $PANTOPT_GNUPLOT");
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw Error("cannot write " + path.string());
}

// Runs argv without a shell; returns its wait status, or throws when it cannot start or takes
// longer than kGnuplotTimeoutS.
int run_program(const std::vector<std::string>& argv, const fs::path& stdout_path,
                const fs::path& stderr_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw Error("cannot start " + argv[0] + ": " + std::strerror(spawned));
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (done < 0 && errno != EINTR) throw Error("cannot wait for " + argv[0]);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    if (elapsed.count() > kGnuplotTimeoutS) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      throw Error(argv[0] + " did not finish a plot within " +
                  std::to_string(static_cast<int>(kGnuplotTimeoutS)) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// Every id='X' / id="X", href='#X' and url(#X) in the SVG becomes PREFIX-X.
std::string prefix_ids(std::string svg, const std::string& prefix) {
  const std::vector<std::pair<std::string, std::string>> patterns = {
      {"id='", "id='" + prefix + "-"},
      {"id=\"", "id=\"" + prefix + "-"},
      {"href='#", "href='#" + prefix + "-"},
      {"href=\"#", "href=\"#" + prefix + "-"},
      {"url(#", "url(#" + prefix + "-"}};
  for (const auto& [from, to] : patterns) {
    std::string out;
    std::size_t at = 0;
    for (std::size_t hit; (hit = svg.find(from, at)) != std::string::npos; at = hit + from.size())
      out += svg.substr(at, hit - at) + to;
    out += svg.substr(at);
    svg = std::move(out);
  }
  return svg;
}

}  // namespace

std::string gnuplot_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

Gnuplot::Gnuplot() : program_(find_gnuplot()) {
  std::string pattern = (fs::temp_directory_path() / "pantopt-report-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw Error("cannot create a temporary folder for the plots");
  dir_ = pattern;
}

Gnuplot::~Gnuplot() {
  std::error_code ignored;
  fs::remove_all(dir_, ignored);
}

std::string Gnuplot::svg(const GnuplotPlot& plot) {
  const fs::path dir = fs::path(dir_) / plot.id;
  fs::create_directories(dir);
  for (const auto& [name, contents] : plot.data) {
    if (name.find('/') != std::string::npos) throw Error("plot data file name '" + name + "'");
    write_file(dir / name, contents);
  }
  const fs::path output = dir / "plot.svg";
  std::ostringstream script;
  script << "cd " << gnuplot_quoted(dir.string()) << "\n"
         << "set terminal svg size " << plot.width_px << "," << plot.height_px
         << " dynamic enhanced font \"sans,12\" background \"white\"\n"
         << "set output " << gnuplot_quoted(output.string()) << "\n"
         << plot.script << "\nunset output\n";
  write_file(dir / "plot.gp", script.str());
  const int status =
      run_program({program_, (dir / "plot.gp").string()}, dir / "stdout.txt", dir / "stderr.txt");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string message = read_input_file(dir / "stderr.txt", "gnuplot's standard error");
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
      message.pop_back();
    throw Error("gnuplot (" + program_ + ") failed on the plot '" + plot.id + "': " + message);
  }
  // A script that plots nothing leaves no file at all: the same failure as a file without an SVG.
  std::error_code missing;
  const std::string svg =
      fs::exists(output, missing) ? read_input_file(output, "gnuplot's SVG file") : std::string();
  const auto start = svg.find("<svg");
  if (start == std::string::npos)
    throw Error("gnuplot (" + program_ + ") wrote no SVG for the plot '" + plot.id + "'");
  return prefix_ids(svg.substr(start), plot.id);
}

}  // namespace pantopt::app
