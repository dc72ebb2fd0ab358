// The study database: rows come back bit for bit after reopening, files that are not a study
// are refused with their path, a duplicate row leaves the database as it was, and the CSV
// export's header and quoting; the rows MPI ranks send come back bit for bit.
#include <gtest/gtest.h>

#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "study/edges_json.hpp"
#include "study/row_codec.hpp"
#include "whipple/study/runs_csv.hpp"
#include "whipple/study/study_database.hpp"

namespace {

namespace fs = std::filesystem;
using namespace whipple::study;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Equal bits, except that any NaN matches any NaN (the database keeps neither sign nor payload).
bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

// One SQL query through a connection of its own: what another program sees in the file.
std::string query_text(const fs::path& file, const char* sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  std::string text = "(no row)";
  if (sqlite3_prepare_v2(db, sql, -1, &statement, nullptr) == SQLITE_OK && sqlite3_step(statement) == SQLITE_ROW) {
    const unsigned char* value = sqlite3_column_text(statement, 0);
    text = value ? reinterpret_cast<const char*>(value) : "(null)";
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return text;
}

void execute(const fs::path& file, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, &error), SQLITE_OK) << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(db);
}

StudyIdentity sample_identity() {
  StudyIdentity identity;
  identity.description = R"({"bicycles":["benchmark","a, b"],"runs":3})";
  identity.description_hash = "0123456789abcdef";
  identity.version = "1.2.3";
  identity.commit = "abc1234";
  identity.run_count = 3;
  identity.boundary_count = 2;
  identity.bicycles = {{"benchmark", 4.29238253634111, 4.2923825363411, 6.02426201538837},
                       {"a, b", std::nullopt, 0.1 + 0.2, std::nullopt}};
  return identity;
}

// A run with every optional field set and values that test the bits: 0.1 + 0.2 (not 0.3),
// a tiny normal and a subnormal number, a negative zero, an infinity.
RunRecord full_run(long index) {
  RunRecord run;
  run.run = index;
  run.hash = "fedcba9876543210";
  run.bicycle = "benchmark";
  run.start.v = 0.1 + 0.2;
  run.start.phi = 1e-300;
  run.start.delta = -0.0;
  run.start.phi_dot = 5e-324;
  run.start.delta_dot = -0.5;
  run.start.psi = 3.0;
  run.outcome = Outcome::recovered;
  run.message = "recovered: decided at t = 3.75 s";
  run.end_time = 10.0;
  run.final_speed = 4.600000000000001;
  run.final_lean = -1.2345678901234567e-9;
  run.final_steer = 2.2250738585072014e-308;
  run.max_abs_lean = 0.25;
  run.decided_time = 3.75;
  run.fall_time = std::nullopt;
  run.energy_drift = 1.1102230246251565e-16;
  run.holonomic_residual = std::numeric_limits<double>::infinity();
  run.nonholonomic_residual = 1e-14;
  run.steps = 12345;
  run.cpu_seconds = 0.0123;
  return run;
}

// A failed run: no settling time, a fall time, NaN figures and a message with a comma, a
// quote, a line break and non-ASCII text.
RunRecord failed_run(long index) {
  RunRecord run = full_run(index);
  run.bicycle = "a, b";
  run.outcome = Outcome::failed;
  run.message = "IDA: \"too much work\", at t = 1.5\nsecond line, Äpfel";
  run.decided_time = std::nullopt;
  run.fall_time = 1.5;
  run.energy_drift = kNaN;
  run.holonomic_residual = -kNaN;
  run.steps = 0;
  return run;
}

