// `whipple study` as a user runs it: options and description files, refusals with exit
// status 2 and one line, a failed run's exit status 3 with its line on stderr, the same rows
// with 1 and 2 threads, with 1 and 2 MPI ranks and with 8 ranks handed chunks of runs, a
// study killed by SIGKILL and resumed, export as CSV in constant memory and filtered.
#include <sqlite3.h>
#include <sys/resource.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "cli_runner.hpp"
#include "study_rows_expect.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/study/runs_csv.hpp"
#include "whipple/study/study_database.hpp"
#include "whipple/study/study_runner.hpp"
#include "whipple/study/study_runs.hpp"

namespace whipple::test {
namespace {

using study::StudyDatabase;

/// 36 runs of at most 3 s and a boundary of 2 speeds scanned coarsely: lift-offs, capsizes,
/// recoveries, undecided runs among them.
const std::string kSmallStudy =
    "--speed 1:6:1 --lean-rate 0,0.3,1,2,2.5,3 --max-duration 3 --boundary lean_rate --boundary-speeds 4.6,5.5 "
    "--boundary-scan 4 --no-plot";

class StudyCli : public CommandTest {
 protected:
  std::string folder(const std::string& name) const { return (dir_ / name).string(); }
  int mpi_study(int ranks, const std::string& arguments, const std::string& name) const;
};

TEST_F(StudyCli, ExamplePrintsACommentedDescriptionThatRuns) {
  const CommandRun example = whipple("study --example");
  ASSERT_EQ(example.status, 0) << example.err;
  EXPECT_NE(example.out.find("//"), std::string::npos);
  EXPECT_NE(example.out.find("\"grid\""), std::string::npos);
  EXPECT_NE(example.out.find("\"boundary\""), std::string::npos);
}

TEST_F(StudyCli, ThreadsOneAndTwoGiveTheSameRows) {
  const CommandRun one = whipple("study " + kSmallStudy + " --jobs 1 --output " + folder("one"));
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("38 rows"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("failed 0"), std::string::npos) << one.out;
  const CommandRun two = whipple("study " + kSmallStudy + " --jobs 2 --output " + folder("two"));
  ASSERT_EQ(two.status, 0) << two.err;
  study::expect_same_rows(StudyDatabase::open(folder("one")), StudyDatabase::open(folder("two")));
}

#ifdef WHIPPLE_MPIEXEC
/// `whipple study ARGUMENTS --output DIR/name` on `ranks` MPI ranks; its exit status, its
/// output in DIR/name.out.
int StudyCli::mpi_study(int ranks, const std::string& arguments, const std::string& name) const {
  // Root needs --allow-run-as-root; more ranks than cores need --oversubscribe. Open MPI
  // never frees what MPI_Init allocates (its plugins among it): under AddressSanitizer the
  // leak check is off for the ranks (the same study's threads are checked above).
  const std::string command =
      concat({"ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ", WHIPPLE_MPIEXEC,
              " --allow-run-as-root --oversubscribe -n ", std::to_string(ranks), " ", WHIPPLE_EXECUTABLE, " study ",
              arguments, " --output ", folder(name), " >", folder(name + ".out"), " 2>&1"});
  return std::system(command.c_str());
}

TEST_F(StudyCli, MpiRanksOneAndTwoGiveTheRowsOfThreads) {
  ASSERT_EQ(mpi_study(1, kSmallStudy, "rank1"), 0) << read_file(folder("rank1.out"));
  ASSERT_EQ(mpi_study(2, kSmallStudy, "rank2"), 0) << read_file(folder("rank2.out"));
  ASSERT_EQ(whipple("study " + kSmallStudy + " --jobs 2 --output " + folder("threads")).status, 0);
  study::expect_same_rows(StudyDatabase::open(folder("rank1")), StudyDatabase::open(folder("threads")));
  study::expect_same_rows(StudyDatabase::open(folder("rank2")), StudyDatabase::open(folder("threads")));
}

TEST_F(StudyCli, EightRanksOnTwoCoresInChunksGiveTheRowsOfOneThread) {
  // 77 runs of at most 1 s and one boundary speed: the 8 ranks get several chunks each, of 3
  // runs and of 6 (the chunk size doubled), and rank 0 commits their rows in batches (one
  // every 100 ms here: the study has fewer rows than a batch holds).
  const std::string study =
      "--speed 1:6:0.5 --lean-rate 0:3:0.5 --max-duration 1 --boundary lean_rate --boundary-speeds 4.6 "
      "--boundary-scan 4 --no-plot";
  ASSERT_EQ(whipple("study " + study + " --jobs 1 --output " + folder("thread")).status, 0);
  ASSERT_EQ(mpi_study(8, study + " --chunk 3", "chunk3"), 0) << read_file(folder("chunk3.out"));
  // Rank 0 writing alone, two threads within each other rank.
  ASSERT_EQ(mpi_study(8, study + " --chunk 6 --rank0-jobs 0 --jobs 2", "chunk6"), 0) << read_file(folder("chunk6.out"));
  EXPECT_NE(read_file(folder("chunk6.out")).find("78 rows"), std::string::npos) << read_file(folder("chunk6.out"));
  study::expect_same_rows(StudyDatabase::open(folder("chunk3")), StudyDatabase::open(folder("thread")));
  study::expect_same_rows(StudyDatabase::open(folder("chunk6")), StudyDatabase::open(folder("thread")));
}
#endif

TEST_F(StudyCli, KilledStudyResumesToTheRowsOfAnUninterruptedOne) {
  // 190 runs of at most 20 s, one worker: about 1.6 s, long enough to be killed in the middle.
  const std::string study = "--speed 1:10:0.5 --lean-rate 0:2.25:0.25 --max-duration 20 --jobs 1 --no-plot";
  const std::string killed = folder("killed");
  const std::string start = std::string(WHIPPLE_EXECUTABLE) + " study " + study + " --output " + killed +
                            " >/dev/null 2>&1 & echo $! >" + folder("pid");
  ASSERT_EQ(std::system(start.c_str()), 0);
  const pid_t pid = std::stoi(read_file(folder("pid")));
  std::size_t rows = 0;
  for (int wait = 0; wait < 3000 && rows < 20; ++wait) {  // at most 30 s
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    try {
      rows = StudyDatabase::open(killed).runs().size();
    } catch (const study::StudyDatabaseError&) {  // not created yet
    }
  }
  // While it runs: its status from another process, and a second writer refused.
  const CommandRun running = whipple("study status " + killed);
  ASSERT_EQ(running.status, 0) << running.err;
  EXPECT_NE(running.out.find("writer: active"), std::string::npos) << running.out;
  EXPECT_NE(running.out.find(" of 190 runs"), std::string::npos) << running.out;
  expect_bad_input("study --resume --no-plot --output " + killed);
  EXPECT_NE(read_file(dir_ / "err").find("another whipple process is writing this study"), std::string::npos)
      << read_file(dir_ / "err");
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ::waitpid(pid, nullptr, 0);
  const std::size_t kept = StudyDatabase::open(killed).runs().size();
  ASSERT_GE(kept, 20u);
  ASSERT_LT(kept, 190u) << "the study ended before it was killed";
  // Killed: no writer, and what --resume would run.
  const CommandRun stopped = whipple("study status " + killed);
  ASSERT_EQ(stopped.status, 0) << stopped.err;
  EXPECT_NE(stopped.out.find(std::to_string(kept) + " of 190 runs"), std::string::npos) << stopped.out;
  EXPECT_NE(stopped.out.find("writer: none; --resume would run " + std::to_string(190 - kept) +
                             " runs and 0 boundary speeds"),
            std::string::npos)
      << stopped.out;

  const CommandRun resumed = whipple("study --resume --output " + killed + " --jobs 2 --no-plot");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(190 - kept) + " rows"), std::string::npos) << resumed.out;
  ASSERT_EQ(whipple("study " + study + " --output " + folder("whole")).status, 0);
  study::expect_same_rows(StudyDatabase::open(killed), StudyDatabase::open(folder("whole")));

