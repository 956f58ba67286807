// `pantopt report`: the HTML report of a campaign, rendered by headless Chromium (Debian's
// `chromium`, installed by scripts/setup.sh, as gnuplot-nox is): every plot is there with its
// data, the console shows no error, the page fetches nothing; a campaign with failed evaluations
// shows them in the plots and in the evaluations table; a missing gnuplot is a clear error.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "support/campaign_workspace.hpp"
#include "support/paper_campaign.hpp"

extern char** environ;

namespace pantopt::test_support {
namespace {

using nlohmann::json;

struct ProgramResult {
  int exit_status = -1;
  std::string out;
  std::string err;
  double seconds = 0.0;
};

// Runs argv (argv[0] an absolute path or a name looked up on PATH) in `dir` without a shell,
// with `env` added to or replacing this process's environment.
ProgramResult run_program(const TempDir& dir, const std::vector<std::string>& argv,
                          const std::map<std::string, std::string>& env = {}) {
  const std::string out_file = dir.file(".prog-out"), err_file = dir.file(".prog-err");
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    if (!env.count(entry.substr(0, entry.find('=')))) env_text.push_back(entry);
  }
  for (const auto& [key, value] : env) env_text.push_back(key + "=" + value);
  std::vector<std::string> args_text = argv;
  std::vector<char*> args, envp;
  for (auto& a : args_text) args.push_back(a.data());
  args.push_back(nullptr);
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0 || ::chdir(dir.path().c_str()) != 0 || ::dup2(in, 0) < 0 ||
        ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0)
      ::_exit(127);
    ::execvpe(args[0], args.data(), envp.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) throw std::runtime_error("waitpid failed");
  ProgramResult result;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out_file);
  result.err = read_text(err_file);
  return result;
}

// Headless Chromium without network: a proxy that does not exist for every URL and no DNS, so any
// fetch the page tried would fail (and log a console error).
std::vector<std::string> chromium(const TempDir& dir, std::vector<std::string> args) {
  std::vector<std::string> argv = {"chromium",
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--disable-dev-shm-usage",
                                   "--no-first-run",
                                   "--enable-logging=stderr",
                                   "--v=0",
                                   "--proxy-server=127.0.0.1:9",
                                   "--proxy-bypass-list=<-loopback>",
                                   "--host-resolver-rules=MAP * ~NOTFOUND",
                                   "--user-data-dir=" + dir.file("chromium-profile")};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

std::vector<std::string> console_lines(const std::string& err) {
  std::vector<std::string> lines;
  for (const auto& line : split_lines(err))
    if (line.find(":CONSOLE:") != std::string::npos) lines.push_back(line);
  return lines;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The element <figure ... id="ID" ...>...</figure> of the dumped DOM, empty when there is none.
std::string figure(const std::string& dom, const std::string& id) {
  const auto at = dom.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const auto start = dom.rfind("<figure", at);
  const auto end = dom.find("</figure>", at);
  if (start == std::string::npos || end == std::string::npos) return "";
  return dom.substr(start, end - start);
}

// A plot is there with data: an SVG whose gnuplot series groups are as many as the figure says
// (data-series), each drawing something.
void expect_plot_with_data(const std::string& dom, const std::string& id) {
  const std::string fig = figure(dom, id);
  ASSERT_FALSE(fig.empty()) << "no figure " << id;
  EXPECT_NE(fig.find("<svg"), std::string::npos) << id;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(fig, m, std::regex("data-series=\"(\\d+)\""))) << id;
  const int series = std::stoi(m[1]);
  EXPECT_GE(series, 2) << id;
  // A series is drawn as a group: with a title, its key sample plus its data (2 or more
  // paths, subpaths or point symbols: a line's key sample and data are one path of two or more
  // subpaths, "M... L... M... L..."); without one (labels), its texts.
  for (int k = 1; k <= series; ++k) {
    const std::string group = "id=\"" + id + "-gnuplot_plot_" + std::to_string(k) + "\"";
    const auto at = fig.find(group);
    ASSERT_NE(at, std::string::npos) << id << ": series " << k << " not drawn";
    const auto next = fig.find("-gnuplot_plot_", at + group.size());
    const std::string body = fig.substr(at, next == std::string::npos ? next : next - at);
    const std::size_t drawn =
        count(body, "<path") + count(body, " M") + count(body, "<use") + count(body, "<polygon");
    const bool titled = body.find("<title>gnuplot_plot_") == std::string::npos;  // notitle
    EXPECT_TRUE(titled ? drawn >= 2 : count(body, "<text") >= 1)
        << id << ": series " << k << " is empty:\n"
        << body;
  }
  EXPECT_NE(fig.find("<figcaption>"), std::string::npos) << id;
}

// The report fetches nothing: no script, stylesheet, image or font from a file or the network;
// the only references are in-page (#id).
void expect_self_contained(const std::string& html) {
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("url(http"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  const std::regex href("href=[\"']([^\"']*)[\"']");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), href); it != std::sregex_iterator();
       ++it)
    EXPECT_EQ((*it)[1].str().substr(0, 1), "#") << (*it)[0].str();
}