BoundaryRecord boundary(long task, bool bracketed) {
  BoundaryRecord record;
  record.task = task;
  record.hash = "00000000000000ff";
  record.bicycle = "benchmark";
  record.speed = 4.0 + task * 0.1;
  record.push = StartQuantity::lean_rate;
  record.recovers = 0.1 + 0.7;
  if (bracketed) {
    record.does_not_recover = 1e-300;
    record.outcome_above = Outcome::fell;
    record.edges = {{0.1, 0.2, Outcome::weave_grows, Outcome::recovered},
                    {0.8, 0.8000000000000002, Outcome::recovered, Outcome::fell}};
  }
  record.converged = bracketed;
  if (bracketed) record.linear_push = 0.25;
  record.runs = 17;
  record.cpu_seconds = 1.5;
  return record;
}

void expect_same(const RunRecord& a, const RunRecord& b) {
  SCOPED_TRACE("run " + std::to_string(a.run));
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.bicycle, b.bicycle);
  for (StartQuantity q : {StartQuantity::speed, StartQuantity::lean, StartQuantity::steer, StartQuantity::lean_rate,
                          StartQuantity::steer_rate, StartQuantity::yaw})
    EXPECT_TRUE(same(value_of(a.start, q), value_of(b.start, q))) << to_string(q);
  EXPECT_EQ(b.start.x_P, 0.0);
  EXPECT_EQ(b.start.y_P, 0.0);
  EXPECT_EQ(b.start.theta_R, 0.0);
  EXPECT_EQ(b.start.theta_F, 0.0);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.message, b.message);
  EXPECT_TRUE(same(a.end_time, b.end_time));
  EXPECT_TRUE(same(a.final_speed, b.final_speed));
  EXPECT_TRUE(same(a.final_lean, b.final_lean));
  EXPECT_TRUE(same(a.final_steer, b.final_steer));
  EXPECT_TRUE(same(a.max_abs_lean, b.max_abs_lean));
  EXPECT_TRUE(same(a.decided_time, b.decided_time));
  EXPECT_TRUE(same(a.fall_time, b.fall_time));
  EXPECT_TRUE(same(a.energy_drift, b.energy_drift));
  EXPECT_TRUE(same(a.holonomic_residual, b.holonomic_residual));
  EXPECT_TRUE(same(a.nonholonomic_residual, b.nonholonomic_residual));
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(same(a.cpu_seconds, b.cpu_seconds));
}

void expect_same(const BoundaryRecord& a, const BoundaryRecord& b) {
  SCOPED_TRACE("task " + std::to_string(a.task));
  EXPECT_EQ(a.task, b.task);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.bicycle, b.bicycle);
  EXPECT_TRUE(same(a.speed, b.speed));
  EXPECT_EQ(a.push, b.push);
  EXPECT_TRUE(same(a.recovers, b.recovers));
  EXPECT_TRUE(same(a.does_not_recover, b.does_not_recover));
  EXPECT_EQ(a.outcome_above, b.outcome_above);
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    EXPECT_TRUE(same(a.edges[i].low, b.edges[i].low));
    EXPECT_TRUE(same(a.edges[i].high, b.edges[i].high));
    EXPECT_EQ(a.edges[i].at_low, b.edges[i].at_low);
    EXPECT_EQ(a.edges[i].at_high, b.edges[i].at_high);
  }
  EXPECT_EQ(a.converged, b.converged);
  EXPECT_TRUE(same(a.linear_push, b.linear_push));
  EXPECT_EQ(a.runs, b.runs);
  EXPECT_TRUE(same(a.cpu_seconds, b.cpu_seconds));
}

void expect_same(const StudyIdentity& a, const StudyIdentity& b) {
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.description_hash, b.description_hash);
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.commit, b.commit);
  EXPECT_EQ(a.created, b.created);
  EXPECT_EQ(a.run_count, b.run_count);
  EXPECT_EQ(a.boundary_count, b.boundary_count);
  ASSERT_EQ(a.bicycles.size(), b.bicycles.size());
  for (std::size_t i = 0; i < a.bicycles.size(); ++i) {
    EXPECT_EQ(a.bicycles[i].bicycle, b.bicycles[i].bicycle);
    EXPECT_TRUE(same(a.bicycles[i].v_d, b.bicycles[i].v_d));
    EXPECT_TRUE(same(a.bicycles[i].v_w, b.bicycles[i].v_w));
    EXPECT_TRUE(same(a.bicycles[i].v_c, b.bicycles[i].v_c));
  }
}