  const CommandRun again = whipple("study --resume --output " + killed + " --no-plot");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("0 rows"), std::string::npos) << again.out;
  EXPECT_NE(whipple("study status " + killed).out.find("writer: none; the study is complete"), std::string::npos);
}

TEST_F(StudyCli, ExportWritesEveryRunWithUnitsInTheHeader) {
  ASSERT_EQ(
      whipple("study --speed 4:5:0.5 --lean-rate 0,0.5 --max-duration 2 --no-plot --output " + folder("s")).status, 0);
  const CommandRun exported = whipple("study export " + folder("s") + " --csv " + folder("runs.csv"));
  ASSERT_EQ(exported.status, 0) << exported.err;
  const std::string csv = read_file(folder("runs.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "run,hash,bicycle,speed [m/s],lean [rad],steer [rad],lean_rate [rad/s],steer_rate [rad/s],yaw [rad],"
            "outcome,message,end_time [s],final_speed [m/s],final_lean [rad],final_steer [rad],max_abs_lean [rad],"
            "decided_time [s],fall_time [s],energy_drift,holonomic_residual [m],nonholonomic_residual [m/s],steps,"
            "cpu_seconds [s]");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6);
}

TEST_F(StudyCli, AFailedRunExitsWithStatusThreeAndSaysWhyOnStderr) {
  // Five steps cannot reach 1 s, nor decide the fate of a push: both runs end "failed".
  write("budget.json",
        R"({"grid": {"speed": [4, 5]}, "start": {"lean_rate": 0.5}, "max_duration": 1, "max_steps": 5})");
  const CommandRun run = whipple("study " + (dir_ / "budget.json").string() + " --no-plot --output " + folder("s"));
  EXPECT_EQ(run.status, 3) << run.err;
  EXPECT_NE(run.out.find("failed 2"), std::string::npos) << run.out;
  // The last line on stderr, after the progress lines.
  const std::string line =
      "whipple: study: 2 runs ended failed; the first, run 0: took max_steps = 5 steps before t = 1 s\n";
  ASSERT_GE(run.err.size(), line.size()) << run.err;
  EXPECT_EQ(run.err.substr(run.err.size() - line.size()), line) << run.err;
}

