#include "validation/figures.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "validation/atomic_file.hpp"
#include "validation/concat.hpp"

extern char** environ;

namespace whipple::validation {
namespace {

std::string csv_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

/// Runs `argv` and waits; the exit status, or -1 when it could not be started.
int run_program(std::vector<std::string> argv) {
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid{};
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void write_csv(const std::filesystem::path& path, const CsvTable& table) {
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
  write_file_atomically(path, text);
}

std::vector<std::string> draw_figures(const std::filesystem::path& directory,
                                      const std::vector<FigureSpec>& figures) {
  nlohmann::json jobs = nlohmann::json::array();
  for (const FigureSpec& f : figures) {
    jobs.push_back({{"kind", f.kind}, {"stem", f.stem}, {"title", f.title}, {"csv", f.csv}});
  }
  const std::filesystem::path job_file = directory / "figures.jobs.json";
  write_file_atomically(job_file, jobs.dump(2));
  // The plotting libraries are Debian's, for Debian's interpreter (dependencies.md).
  const int status = run_program({"/usr/bin/python3", WHIPPLE_PLOT_SCRIPT, job_file.string()});
  std::filesystem::remove(job_file);
  if (status != 0) throw OutputError(concat({"plot_figures.py failed (exit status ", std::to_string(status), ")"}));
  std::vector<std::string> written;
  for (const FigureSpec& f : figures) {
    for (const char* extension : {".png", ".svg"}) {
      const std::string name = concat({f.stem, extension});
      if (!std::filesystem::exists(directory / name)) throw OutputError(concat({"plot_figures.py did not write ", name}));
      written.push_back(name);
    }
  }
  return written;
}

}  // namespace whipple::validation