// The message of what `action` throws, or "(nothing thrown)".
template <typename Action>
std::string error_of(Action action) {
  try {
    action();
  } catch (const StudyDatabaseError& error) {
    return error.what();
  }
  return "(nothing thrown)";
}

// "YYYY-MM-DDTHH:MM:SSZ"; the digits' values are not checked.
bool is_utc_time(const std::string& text) {
  const std::string pattern = "dddd-dd-ddTdd:dd:ddZ";
  if (text.size() != pattern.size()) return false;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (pattern[i] == 'd' ? !std::isdigit(static_cast<unsigned char>(text[i])) : text[i] != pattern[i]) return false;
  return true;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class StudyDatabaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("whipple-test-study-database-" + std::to_string(::getpid()) + "-" +
                                         std::to_string(counter++) + "-" + test->name());
    fs::remove_all(root_);
    dir_ = root_ / "nested" / "study";
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  fs::path root_;
  fs::path dir_;  // a folder that does not exist yet, below one that does not either
};

TEST_F(StudyDatabaseTest, RowsComeBackBitForBitAfterReopening) {
  const std::vector<RunRecord> runs = {full_run(0), failed_run(1), full_run(2)};
  BoundaryRecord none_recovers = boundary(2, true);  // not even the start without a push
  none_recovers.recovers.reset();
  none_recovers.does_not_recover = 0.0;
  const std::vector<BoundaryRecord> boundaries = {boundary(0, true), boundary(1, false), none_recovers};
  StudyIdentity created;
  {
    StudyDatabase database = StudyDatabase::create(dir_, sample_identity());
    created = database.identity();
    // Inserted out of order: read back by index.
    database.insert(runs[2]);
    database.insert(runs[0]);
    database.insert(runs[1]);
    database.insert(boundaries[1]);
    database.insert(boundaries[2]);
    database.insert(boundaries[0]);
  }
  EXPECT_TRUE(is_utc_time(created.created)) << created.created;
  EXPECT_EQ(created.description, sample_identity().description);

  const StudyDatabase database = StudyDatabase::open(dir_);
  expect_same(created, database.identity());
  const std::vector<RunRecord> read = database.runs();
  ASSERT_EQ(read.size(), runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) expect_same(runs[i], read[i]);
  EXPECT_TRUE(std::signbit(read[0].start.delta)) << "-0.0 keeps its sign";
  const std::vector<BoundaryRecord> read_boundaries = database.boundaries();
  ASSERT_EQ(read_boundaries.size(), boundaries.size());
  for (std::size_t i = 0; i < boundaries.size(); ++i) expect_same(boundaries[i], read_boundaries[i]);
}

TEST_F(StudyDatabaseTest, NanIsStoredAsNull) {
  StudyDatabase::create(dir_, sample_identity()).insert(failed_run(4));
  const fs::path file = StudyDatabase::file_in(dir_);
  EXPECT_EQ(query_text(file, "SELECT typeof(energy_drift) FROM runs"), "null");
  EXPECT_EQ(query_text(file, "SELECT typeof(speed) FROM runs"), "real");
  EXPECT_EQ(query_text(file, "SELECT typeof(decided_time) FROM runs"), "null");
  EXPECT_EQ(query_text(file, "SELECT cpu_seconds FROM run_costs WHERE run = 4"), "0.0123");
}

