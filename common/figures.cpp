#include "whipple/common/figures.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <string_view>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/csv.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/common/number_text.hpp"

extern char** environ;

namespace whipple {
namespace {

/// Runs `argv` (argv[0] looked up on PATH unless it holds a '/') and waits; the exit status,
/// or -1 when it could not be started. `quiet`
/// sends the program's output to /dev/null.
int run_program(std::vector<std::string> argv, bool quiet = false) {
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid{};
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::vector<std::filesystem::path> programs_on_path(std::string_view name) {
  std::vector<std::filesystem::path> found;
  const char* path = std::getenv("PATH");
  std::string_view folders = path != nullptr ? path : "";
  while (!folders.empty()) {
    const std::size_t colon = folders.find(':');
    const std::filesystem::path candidate = std::filesystem::path(folders.substr(0, colon)) / name;
    folders.remove_prefix(colon == std::string_view::npos ? folders.size() : colon + 1);
    if (::access(candidate.c_str(), X_OK) == 0) found.push_back(candidate);
  }
  return found;
}

std::filesystem::path find_python(const std::filesystem::path& given) {
  if (!given.empty()) return given;
  if (const char* chosen = std::getenv("WHIPPLE_PYTHON"); chosen != nullptr && *chosen != '\0') return chosen;
  for (const std::filesystem::path& candidate : programs_on_path("python3"))
    if (run_program({candidate.string(), "-c", "import matplotlib, numpy"}, true) == 0) return candidate;
  throw OutputError(
      "no Python to draw the figures: no python3 on PATH imports matplotlib and numpy; "
      "give --python or set WHIPPLE_PYTHON");
}

std::string csv_text(const CsvTable& table) {
  std::string text;
  for (std::size_t j = 0; j < table.header.size(); ++j) {
    if (j > 0) text += ',';
    text += table.header[j];
  }
  text += '\n';
  for (const std::vector<double>& row : table.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (j > 0) text += ',';
      text += csv_number(row[j]);
    }
    text += '\n';
  }
  return text;
}

void write_csv(const std::filesystem::path& path, const CsvTable& table) {
  write_file_atomically(path, csv_text(table));
}

std::vector<std::string> draw_figures(const std::filesystem::path& directory, const std::vector<FigureSpec>& figures,
                                      const std::filesystem::path& python) {
  nlohmann::json jobs = nlohmann::json::array();
  for (const FigureSpec& f : figures) {
    jobs.push_back(
        {{"kind", f.kind}, {"stem", f.stem}, {"title", f.title}, {"csv", f.csv}, {"extensions", f.extensions}});
    if (!f.push.empty()) jobs.back()["push"] = f.push;
    if (!f.labels.empty()) jobs.back()["labels"] = f.labels;
    if (f.kind == "video") {
      jobs.back()["fps"] = f.fps;
      jobs.back()["size"] = {f.width, f.height};
    }
  }
  const std::filesystem::path job_file = directory / "figures.jobs.json";
  write_file_atomically(job_file, jobs.dump(2));
  const std::filesystem::path script = share_directory() / "plot_figures.py";
  const int status = run_program({python.string(), script.string(), job_file.string()});
  std::filesystem::remove(job_file);
  if (status != 0) throw OutputError(concat({"plot_figures.py failed (exit status ", std::to_string(status), ")"}));
  std::vector<std::string> written;
  for (const FigureSpec& f : figures) {
    for (const std::string& extension : f.extensions) {
      const std::string name = concat({f.stem, extension});
      if (!std::filesystem::exists(directory / name))
        throw OutputError(concat({"plot_figures.py did not write ", name}));
      written.push_back(name);
    }
  }
  return written;
}

}  // namespace whipple