struct Rendered {
  std::string html;
  std::string dom;
  double report_seconds = 0.0;
  double dom_seconds = 0.0;
  double screenshot_seconds = 0.0;
};

// `pantopt report`, then Chromium's DOM dump and a 1280 px screenshot, with no console message.
Rendered render(CliWorkspace& work, const std::string& store) {
  Rendered r;
  const auto start = std::chrono::steady_clock::now();
  const CliResult report = work.run({"report", "--store", store, "--out", "report.html"});
  r.report_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(report.exit_status, 0) << report.err;
  EXPECT_NE(report.out.find("written to report.html"), std::string::npos) << report.out;
  r.html = read_text(work.file("report.html"));
  const std::string url = "file://" + work.file("report.html");

  const ProgramResult dom = run_program(work, chromium(work, {"--dump-dom", url}));
  EXPECT_EQ(dom.exit_status, 0) << dom.err;
  EXPECT_TRUE(console_lines(dom.err).empty()) << dom.err;
  r.dom = dom.out;
  r.dom_seconds = dom.seconds;

  const ProgramResult shot =
      run_program(work, chromium(work, {"--screenshot=" + work.file("report.png"),
                                        "--window-size=1280,800", "--hide-scrollbars", url}));
  EXPECT_EQ(shot.exit_status, 0) << shot.err;
  EXPECT_TRUE(console_lines(shot.err).empty()) << shot.err;
  const std::string png = read_text(work.file("report.png"));
  EXPECT_GT(png.size(), 10000u);
  EXPECT_EQ(png.substr(0, 4), "\x89PNG");
  r.screenshot_seconds = shot.seconds;
  std::cout << "report " << r.report_seconds << " s, DOM " << r.dom_seconds << " s, screenshot "
            << r.screenshot_seconds << " s, " << r.html.size() << " bytes\n";
  return r;
}

// Rows of the dumped evaluations table with class `cls`.
std::vector<std::string> table_rows(const std::string& dom, const std::string& cls) {
  const auto start = dom.find("id=\"table-evaluations\"");
  const auto end = dom.find("</table>", start);
  const std::string table = dom.substr(start, end - start);
  std::vector<std::string> rows;
  const std::string head = "<tr class=\"" + cls + "\">";
  for (auto at = table.find(head); at != std::string::npos; at = table.find(head, at + 1))
    rows.push_back(table.substr(at, table.find("</tr>", at) - at));
  return rows;
}