#ifdef __SANITIZE_ADDRESS__
constexpr bool kPeakMemoryMeasures = false;  // AddressSanitizer keeps freed memory in quarantine
#else
constexpr bool kPeakMemoryMeasures = true;
#endif

/// Runs `command` (beginning with `exec`, so that the shell becomes the program) and
/// returns its exit status and its peak resident memory [KiB] (getrusage of the child).
std::pair<int, long> run_measuring_memory(const std::string& command) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  ::wait4(pid, &status, 0, &usage);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
}

/// Copies the two runs of a study into `rows` runs (speeds shifted, so that every row is
/// its own) in one SQL transaction: a large study without simulating it.
void grow_study(const fs::path& file, long rows) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  const std::string last = std::to_string(rows - 1);
  const std::string sql =
      "BEGIN; "
      "CREATE TEMP TABLE k AS WITH RECURSIVE n(i) AS (SELECT 2 UNION ALL SELECT i + 1 FROM n WHERE i < " +
      last +
      ") SELECT i FROM n; "
      "INSERT INTO runs SELECT i, hash, bicycle, speed + i * 1e-5, lean, steer, lean_rate, steer_rate, yaw, outcome, "
      "message, end_time, final_speed, final_lean, final_steer, max_abs_lean, decided_time, fall_time, energy_drift, "
      "holonomic_residual, nonholonomic_residual, steps FROM runs, k WHERE runs.run = k.i % 2; "
      "INSERT INTO run_costs SELECT i, 0.001 * (i % 7) FROM k; "
      "UPDATE study SET value = '" +
      std::to_string(rows) + "' WHERE key = 'run_count'; COMMIT;";
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
}