TEST_F(StudyDatabaseTest, JournalModeIsWriteAheadLog) {
  const StudyDatabase database = StudyDatabase::create(dir_, sample_identity());
  EXPECT_EQ(query_text(StudyDatabase::file_in(dir_), "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(query_text(StudyDatabase::file_in(dir_), "SELECT value FROM study WHERE key = 'whipple-study'"), "2");
}

TEST_F(StudyDatabaseTest, CreateRefusesAnExistingDatabase) {
  StudyDatabase::create(dir_, sample_identity()).insert(full_run(0));
  const std::string message = error_of([&] { StudyDatabase::create(dir_, sample_identity()); });
  EXPECT_TRUE(contains(message, StudyDatabase::file_in(dir_).string())) << message;
  EXPECT_TRUE(contains(message, "exists already")) << message;
  EXPECT_EQ(StudyDatabase::open(dir_).runs().size(), 1u) << "the existing study is untouched";
}

TEST_F(StudyDatabaseTest, CreateRefusesAFolderThatIsAFile) {
  fs::create_directories(root_);
  std::ofstream(root_ / "file") << "x";
  const std::string message = error_of([&] { StudyDatabase::create(root_ / "file", sample_identity()); });
  EXPECT_TRUE(contains(message, (root_ / "file").string())) << message;
}

TEST_F(StudyDatabaseTest, OpenOfAMissingFolderNamesThePath) {
  const std::string message = error_of([&] { StudyDatabase::open(dir_); });
  EXPECT_TRUE(contains(message, StudyDatabase::file_in(dir_).string())) << message;
  EXPECT_TRUE(contains(message, "unable to open database file")) << message;
  EXPECT_FALSE(fs::exists(dir_)) << "open creates nothing";
}

TEST_F(StudyDatabaseTest, OpenRefusesAnotherSqliteDatabaseAndLeavesItAlone) {
  fs::create_directories(dir_);
  const fs::path file = StudyDatabase::file_in(dir_);
  execute(file, "CREATE TABLE study (key TEXT, value TEXT); INSERT INTO study VALUES ('name', 'x');");
  const std::string message = error_of([&] { StudyDatabase::open(dir_); });
  EXPECT_TRUE(contains(message, file.string())) << message;
  EXPECT_TRUE(contains(message, "not a whipple study database")) << message;
  EXPECT_EQ(query_text(file, "PRAGMA journal_mode"), "delete") << "the file is not converted to WAL";

  execute(file, "DROP TABLE study;");
  EXPECT_TRUE(contains(error_of([&] { StudyDatabase::open(dir_); }), "no such table: study"));
}

TEST_F(StudyDatabaseTest, OpenRefusesAFileThatIsNotSqlite) {
  fs::create_directories(dir_);
  const fs::path file = StudyDatabase::file_in(dir_);
  std::ofstream(file) << "run,hash\n0,abc\n" << std::string(2000, 'x');
  const std::string message = error_of([&] { StudyDatabase::open(dir_); });
  EXPECT_TRUE(contains(message, file.string())) << message;
  EXPECT_TRUE(contains(message, "file is not a database")) << message;
}

TEST_F(StudyDatabaseTest, OpenRefusesAnotherFormat) {
  StudyDatabase::create(dir_, sample_identity());
  execute(StudyDatabase::file_in(dir_), "UPDATE study SET value = '3' WHERE key = 'whipple-study';");
  EXPECT_TRUE(contains(error_of([&] { StudyDatabase::open(dir_); }), "format 3")) << "format 3";
}

TEST_F(StudyDatabaseTest, OpenRefusesAStudyOfTheFixedDurationRulesSayingWhy) {
  StudyDatabase::create(dir_, sample_identity());
  execute(StudyDatabase::file_in(dir_), "UPDATE study SET value = '1' WHERE key = 'whipple-study';");
  const std::string message = error_of([&] { StudyDatabase::open(dir_); });
  EXPECT_TRUE(contains(message, "a study of format 1, whose runs had a fixed duration")) << message;
  EXPECT_TRUE(contains(message, "run the study again in a new folder")) << message;
}

TEST(StudyEdges, ReadBackBitForBitAndRefuseWhatIsNotTheirs) {
  const std::vector<BoundaryEdge> edges = {{0.1 + 0.2, 1e-300, Outcome::lifted, Outcome::recovered}};
  const std::vector<BoundaryEdge> back = edges_from_json(edges_json(edges));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].low, 0.1 + 0.2);
  EXPECT_EQ(back[0].high, 1e-300);
  EXPECT_EQ(back[0].at_low, Outcome::lifted);
  EXPECT_TRUE(edges_from_json("[]").empty());
  EXPECT_THROW(edges_from_json(R"([{"low": 0, "high": 1, "at_low": "upright", "at_high": "fell"}])"),
               std::invalid_argument);
  EXPECT_THROW(edges_from_json("{"), std::invalid_argument);
}