TEST(Report, PaperCampaignRendersInHeadlessChromiumWithEveryPlotAndNoConsoleError) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  const json run = run_json(work, "paper-350.toml");
  ASSERT_TRUE(run.is_object());
  const int evaluations = run.at("evaluations").get<int>();

  const Rendered r = render(work, "paper-350.db");
  expect_self_contained(r.html);
  EXPECT_LT(r.report_seconds, 30.0);
  for (const char* id : {"plot-uplift-downstream-350", "plot-uplift-upstream-350",
                         "plot-mismatch-350", "plot-convergence", "plot-loo-350"})
    expect_plot_with_data(r.dom, id);
  // Each evaluated point is drawn: pt 7 (gnuplot's gpPt6) once per point plus once in the key.
  for (const char* d : {"downstream", "upstream"}) {
    const std::string fig = figure(r.dom, std::string("plot-uplift-") + d + "-350");
    EXPECT_EQ(count(fig, "#plot-uplift-" + std::string(d) + "-350-gpPt6\""),
              static_cast<std::size_t>(evaluations / 2 + 1))
        << d;
    EXPECT_NE(fig.find("verification point"), std::string::npos) << d;
    EXPECT_NE(fig.find("window - static uplift (30 to 100 N)"), std::string::npos) << d;
    // The mean line reuses the band's data file: drawn too, in the key (and data-series).
    EXPECT_NE(fig.find("<title>surrogate mean</title>"), std::string::npos) << d;
  }
  EXPECT_NE(figure(r.dom, "plot-mismatch-350").find("<title>mean of D</title>"), std::string::npos);
  // The answer and the tables.
  EXPECT_NE(r.dom.find("verified</span> at the evaluated angle"), std::string::npos);
  EXPECT_EQ(table_rows(r.dom, "ok").size(), static_cast<std::size_t>(evaluations));
  EXPECT_TRUE(table_rows(r.dom, "failed").empty());
  for (const char* id : {"table-settings", "table-fits", "table-solver"})
    EXPECT_NE(r.dom.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(r.dom.find("Solve_Succeeded"), std::string::npos);
  EXPECT_NE(r.dom.find("length_scale"), std::string::npos);
  // Convergence: one step after the design (6 evaluations) and one per further pair.
  const std::string convergence = figure(r.dom, "plot-convergence");
  EXPECT_NE(convergence.find("after the initial design (6 evaluations)"), std::string::npos);

  // Read-only: the store is byte for byte the same after a second report.
  const std::string before = read_text(work.file("paper-350.db"));
  ASSERT_EQ(work.run({"report", "--store", "paper-350.db", "--out", "again.html"}).exit_status, 0);
  EXPECT_EQ(read_text(work.file("paper-350.db")), before);
}

// Fails at 17 deg in both directions (exit 1), at 0 deg upstream (no JSON) and at 8 deg
// downstream (exit 2), as failing_pipeline_test.cpp does (without its timeout, which a loaded
// machine could hit elsewhere).
const char* const kFailingHook =
    "if angle == 17:\n"
    "    sys.stderr.write('solver diverged\\n')\n"
    "    sys.exit(1)\n"
    "if angle == 0 and direction == 'up':\n"
    "    print('hello')\n"
    "    sys.exit(0)\n"
    "if angle == 8 and direction == 'down':\n"
    "    sys.stderr.write('mesh failed\\n')\n"
    "    sys.exit(2)\n";

TEST(Report, FailedEvaluationsShowInTheUpliftPlotsAndTheTableWithTheirReasons) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(kFailingHook));
  CampaignText campaign;
  campaign.design_angles_deg = "[-17, -10, 0, 4, 8, 12, 17]";
  work.write("truth.toml", campaign.text());
  const json run = run_json(work, "truth.toml");
  ASSERT_TRUE(run.is_object());
  ASSERT_EQ(run.at("failed_count").get<int>(), 4);

  const Rendered r = render(work, "truth.db");
  expect_self_contained(r.html);
  for (const char* id : {"plot-uplift-downstream-350", "plot-uplift-upstream-350",
                         "plot-mismatch-350", "plot-convergence", "plot-loo-350"})
    expect_plot_with_data(r.dom, id);

  // The table: four failed rows, labelled F1..F4 in row order, each with its reason.
  const auto failed = table_rows(r.dom, "failed");
  ASSERT_EQ(failed.size(), 4u);
  const std::map<std::string, std::string> reasons{
      {"downstream 17", "exit code 1: solver diverged"},
      {"upstream 17", "exit code 1: solver diverged"},
      {"upstream 0", "no JSON object on stdout (last line: 'hello')"},
      {"downstream 8", "exit code 2: mesh failed"}};
  std::map<std::string, std::string> label_of;  // "downstream 17" -> "F2"
  for (const auto& row : failed) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        row, m, std::regex("<td>(F\\d)</td><td class=\"num\">(-?[0-9.]+)</td><td>(\\w+)</td>")))
        << row;
    const std::string key = m[3].str() + " " + std::to_string(std::stoi(m[2].str()));
    ASSERT_EQ(reasons.count(key), 1u) << key;
    EXPECT_NE(row.find(reasons.at(key)), std::string::npos) << row;
    EXPECT_NE(row.find("truth.work/"), std::string::npos) << "run directory: " << row;
    label_of[key] = m[1];
  }
  ASSERT_EQ(label_of.size(), 4u);

  // The plots: a red cross per failed point of that direction (gnuplot's pt 2 is gpPt1, plus
  // one in the key), its label drawn, its reason in the caption.
  for (const char* d : {"downstream", "upstream"}) {
    const std::string fig = figure(r.dom, std::string("plot-uplift-") + d + "-350");
    EXPECT_EQ(count(fig, "#plot-uplift-" + std::string(d) + "-350-gpPt1\""), 3u) << d;
    const auto caption = fig.substr(fig.find("<figcaption>"));
    for (const auto& [key, label] : label_of) {
      if (key.rfind(d, 0) != 0) continue;
      EXPECT_NE(fig.find("<tspan font-family=\"sans\">" + label + "</tspan>"), std::string::npos)
          << d << " " << label;
      EXPECT_NE(caption.find("<b>" + label + "</b>"), std::string::npos) << caption;
      EXPECT_NE(caption.find(reasons.at(key)), std::string::npos) << caption;
    }
  }
  EXPECT_NE(r.dom.find("<span class=\"bad\">4 failed</span>"), std::string::npos);
}