TEST_F(StudyCli, ExportStreamsInConstantMemoryAndFilters) {
  // Two studies of 30,000 and 300,000 rows: their exports' peak memory differs by no more
  // than the noise of the allocator (1 MiB for 270,000 more rows; reading every row first,
  // as export once did, held about 930 bytes a row: 250 MiB more).
  long peak[2] = {};
  const long sizes[2] = {30000, 300000};
  for (int k = 0; k < 2; ++k) {
    const std::string name = "s" + std::to_string(k);
    ASSERT_EQ(whipple("study --speed 4,5 --lean-rate 0.5 --max-duration 5 --no-plot --output " + folder(name)).status,
              0);
    grow_study(StudyDatabase::file_in(folder(name)), sizes[k]);
    const auto [status, kib] = run_measuring_memory(std::string("exec ") + WHIPPLE_EXECUTABLE + " study export " +
                                                    folder(name) + " --csv " + folder(name + ".csv") + " >/dev/null");
    ASSERT_EQ(status, 0);
    peak[k] = kib;
  }
  if (kPeakMemoryMeasures) {
    EXPECT_LT(peak[1] - peak[0], 1024) << peak[0] << " KiB, " << peak[1] << " KiB";
    EXPECT_LT(peak[1], 60 * 1024);
  }
  // The same text as the whole table formatted at once.
  const StudyDatabase database = StudyDatabase::open(folder("s1"));
  const std::vector<study::RunRecord> runs = database.runs();
  ASSERT_EQ(runs.size(), 300000u);
  EXPECT_TRUE(read_file(folder("s1.csv")) == study::runs_csv(runs));

  // --where: the rows for which it holds, in the same format.
  const std::string where = "outcome = 'recovered' AND speed < 6 AND run % 3 = 0";
  const CommandRun filtered =
      whipple("study export " + folder("s1") + " --csv " + folder("f.csv") + " --where \"" + where + "\"");
  ASSERT_EQ(filtered.status, 0) << filtered.err;
  std::vector<study::RunRecord> expected;
  for (const study::RunRecord& run : runs)
    if (run.outcome == study::Outcome::recovered && run.start.v < 6.0 && run.run % 3 == 0) expected.push_back(run);
  ASSERT_FALSE(expected.empty());
  EXPECT_TRUE(read_file(folder("f.csv")) == study::runs_csv(expected));
  EXPECT_NE(filtered.out.find("wrote " + std::to_string(expected.size()) + " runs of 300000 (those with "),
            std::string::npos)
      << filtered.out;

  // A filter that is no expression, or more than one, is refused naming it; nothing is written.
  for (const char* bad : {"speed >", "1); DELETE FROM runs; SELECT (1", "nonsense_column = 1"}) {
    expect_bad_input("study export " + folder("s1") + " --csv " + folder("bad.csv") + " --where \"" + bad + "\"");
    EXPECT_NE(read_file(dir_ / "err").find(std::string("the filter \"") + bad + "\""), std::string::npos)
        << read_file(dir_ / "err");
    EXPECT_FALSE(fs::exists(folder("bad.csv")));
  }
  long keys = 0;
  StudyDatabase::open(folder("s1")).for_each_run_key([&keys](const study::RowKey&) { ++keys; });
  EXPECT_EQ(keys, 300000);
}