TEST(StudyRowCodec, RowsComeBackBitForBitAndMalformedBytesAreRefused) {
  const std::vector<Row> rows = {full_run(0), failed_run(1), boundary(2, true), boundary(3, false)};
  std::string bytes;
  for (const Row& row : rows) append_row(row, bytes);
  std::vector<Row> back;
  decode_rows(bytes, back);
  ASSERT_EQ(back.size(), rows.size());
  expect_same(std::get<RunRecord>(rows[0]), std::get<RunRecord>(back[0]));
  expect_same(std::get<RunRecord>(rows[1]), std::get<RunRecord>(back[1]));
  expect_same(std::get<BoundaryRecord>(rows[2]), std::get<BoundaryRecord>(back[2]));
  expect_same(std::get<BoundaryRecord>(rows[3]), std::get<BoundaryRecord>(back[3]));
  // Unlike the database, the bytes keep a NaN's sign.
  const double sent = std::get<RunRecord>(rows[1]).holonomic_residual;
  const double received = std::get<RunRecord>(back[1]).holonomic_residual;
  EXPECT_EQ(std::memcmp(&sent, &received, sizeof sent), 0);

  for (std::size_t cut : {std::size_t{1}, std::size_t{20}, bytes.size() - 1}) {
    std::vector<Row> partial;
    EXPECT_THROW(decode_rows(std::string_view(bytes).substr(0, cut), partial), whipple::ComputationError) << cut;
  }
  std::vector<Row> unknown;
  EXPECT_THROW(decode_rows("\x07", unknown), whipple::ComputationError);
}

TEST_F(StudyDatabaseTest, DuplicateRunIsRefusedAndTheDatabaseStaysUsable) {
  StudyDatabase database = StudyDatabase::create(dir_, sample_identity());
  database.insert(full_run(0));
  RunRecord again = failed_run(0);
  const std::string message = error_of([&] { database.insert(again); });
  EXPECT_TRUE(contains(message, "run 0")) << message;
  EXPECT_TRUE(contains(message, "UNIQUE constraint failed")) << message;

  database.insert(failed_run(1));
  const std::vector<RunRecord> runs = database.runs();
  ASSERT_EQ(runs.size(), 2u);
  expect_same(full_run(0), runs[0]);
  expect_same(failed_run(1), runs[1]);
}

// A cost row already there makes the second statement fail: the run's row goes with it.
TEST_F(StudyDatabaseTest, RunAndCostAreOneTransaction) {
  StudyDatabase database = StudyDatabase::create(dir_, sample_identity());
  execute(StudyDatabase::file_in(dir_),
          "INSERT INTO run_costs VALUES (5, 1.0); INSERT INTO boundary_costs VALUES (3, 1.0);");
  EXPECT_TRUE(contains(error_of([&] { database.insert(full_run(5)); }), "run 5"));
  EXPECT_TRUE(database.runs().empty());
  EXPECT_TRUE(contains(error_of([&] { database.insert(boundary(3, true)); }), "boundary task 3"));
  EXPECT_TRUE(database.boundaries().empty());
  database.insert(full_run(6));
  database.insert(boundary(4, false));
  EXPECT_EQ(database.runs().size(), 1u);
  EXPECT_EQ(database.boundaries().size(), 1u);
}