TEST(Report, ACampaignOverSpeedsShowsTheAngleAndTheWindowOverSpeed) {
  CliWorkspace work;
  work.write("two.toml", paper_campaign("two", "speed_kmh = [300, 380]"));
  ASSERT_TRUE(run_json(work, "two.toml").is_object());
  const CliResult report = work.run({"report", "--store", "two.db", "--out", "report.html"});
  ASSERT_EQ(report.exit_status, 0) << report.err;
  const std::string html = read_text(work.file("report.html"));
  expect_self_contained(html);
  for (const char* id :
       {"plot-uplift-downstream-300", "plot-uplift-upstream-380", "plot-mismatch-300",
        "plot-mismatch-380", "plot-convergence", "plot-speed-angle", "plot-speed-window"})
    expect_plot_with_data(html, id);
  // Both campaign speeds on the angle plot (pt 7 per campaign speed, plus the key).
  EXPECT_EQ(count(figure(html, "plot-speed-angle"), "#plot-speed-angle-gpPt6'"), 3u);
  // The series that draw other columns of a file an earlier series wrote are drawn too.
  EXPECT_NE(figure(html, "plot-speed-angle").find("<title>x*</title>"), std::string::npos);
  for (const char* key : {"static uplift", "contact at x*, upstream"})
    EXPECT_NE(figure(html, "plot-speed-window").find("<title>" + std::string(key) + "</title>"),
              std::string::npos)
        << key;
}

TEST(Report, MissingGnuplotStoreOrCampaignAreClearErrors) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("s.db").exit_status, 0);
  const std::string exe = PANTOPT_EXE;
  const ProgramResult missing =
      run_program(work, {exe, "report", "--store", "s.db", "--out", "r.html"},
                  {{"PATH", work.path()}, {"PANTOPT_GNUPLOT", ""}});
  EXPECT_EQ(missing.exit_status, 1);
  EXPECT_NE(missing.err.find("gnuplot was not found on PATH"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("apt-get install gnuplot-nox"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(work.file("r.html")));

  // A gnuplot that exits 0 and writes no file: named as such, not by its temporary file's path.
  const std::string quiet = work.write("quiet-gnuplot", "#!/bin/sh\nexit 0\n");
  std::filesystem::permissions(quiet, std::filesystem::perms::owner_all);
  const ProgramResult no_svg = run_program(
      work, {exe, "report", "--store", "s.db", "--out", "r.html"}, {{"PANTOPT_GNUPLOT", quiet}});
  EXPECT_EQ(no_svg.exit_status, 1);
  EXPECT_NE(no_svg.err.find("gnuplot (" + quiet + ") wrote no SVG for the plot '"),
            std::string::npos)
      << no_svg.err;
  EXPECT_FALSE(std::filesystem::exists(work.file("r.html")));

  const CliResult no_store = work.run({"report", "--store", "none.db", "--out", "r.html"});
  EXPECT_EQ(no_store.exit_status, 1);
  EXPECT_NE(no_store.err.find("'none.db' does not exist"), std::string::npos) << no_store.err;
  const CliResult no_campaign =
      work.run({"report", "--store", "s.db", "--campaign", "nope", "--out", "r.html"});
  EXPECT_EQ(no_campaign.exit_status, 1);
  EXPECT_NE(no_campaign.err.find("no campaign 'nope'"), std::string::npos) << no_campaign.err;

  // An imported table (no campaign file) reports with the paper's defaults.
  const CliResult imported = work.run({"report", "--store", "s.db", "--out", "r.html"});
  EXPECT_EQ(imported.exit_status, 0) << imported.err;
  expect_plot_with_data(read_text(work.file("r.html")), "plot-uplift-upstream-350");
}

}  // namespace
}  // namespace pantopt::test_support
