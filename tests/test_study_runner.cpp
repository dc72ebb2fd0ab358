// A study run into its database: the same rows for any number of workers, a study killed
// by SIGKILL or stopped by its interrupt hook and resumed equal to one never interrupted, a
// finished study left alone, a changed study refused.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "study_rows_expect.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/study/study_runner.hpp"

namespace whipple::study {
namespace {

namespace fs = std::filesystem;

/// A folder of its own under the system's temporary folder, removed at the end.
class ScratchFolder {
 public:
  ScratchFolder()
      : path_(fs::temp_directory_path() /
              ("whipple-study-test-" + std::to_string(::getpid()) + "-" + std::to_string(std::random_device{}()))) {}
  ~ScratchFolder() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

/// 24 runs of 3 s and a boundary of 2 speeds on the benchmark bicycle: falls (lift-offs),
/// recoveries, weaves and a refused start (steer 1.6 rad, the front wheel crosswise) among them.
StudyDescription small_study() {
  StudyDescription description;
  description.bicycles = {benchmark_bicycle()};
  description.grid = {{StartQuantity::speed, {1.0, 3.0, 5.0, 7.0}},
                      {StartQuantity::lean_rate, {0.0, 0.5, 3.0}},
                      {StartQuantity::steer, {0.0, 1.6}}};
  description.boundary = BoundarySearch{StartQuantity::lean_rate, {4.6, 5.5}, 2.0, 0.05};
  description.max_duration = 3.0;
  return description;
}

StudyRunReport run_with(const StudyDescription& description, const fs::path& dir, int jobs, bool resume = false) {
  StudyRunOptions options;
  options.jobs = jobs;
  options.resume = resume;
  return run_study(description, dir, options);
}

TEST(StudyRunner, OneAndTwoWorkersGiveTheSameRows) {
  const ScratchFolder scratch;
  const StudyDescription description = small_study();
  const StudyRunReport one = run_with(description, scratch / "one", 1);
  const StudyRunReport two = run_with(description, scratch / "two", 2);
  EXPECT_EQ(one.done_now, 26);
  EXPECT_EQ(two.done_now, 26);
  EXPECT_EQ(one.outcomes, two.outcomes);
  EXPECT_EQ(one.outcomes[static_cast<std::size_t>(Outcome::failed)], 0);
  EXPECT_EQ(one.outcomes[static_cast<std::size_t>(Outcome::refused)], 12);  // every steer 1.6 start
  EXPECT_GT(one.outcomes[static_cast<std::size_t>(Outcome::recovered)], 0);
  EXPECT_GT(one.outcomes[static_cast<std::size_t>(Outcome::lifted)], 0);
  expect_same_rows(StudyDatabase::open(scratch / "one"), StudyDatabase::open(scratch / "two"));
}

TEST(StudyRunner, KilledStudyResumedHasTheRowsOfAnUninterruptedOne) {
  const ScratchFolder scratch;
  const StudyDescription description = small_study();
  const fs::path killed = scratch / "killed";
  const fs::path committed_file = scratch / "committed";
  const pid_t child = ::fork();
  ASSERT_NE(child, -1);
  if (child == 0) {  // dies by SIGKILL in the middle of the study, with rows in flight and uncommitted
    StudyRunOptions options;
    options.jobs = 2;
    options.batch_rows = 4;  // batches within the 26 rows: committed at 4, 8, ...
    options.progress = [&](const StudyProgress& progress) {
      if (progress.done_now < 9) return;
      std::ofstream(committed_file) << progress.committed_now;
      ::raise(SIGKILL);
    };
    try {
      run_study(description, killed, options);
    } catch (...) {
      ::_exit(1);  // never back into the test program's own flow
    }
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  // Exactly the rows committed survive: the last batch gathered is lost.
  long committed = 0;
  std::ifstream(committed_file) >> committed;
  ASSERT_GE(committed, 8);
  const long kept =
      static_cast<long>(StudyDatabase::open(killed).runs().size() + StudyDatabase::open(killed).boundaries().size());
  EXPECT_EQ(kept, committed);
  ASSERT_LT(kept, 26);

  const StudyRunReport resumed = run_with(description, killed, 2, true);
  EXPECT_EQ(resumed.done_before, kept);
  EXPECT_EQ(resumed.done_now, 26 - kept);
  run_with(description, scratch / "whole", 1);
  expect_same_rows(StudyDatabase::open(killed), StudyDatabase::open(scratch / "whole"));

  const StudyRunReport again = run_with(description, killed, 2, true);  // finished: nothing to do
  EXPECT_EQ(again.done_now, 0);
  EXPECT_EQ(again.done_before, 26);
}

TEST(StudyRunner, InterruptedStudyKeepsItsRowsAndResumesToTheWholeOne) {
  const ScratchFolder scratch;
  const StudyDescription description = small_study();
  StudyRunOptions options;
  options.jobs = 2;
  long committed = 0;
  options.progress = [&committed](const StudyProgress& progress) { committed = progress.done_now; };
  options.interrupt = [&committed] { return committed == 7; };
  const StudyRunReport stopped = run_study(description, scratch / "stopped", options);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_EQ(stopped.done_now, 7);
  const StudyDatabase database = StudyDatabase::open(scratch / "stopped");
  EXPECT_EQ(database.runs().size() + database.boundaries().size(), 7u);

  const StudyRunReport resumed = run_with(description, scratch / "stopped", 2, true);
  EXPECT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.done_before, 7);
  EXPECT_EQ(resumed.done_now, 26 - 7);
  run_with(description, scratch / "whole", 1);
  expect_same_rows(StudyDatabase::open(scratch / "stopped"), StudyDatabase::open(scratch / "whole"));
}

TEST(StudyRunner, ExistingStudyNeedsResumeAndAChangedStudyIsRefused) {
  const ScratchFolder scratch;
  StudyDescription description = small_study();
  description.grid = {{StartQuantity::speed, {4.6}}};
  description.boundary.reset();
  run_with(description, scratch / "s", 1);
  try {
    run_with(description, scratch / "s", 1);
    ADD_FAILURE() << "a second run without resume was accepted";
  } catch (const StudyDatabaseError& error) {
    EXPECT_NE(std::string(error.what()).find("--resume"), std::string::npos) << error.what();
  }
  description.rtol = 1e-9;
  try {
    run_with(description, scratch / "s", 1, true);
    ADD_FAILURE() << "a changed study was resumed";
  } catch (const StudyDatabaseError& error) {
    EXPECT_NE(std::string(error.what()).find("holds another study"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace whipple::study