TEST_F(StudyCli, ResumeReadsThePresentRowsInSmallMemory) {
  // Two complete studies of 30,000 and 300,000 runs, their rows written here (the first run
  // copied with each run's own index, start and hash) rather than simulated: resuming them
  // runs nothing, and reads the key of every row present to mark it in a bit. The peaks
  // differ by no more than the allocator's noise (1 MiB for 270,000 more rows; keeping every
  // key and task in memory, as resume once did, took about 100 bytes a row: 25 MiB more).
  long peak[2] = {};
  // 300 speeds and 100 or 1,000 pushes: axes this short take no memory to speak of.
  const char* pushes[2] = {"0:0.099:0.001", "0:0.999:0.001"};
  for (int k = 0; k < 2; ++k) {
    const std::string name = "r" + std::to_string(k);
    const std::string text = concat({R"({"bicycle": "benchmark", "grid": {"speed": "0.5:3.49:0.01", "lean_rate": ")",
                                     pushes[k], R"("}, "max_duration": 0.05})"});
    write(name + ".json", text);
    const study::StudyDescription description = study::parse_study_description(text, name + ".json", dir_);
    ASSERT_EQ(description.run_count(), k == 0 ? 30000 : 300000);
    {
      StudyDatabase database = StudyDatabase::create(folder(name), study::study_identity(description));
      const study::RunRecord first = study::simulate_run(description, 0);
      std::vector<study::RunRecord> batch;
      for (long run = 0; run < description.run_count(); ++run) {
        study::RunRecord& record = batch.emplace_back(first);
        const study::RunStart start = study::run_start(description, run);
        record.run = run;
        record.start = start.initial;
        record.hash = study::run_hash(description, start);
        if (batch.size() == 10000 || run + 1 == description.run_count()) {
          database.insert(batch, {});
          batch.clear();
        }
      }
    }
    const auto [status, kib] =
        run_measuring_memory(concat({"exec ", WHIPPLE_EXECUTABLE, " study ", (dir_ / (name + ".json")).string(),
                                     " --resume --no-plot --output ", folder(name), " >", folder(name + ".out")}));
    ASSERT_EQ(status, 0) << read_file(folder(name + ".out"));
    EXPECT_NE(read_file(folder(name + ".out")).find("0 rows in"), std::string::npos)
        << read_file(folder(name + ".out"));
    peak[k] = kib;
  }
  if (kPeakMemoryMeasures) {
    EXPECT_LT(peak[1] - peak[0], 1024) << peak[0] << " KiB, " << peak[1] << " KiB";
  }
}

TEST_F(StudyCli, RefusalsExitWithStatusTwoAndOneLine) {
  write("unknown_key.json", R"({"bicycle": "benchmark", "grid": {"speed": "1:2:1"}, "duratoin": 3})");
  expect_bad_input("study " + (dir_ / "unknown_key.json").string() + " --output " + folder("a"));
  EXPECT_NE(read_file(dir_ / "err").find("duratoin"), std::string::npos);
  write("zero_step.json", R"({"grid": {"speed": "1:10:0"}})");
  expect_bad_input("study " + (dir_ / "zero_step.json").string() + " --output " + folder("b"));
  EXPECT_NE(read_file(dir_ / "err").find("grid.speed"), std::string::npos);
  write("not_json.json", "{\"grid\": ");
  expect_bad_input("study " + (dir_ / "not_json.json").string() + " --output " + folder("c"));
  expect_bad_input("study --speed 1:2:1");            // no --output
  expect_bad_input("study --output " + folder("d"));  // nothing described
  expect_bad_input("study --speed 1:2:1 --rtol 1 --output " + folder("e"));
  expect_bad_input("study --boundary lean_rate --output " + folder("f"));  // no speeds
  // The fixed-duration rules' option, refused saying why.
  expect_bad_input("study --speed 1:2:1 --duration 3 --output " + folder("g"));
  EXPECT_NE(read_file(dir_ / "err").find("the command line: duration: belongs to the fixed-duration outcome rules"),
            std::string::npos);
  expect_bad_input("study export " + folder("none") + " --csv " + folder("x.csv"));
  expect_bad_input("study --speed 1:2:1 --chunk 0 --output " + folder("h"));
  EXPECT_NE(read_file(dir_ / "err").find("--chunk must be 1 to"), std::string::npos) << read_file(dir_ / "err");
  expect_bad_input("study --speed 1:2:1 --rank0-jobs -2 --output " + folder("i"));
  EXPECT_NE(read_file(dir_ / "err").find("--rank0-jobs must be 0"), std::string::npos) << read_file(dir_ / "err");

  // A folder that holds a study: refused without --resume, and refused when it differs.
  ASSERT_EQ(whipple("study --speed 4.6 --lean-rate 0,0.5 --max-duration 1 --no-plot --output " + folder("s")).status,
            0);
  expect_bad_input("study --speed 4.6 --lean-rate 0,0.5 --max-duration 1 --no-plot --output " + folder("s"));
  EXPECT_NE(read_file(dir_ / "err").find("--resume"), std::string::npos);
  expect_bad_input("study --speed 4.6 --lean-rate 0,0.5 --max-duration 2 --no-plot --resume --output " + folder("s"));
  EXPECT_NE(read_file(dir_ / "err").find("another study"), std::string::npos);
}

}  // namespace
}  // namespace whipple::test