TEST_F(StudyDatabaseTest, DuplicateBoundaryTaskIsRefused) {
  StudyDatabase database = StudyDatabase::create(dir_, sample_identity());
  database.insert(boundary(2, true));
  EXPECT_TRUE(contains(error_of([&] { database.insert(boundary(2, false)); }), "boundary task 2"));
  const std::vector<BoundaryRecord> rows = database.boundaries();
  ASSERT_EQ(rows.size(), 1u);
  expect_same(boundary(2, true), rows[0]);
}

TEST_F(StudyDatabaseTest, ASecondConnectionSeesEachCommittedRow) {
  StudyDatabase writer = StudyDatabase::create(dir_, sample_identity());
  const StudyDatabase reader = StudyDatabase::open(dir_);
  EXPECT_TRUE(reader.runs().empty());
  writer.insert(full_run(0));
  EXPECT_EQ(reader.runs().size(), 1u);
  StudyDatabase moved = std::move(writer);
  moved.insert(full_run(1));
  EXPECT_EQ(reader.runs().size(), 2u);
}

TEST(StudyRunsCsv, HeaderWithUnitsAndRowsWithSeventeenDigits) {
  RunRecord run = failed_run(7);
  run.message = "stopped, \"here\"";
  run.start.delta = 0.0;
  run.holonomic_residual = 2e-9;
  const std::string csv = runs_csv({run});
  const std::string header =
      "run,hash,bicycle,speed [m/s],lean [rad],steer [rad],lean_rate [rad/s],steer_rate [rad/s],"
      "yaw [rad],outcome,message,end_time [s],final_speed [m/s],final_lean [rad],"
      "final_steer [rad],max_abs_lean [rad],decided_time [s],fall_time [s],energy_drift,"
      "holonomic_residual [m],nonholonomic_residual [m/s],steps,cpu_seconds [s]\n";
  const std::string row =
      "7,fedcba9876543210,\"a, b\",0.30000000000000004,1e-300,0,"
      "4.9406564584124654e-324,-0.5,3,failed,\"stopped, \"\"here\"\"\",10,4.6000000000000014,"
      "-1.2345678901234566e-09,2.2250738585072014e-308,0.25,,1.5,nan,2.0000000000000001e-09,"
      "1e-14,0,0.0123\n";
  EXPECT_EQ(csv, header + row);
  EXPECT_EQ(runs_csv({}), header);
  run.message = "first\nsecond";
  EXPECT_NE(runs_csv({run}).find(",\"first\nsecond\","), std::string::npos);
}

TEST(StudyRecords, NamesReadBack) {
  for (std::size_t o = 0; o < kOutcomeCount; ++o) {
    const auto outcome = static_cast<Outcome>(o);
    EXPECT_EQ(outcome_from_string(to_string(outcome)), outcome) << to_string(outcome);
  }
  EXPECT_EQ(outcome_from_string("Recovered"), std::nullopt);
  EXPECT_EQ(outcome_from_string("upright"), std::nullopt);  // a name of the fixed-duration rules
  EXPECT_EQ(outcome_from_string("unknown"), std::nullopt);
  EXPECT_EQ(start_quantity_from_string("lean_rate"), StartQuantity::lean_rate);
  EXPECT_EQ(start_quantity_from_string(""), std::nullopt);
  EXPECT_STREQ(unit_of(StartQuantity::speed), "m/s");
  EXPECT_STREQ(unit_of(StartQuantity::yaw), "rad");
  EXPECT_STREQ(unit_of(StartQuantity::steer_rate), "rad/s");
  whipple::InitialConditions start;
  value_of(start, StartQuantity::yaw) = 2.0;
  value_of(start, StartQuantity::speed) = 5.0;
  EXPECT_EQ(start.psi, 2.0);
  EXPECT_EQ(start.v, 5.0);
}

}  // namespace
