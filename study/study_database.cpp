// The study database, one SQLite file (docs/studies.md, "The database", has the schema with units):
//
//   study           key TEXT PRIMARY KEY, value TEXT: "whipple-study" = "2" marks the file
//                   as ours (the format); description, description_hash, version, commit,
//                   created, run_count, boundary_count.
//   bicycles        position INTEGER PRIMARY KEY, name, v_d, v_w, v_c (NULL: no such speed).
//   runs            run INTEGER PRIMARY KEY, hash, bicycle, the start (speed, lean, steer,
//                   lean_rate, steer_rate, yaw), outcome, message, end_time, final_speed,
//                   final_lean, final_steer, max_abs_lean, decided_time, fall_time,
//                   energy_drift, holonomic_residual, nonholonomic_residual, steps.
//   run_costs       run INTEGER PRIMARY KEY, cpu_seconds.
//   boundary        task INTEGER PRIMARY KEY, hash, bicycle, speed, push, recovers,
//                   does_not_recover, outcome_above, edges (JSON), converged, linear_push,
//                   runs.
//   boundary_costs  task INTEGER PRIMARY KEY, cpu_seconds.
//
// The processor times live in tables of their own: they differ between repetitions, while
// every column of runs and boundary is the same bits for the same description, so two
// studies compare by those tables alone. A row and its cost are one transaction.
//
// Doubles are bound and read as 8-byte IEEE values, so they come back bit for bit. Two
// exceptions follow from SQLite: it stores a NaN as NULL, and a column of REAL affinity stores
// a whole number as an integer, which turns -0.0 into 0. The real-valued columns are therefore
// declared without a type (their values are still of storage class REAL), and NULL reads
// back as a quiet NaN in a field that is not optional; in an optional one NULL is "absent".
//
// Journal mode WAL with synchronous=NORMAL: a commit is appended to the write-ahead log, and
// the log is synced only at checkpoints, when it has grown by SQLite's default 1,000 pages
// (https://sqlite.org/pragma.html#pragma_synchronous, #pragma_wal_autocheckpoint). The
// database stays consistent whatever happens to the process (a crash, SIGKILL: every
// committed row survives); a power loss or an operating system crash can lose the commits
// since the last checkpoint (at most 1,000 pages of 16 KiB of log), never corrupt the file.
#include "whipple/study/study_database.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string_view>
#include <system_error>
#include <utility>

#include "edges_json.hpp"
#include "whipple/common/build_info.hpp"  // utc_now
#include "whipple/common/concat.hpp"

namespace whipple::study {

namespace {

constexpr const char* kMarkerKey = "whipple-study";
constexpr const char* kFormat = "2";  // the schema's version, in the marker
// Format 1 judged runs of a fixed duration by thresholds at their end (docs/studies.md, "Outcomes").
constexpr const char* kFormat1 = "1";
constexpr int kBusyMilliseconds = 5000;  // another process's write transaction: wait, then fail

// SQLite keeps the text of each CREATE statement, comments included: `.schema` shows units.
constexpr const char* kSchema = R"sql(
CREATE TABLE study (
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE bicycles (
  position INTEGER PRIMARY KEY,  -- order in the study
  name TEXT NOT NULL,
  v_d,                           -- REAL [m/s], weave appears; NULL: none
  v_w,                           -- REAL [m/s], weave speed; NULL: none
  v_c                            -- REAL [m/s], capsize speed; NULL: none
);
CREATE TABLE runs (              -- REAL columns untyped: REAL affinity would store -0.0 as 0
  run INTEGER PRIMARY KEY,
  hash TEXT NOT NULL,
  bicycle TEXT NOT NULL,
  speed,                         -- REAL [m/s]
  lean,                          -- REAL [rad]
  steer,                         -- REAL [rad]
  lean_rate,                     -- REAL [rad/s]
  steer_rate,                    -- REAL [rad/s]
  yaw,                           -- REAL [rad]
  outcome TEXT NOT NULL,
  message TEXT NOT NULL,
  end_time,                      -- REAL [s]
  final_speed,                   -- REAL [m/s]
  final_lean,                    -- REAL [rad]
  final_steer,                   -- REAL [rad]
  max_abs_lean,                  -- REAL [rad]
  decided_time,                 -- REAL [s]; NULL: not decided (undecided, fell, lifted, failed, refused)
  fall_time,                     -- REAL [s]; NULL: did not fall or lift
  energy_drift,                  -- REAL, relative
  holonomic_residual,            -- REAL [m]
  nonholonomic_residual,         -- REAL [m/s]
  steps INTEGER NOT NULL
);
CREATE TABLE run_costs (
  run INTEGER PRIMARY KEY,
  cpu_seconds                    -- REAL [s]
);
CREATE TABLE boundary (
  task INTEGER PRIMARY KEY,
  hash TEXT NOT NULL,
  bicycle TEXT NOT NULL,
  speed,                         -- REAL [m/s]
  push TEXT NOT NULL,            -- the start quantity pushed
  recovers,                      -- REAL [unit of push]
  does_not_recover,              -- REAL [unit of push]; NULL: the search's maximum recovers
  outcome_above TEXT,            -- the outcome at does_not_recover; NULL with it
  edges TEXT NOT NULL,           -- JSON: [{"low", "high", "at_low", "at_high"}, ...], every edge found
  converged INTEGER NOT NULL,    -- 1: the edges hold at twice the maximum duration
  linear_push,                   -- REAL [unit of push]: linear model within 10 % up to it; NULL: none
  runs INTEGER NOT NULL
);
CREATE TABLE boundary_costs (
  task INTEGER PRIMARY KEY,
  cpu_seconds                    -- REAL [s]
);
)sql";

constexpr const char* kInsertRun =
    "INSERT INTO runs (run, hash, bicycle, speed, lean, steer, lean_rate, steer_rate, yaw, "
    "outcome, message, end_time, final_speed, final_lean, final_steer, max_abs_lean, "
    "decided_time, fall_time, energy_drift, holonomic_residual, nonholonomic_residual, steps) "
    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)";
constexpr const char* kInsertRunCost = "INSERT INTO run_costs (run, cpu_seconds) VALUES (?, ?)";
// The runs with their processor times, as one table whose columns a filter names plainly
// (run_costs' run is not a second "run").
constexpr const char* kSelectRunsFrom =
    "SELECT run, hash, bicycle, speed, lean, steer, lean_rate, steer_rate, yaw, outcome, message, end_time, "
    "final_speed, final_lean, final_steer, max_abs_lean, decided_time, fall_time, energy_drift, "
    "holonomic_residual, nonholonomic_residual, steps, cpu_seconds "
    "FROM (SELECT r.*, c.cpu_seconds FROM runs r LEFT JOIN run_costs c ON c.run = r.run)";
constexpr const char* kSelectRunsInOrder = " ORDER BY run";

constexpr const char* kInsertBoundary =
    "INSERT INTO boundary (task, hash, bicycle, speed, push, recovers, does_not_recover, "
    "outcome_above, edges, converged, linear_push, runs) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)";
constexpr const char* kInsertBoundaryCost = "INSERT INTO boundary_costs (task, cpu_seconds) VALUES (?, ?)";
constexpr const char* kSelectRunKeys = "SELECT run, hash, outcome FROM runs ORDER BY run";
constexpr const char* kSelectBoundaryKeys = "SELECT task, hash FROM boundary ORDER BY task";

constexpr const char* kSelectBoundaries =
    "SELECT b.task, b.hash, b.bicycle, b.speed, b.push, b.recovers, b.does_not_recover, "
    "b.outcome_above, b.edges, b.converged, b.linear_push, b.runs, c.cpu_seconds "
    "FROM boundary b LEFT JOIN boundary_costs c ON c.task = b.task ORDER BY b.task";

struct CloseDatabase {
  void operator()(sqlite3* db) const noexcept { sqlite3_close_v2(db); }
};
struct FinalizeStatement {
  void operator()(sqlite3_stmt* statement) const noexcept { sqlite3_finalize(statement); }
};
using Database = std::unique_ptr<sqlite3, CloseDatabase>;
using Statement = std::unique_ptr<sqlite3_stmt, FinalizeStatement>;

[[noreturn]] void fail(const std::filesystem::path& file, std::string_view what) {
  throw StudyDatabaseError(concat({file.string(), ": ", what}));
}

[[noreturn]] void fail(const std::filesystem::path& file, std::string_view what, sqlite3* db) {
  throw StudyDatabaseError(concat({file.string(), ": ", what, ": ", sqlite3_errmsg(db)}));
}

// The open database: its handle and the statements prepared on it.
struct DatabaseHandle {
  std::filesystem::path file;
  Database db;  // declared before the statements: they are finalized before it closes
  Statement begin, commit, rollback;
  Statement insert_run, insert_run_cost, select_runs, select_run_keys;
  Statement insert_boundary, insert_boundary_cost, select_boundaries, select_boundary_keys;

  [[noreturn]] void fail(std::string_view what) const { study::fail(file, what, db.get()); }
  Statement prepare(const char* sql, std::string_view what) const;
  void execute(const char* sql, std::string_view what) const;
  void prepare_transactions();
  void prepare_statements();
};

// A statement in use: reset when the use ends, however it ends, so that no read stays open
// (an unfinished SELECT would hold its snapshot) and the next use starts afresh.
class Use {
 public:
  Use(const DatabaseHandle& connection, const Statement& statement)
      : connection_(connection), statement_(statement.get()) {}
  Use(const Use&) = delete;
  Use& operator=(const Use&) = delete;
  ~Use() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
  }

  // Binding, in the statement's parameter order. Text is bound without a copy (SQLITE_STATIC:
  // SQLite reads it until the statement is reset, https://sqlite.org/c3ref/bind_blob.html),
  // so what a Use binds must outlive the Use: every caller's text does.
  Use& text(std::string_view value) {
    return check(sqlite3_bind_text(statement_, ++bound_, value.data(), static_cast<int>(value.size()), SQLITE_STATIC));
  }
  Use& integer(long value) { return check(sqlite3_bind_int64(statement_, ++bound_, value)); }
  Use& real(double value) {
    if (std::isnan(value)) return null();
    return check(sqlite3_bind_double(statement_, ++bound_, value));
  }
  Use& real(const std::optional<double>& value) { return value ? real(*value) : null(); }
  Use& null() { return check(sqlite3_bind_null(statement_, ++bound_)); }

  /// Steps a statement that returns no rows. @throws StudyDatabaseError saying `what` failed.
  void done(std::string_view what) {
    if (sqlite3_step(statement_) != SQLITE_DONE) connection_.fail(what);
  }
  /// The same, the message made by `what()` only when it fails.
  template <class What>
  void done_else(const What& what) {
    if (sqlite3_step(statement_) != SQLITE_DONE) connection_.fail(what());
  }
  /// Whether the next row is there. @throws StudyDatabaseError saying `what` failed.
  bool row(std::string_view what) {
    const int status = sqlite3_step(statement_);
    if (status == SQLITE_ROW) {
      read_ = 0;
      return true;
    }
    if (status != SQLITE_DONE) connection_.fail(what);
    return false;
  }

  // Reading the current row, in the statement's column order.
  bool is_null() const { return sqlite3_column_type(statement_, read_) == SQLITE_NULL; }
  std::string text() {
    const auto* bytes = reinterpret_cast<const char*>(sqlite3_column_text(statement_, read_));
    const int size = sqlite3_column_bytes(statement_, read_++);
    return bytes ? std::string(bytes, static_cast<std::size_t>(size)) : std::string();
  }
  std::optional<std::string> optional_text() {
    if (!is_null()) return text();
    ++read_;
    return std::nullopt;
  }
  long integer() { return static_cast<long>(sqlite3_column_int64(statement_, read_++)); }
  std::optional<double> optional_real() {
    if (!is_null()) return sqlite3_column_double(statement_, read_++);
    ++read_;
    return std::nullopt;
  }
  double real() { return optional_real().value_or(std::numeric_limits<double>::quiet_NaN()); }

 private:
  Use& check(int status) {
    if (status != SQLITE_OK) connection_.fail("cannot bind a value");
    return *this;
  }

  const DatabaseHandle& connection_;
  sqlite3_stmt* statement_;
  int bound_ = 0;
  int read_ = 0;
};

// BEGIN IMMEDIATE takes the write lock at once, so a busy database is waited for here, not
// halfway through the rows. Rolled back unless committed.
class Transaction {
 public:
  Transaction(const DatabaseHandle& connection, std::string_view what) : connection_(connection), what_(what) {
    Use(connection_, connection_.begin).done(what_);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction() {
    // Some errors (a full disk, I/O) end the transaction themselves; otherwise undo it.
    if (!committed_ && !sqlite3_get_autocommit(connection_.db.get())) {
      sqlite3_step(connection_.rollback.get());
      sqlite3_reset(connection_.rollback.get());
    }
  }
  void commit() {
    Use(connection_, connection_.commit).done(what_);
    committed_ = true;
  }

 private:
  const DatabaseHandle& connection_;
  std::string_view what_;
  bool committed_ = false;
};

Statement DatabaseHandle::prepare(const char* sql, std::string_view what) const {
  sqlite3_stmt* statement = nullptr;
  const int status = sqlite3_prepare_v3(db.get(), sql, -1, SQLITE_PREPARE_PERSISTENT, &statement, nullptr);
  Statement owned(statement);
  if (status != SQLITE_OK) fail(what);
  return owned;
}

void DatabaseHandle::execute(const char* sql, std::string_view what) const {
  if (sqlite3_exec(db.get(), sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(what);
}

void DatabaseHandle::prepare_transactions() {
  begin = prepare("BEGIN IMMEDIATE", "cannot prepare BEGIN");
  commit = prepare("COMMIT", "cannot prepare COMMIT");
  rollback = prepare("ROLLBACK", "cannot prepare ROLLBACK");
}

// Once the tables exist: a file that lacks one is not a study database.
void DatabaseHandle::prepare_statements() {
  constexpr std::string_view what = "not a whipple study database";
  insert_run = prepare(kInsertRun, what);
  insert_run_cost = prepare(kInsertRunCost, what);
  select_runs = prepare(concat({kSelectRunsFrom, kSelectRunsInOrder}).c_str(), what);
  insert_boundary = prepare(kInsertBoundary, what);
  insert_boundary_cost = prepare(kInsertBoundaryCost, what);
  select_boundaries = prepare(kSelectBoundaries, what);
  select_run_keys = prepare(kSelectRunKeys, what);
  select_boundary_keys = prepare(kSelectBoundaryKeys, what);
}

// SQLITE_OPEN_NOMUTEX: SQLite's multi-thread mode, in which a connection takes no mutex of its
// own on every call (https://sqlite.org/threadsafe.html); a StudyDatabase, the one owner of its
// connection, is used by one thread at a time.
DatabaseHandle connect(const std::filesystem::path& file, int flags) {
  DatabaseHandle handle;
  handle.file = file;
  sqlite3* db = nullptr;
  const int status = sqlite3_open_v2(file.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  handle.db.reset(db);  // a handle comes back even when opening fails; it holds the reason
  if (status != SQLITE_OK) {
    if (!db) fail(file, "cannot open the study database: out of memory");
    handle.fail("cannot open the study database");
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, kBusyMilliseconds);
  handle.prepare_transactions();
  return handle;
}

void use_write_ahead_log(const DatabaseHandle& connection) {
  const Statement pragma = connection.prepare("PRAGMA journal_mode=WAL", "cannot set the journal mode");
  Use use(connection, pragma);
  const std::string mode = use.row("cannot set the journal mode") ? use.text() : std::string();
  if (mode != "wal")
    fail(connection.file, concat({"the file system does not allow write-ahead logging (journal mode \"", mode, "\")"}));
  connection.execute("PRAGMA synchronous=NORMAL", "cannot set synchronous=NORMAL");
}

void write_identity(const DatabaseHandle& connection, const StudyIdentity& identity) {
  constexpr std::string_view what = "cannot write the study's identity";
  const Statement insert = connection.prepare("INSERT INTO study (key, value) VALUES (?, ?)", what);
  const auto put = [&](std::string_view key, std::string_view value) {
    Use(connection, insert).text(key).text(value).done(what);
  };
  put(kMarkerKey, kFormat);
  put("description", identity.description);
  put("description_hash", identity.description_hash);
  put("version", identity.version);
  put("commit", identity.commit);
  put("created", identity.created);
  put("run_count", std::to_string(identity.run_count));
  put("boundary_count", std::to_string(identity.boundary_count));

  const Statement bicycle =
      connection.prepare("INSERT INTO bicycles (position, name, v_d, v_w, v_c) VALUES (?, ?, ?, ?, ?)", what);
  long position = 0;
  for (const BicycleSpeeds& speeds : identity.bicycles)
    Use(connection, bicycle)
        .integer(position++)
        .text(speeds.bicycle)
        .real(speeds.v_d)
        .real(speeds.v_w)
        .real(speeds.v_c)
        .done(what);
}

// Checked before anything else touches the file: a database that is not ours is left as it is.
void check_marker(const DatabaseHandle& connection) {
  constexpr std::string_view what = "not a whipple study database";
  const Statement marker = connection.prepare("SELECT value FROM study WHERE key = ?", what);
  Use use(connection, marker);
  use.text(kMarkerKey);
  if (!use.row(what)) fail(connection.file, what);
  const std::string format = use.text();
  if (format == kFormat1)
    fail(connection.file,
         "a study of format 1, whose runs had a fixed duration and were judged by thresholds at its end; this "
         "whipple decides each run's fate as it goes (docs/studies.md, \"Outcomes\"): run the study again in a "
         "new folder");
  if (format != kFormat)
    fail(connection.file, concat({"a study database of format ", format, "; this whipple reads format ", kFormat}));
}

long count_of(const std::filesystem::path& file, const std::string& key, const std::string& text) {
  long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || text.empty())
    fail(file, concat({"the study's ", key, " is not a whole number: \"", text, "\""}));
  return value;
}

StudyIdentity read_identity(const DatabaseHandle& connection) {
  std::map<std::string, std::string> values;
  {
    constexpr std::string_view what = "cannot read the study's identity";
    const Statement select = connection.prepare("SELECT key, value FROM study", what);
    Use use(connection, select);
    while (use.row(what)) {
      std::string key = use.text();
      values[key] = use.text();
    }
  }
  const auto value = [&](const std::string& key) -> const std::string& {
    const auto found = values.find(key);
    if (found == values.end()) fail(connection.file, concat({"the study's identity has no ", key}));
    return found->second;
  };
  StudyIdentity identity;
  identity.description = value("description");
  identity.description_hash = value("description_hash");
  identity.version = value("version");
  identity.commit = value("commit");
  identity.created = value("created");
  identity.run_count = count_of(connection.file, "run_count", value("run_count"));
  identity.boundary_count = count_of(connection.file, "boundary_count", value("boundary_count"));

  constexpr std::string_view what = "cannot read the bicycles' critical speeds";
  const Statement select = connection.prepare("SELECT name, v_d, v_w, v_c FROM bicycles ORDER BY position", what);
  Use use(connection, select);
  while (use.row(what)) {
    BicycleSpeeds& speeds = identity.bicycles.emplace_back();
    speeds.bicycle = use.text();
    speeds.v_d = use.optional_real();
    speeds.v_w = use.optional_real();
    speeds.v_c = use.optional_real();
  }
  return identity;
}

// Removes what a failed create() made, leaving no half-written study behind.
void remove_database_files(const std::filesystem::path& file) noexcept {
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    std::filesystem::path part = file;
    part += suffix;
    std::filesystem::remove(part, ignored);
  }
}

// Creates the file if it does not exist, atomically: of two processes creating the same study,
// one gets "exists already".
void create_empty_file(const std::filesystem::path& file) {
  const int descriptor = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (descriptor >= 0) {
    ::close(descriptor);
    return;
  }
  const int reason = errno;
  if (reason == EEXIST) fail(file, "a study database exists already; --resume continues it");
  fail(file, concat({"cannot create the study database: ", std::generic_category().message(reason)}));
}

std::optional<Outcome> outcome_named(const DatabaseHandle& connection, std::string_view row,
                                     const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  const std::optional<Outcome> outcome = outcome_from_string(*text);
  if (!outcome) fail(connection.file, concat({row, ": unknown outcome \"", *text, "\""}));
  return outcome;
}

RunRecord read_run(const DatabaseHandle& connection, Use& use) {
  RunRecord record;
  record.run = use.integer();
  record.hash = use.text();
  record.bicycle = use.text();
  record.start.v = use.real();
  record.start.phi = use.real();
  record.start.delta = use.real();
  record.start.phi_dot = use.real();
  record.start.delta_dot = use.real();
  record.start.psi = use.real();
  record.outcome = *outcome_named(connection, concat({"run ", std::to_string(record.run)}), use.text());
  record.message = use.text();
  record.end_time = use.real();
  record.final_speed = use.real();
  record.final_lean = use.real();
  record.final_steer = use.real();
  record.max_abs_lean = use.real();
  record.decided_time = use.optional_real();
  record.fall_time = use.optional_real();
  record.energy_drift = use.real();
  record.holonomic_residual = use.real();
  record.nonholonomic_residual = use.real();
  record.steps = use.integer();
  record.cpu_seconds = use.real();
  return record;
}

std::vector<BoundaryEdge> read_edges(const DatabaseHandle& connection, std::string_view row, const std::string& text) {
  try {
    return edges_from_json(text);
  } catch (const std::invalid_argument& error) {
    fail(connection.file, concat({row, ": ", error.what()}));
  }
}

BoundaryRecord read_boundary(const DatabaseHandle& connection, Use& use) {
  BoundaryRecord record;
  record.task = use.integer();
  record.hash = use.text();
  record.bicycle = use.text();
  record.speed = use.real();
  const std::string row = concat({"boundary task ", std::to_string(record.task)});
  const std::string push = use.text();
  const std::optional<StartQuantity> quantity = start_quantity_from_string(push);
  if (!quantity) fail(connection.file, concat({row, ": unknown push \"", push, "\""}));
  record.push = *quantity;
  record.recovers = use.optional_real();
  record.does_not_recover = use.optional_real();
  record.outcome_above = outcome_named(connection, row, use.optional_text());
  record.edges = read_edges(connection, row, use.text());
  record.converged = use.integer() != 0;
  record.linear_push = use.optional_real();
  record.runs = use.integer();
  record.cpu_seconds = use.real();
  return record;
}

}  // namespace

struct StudyDatabase::Connection : DatabaseHandle {
  explicit Connection(DatabaseHandle handle) : DatabaseHandle(std::move(handle)) {}
};

std::filesystem::path StudyDatabase::file_in(const std::filesystem::path& dir) { return dir / "study.sqlite"; }

StudyDatabase StudyDatabase::create(const std::filesystem::path& dir, StudyIdentity identity) {
  const std::filesystem::path file = file_in(dir);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) fail(dir, concat({"cannot create the study folder: ", error.message()}));
  create_empty_file(file);
  try {
    auto connection = std::make_unique<Connection>(connect(file, SQLITE_OPEN_READWRITE));
    // Pages of 16 KiB, not SQLite's 4 KiB (https://sqlite.org/pragma.html#pragma_page_size),
    // set before the first table and before WAL mode, which fixes it: a batch's rows go to the
    // log in fewer, larger writes, while a commit of a few rows still writes little
    // (docs/performance.md, "Settings chosen by measurement").
    connection->execute("PRAGMA page_size=16384", "cannot set the page size");
    use_write_ahead_log(*connection);
    identity.created = utc_now();
    {
      Transaction transaction(*connection, "cannot create the study database");
      connection->execute(kSchema, "cannot create the study database");
      write_identity(*connection, identity);
      transaction.commit();
    }
    connection->prepare_statements();
    return StudyDatabase(std::move(connection), std::move(identity));
  } catch (...) {
    remove_database_files(file);  // the connection is closed by now: it was unwound first
    throw;
  }
}

StudyDatabase StudyDatabase::open(const std::filesystem::path& dir) {
  auto connection = std::make_unique<Connection>(connect(file_in(dir), SQLITE_OPEN_READWRITE));
  if (sqlite3_db_readonly(connection->db.get(), "main") == 1)
    fail(connection->file, "the study database cannot be written (read-only)");
  check_marker(*connection);
  use_write_ahead_log(*connection);
  StudyIdentity identity = read_identity(*connection);
  connection->prepare_statements();
  return StudyDatabase(std::move(connection), std::move(identity));
}

StudyDatabase::StudyDatabase(std::unique_ptr<Connection> connection, StudyIdentity identity)
    : connection_(std::move(connection)), identity_(std::move(identity)) {}

StudyDatabase::StudyDatabase(StudyDatabase&&) noexcept = default;
StudyDatabase& StudyDatabase::operator=(StudyDatabase&&) noexcept = default;
StudyDatabase::~StudyDatabase() = default;

namespace {

// One row and its processor time, inside the caller's transaction.
void write_row(const DatabaseHandle& connection, const RunRecord& record) {
  const auto what = [&record] { return concat({"cannot insert run ", std::to_string(record.run)}); };
  Use(connection, connection.insert_run)
      .integer(record.run)
      .text(record.hash)
      .text(record.bicycle)
      .real(record.start.v)
      .real(record.start.phi)
      .real(record.start.delta)
      .real(record.start.phi_dot)
      .real(record.start.delta_dot)
      .real(record.start.psi)
      .text(to_string(record.outcome))
      .text(record.message)
      .real(record.end_time)
      .real(record.final_speed)
      .real(record.final_lean)
      .real(record.final_steer)
      .real(record.max_abs_lean)
      .real(record.decided_time)
      .real(record.fall_time)
      .real(record.energy_drift)
      .real(record.holonomic_residual)
      .real(record.nonholonomic_residual)
      .integer(record.steps)
      .done_else(what);
  Use(connection, connection.insert_run_cost).integer(record.run).real(record.cpu_seconds).done_else(what);
}

void write_row(const DatabaseHandle& connection, const BoundaryRecord& record) {
  const std::string what = concat({"cannot insert boundary task ", std::to_string(record.task)});
  Use use(connection, connection.insert_boundary);
  use.integer(record.task)
      .text(record.hash)
      .text(record.bicycle)
      .real(record.speed)
      .text(to_string(record.push))
      .real(record.recovers)
      .real(record.does_not_recover);
  if (record.outcome_above)
    use.text(to_string(*record.outcome_above));
  else
    use.null();
  const std::string edges = edges_json(record.edges);  // bound until the Use ends
  use.text(edges).integer(record.converged ? 1 : 0).real(record.linear_push).integer(record.runs).done(what);
  Use(connection, connection.insert_boundary_cost).integer(record.task).real(record.cpu_seconds).done(what);
}

}  // namespace

void StudyDatabase::insert(const RunRecord& record) { insert(std::span<const RunRecord>(&record, 1), {}); }

void StudyDatabase::insert(const BoundaryRecord& record) { insert({}, std::span<const BoundaryRecord>(&record, 1)); }

void StudyDatabase::insert(std::span<const RunRecord> runs, std::span<const BoundaryRecord> boundaries) {
  const DatabaseHandle& connection = *connection_;
  constexpr std::string_view what = "cannot insert the rows";
  Transaction transaction(connection, what);
  for (const RunRecord& record : runs) write_row(connection, record);
  for (const BoundaryRecord& record : boundaries) write_row(connection, record);
  transaction.commit();
}

std::vector<RunRecord> StudyDatabase::runs() const {
  std::vector<RunRecord> records;
  for_each_run([&records](const RunRecord& record) { records.push_back(record); });
  return records;
}

void StudyDatabase::for_each_run(const std::function<void(const RunRecord&)>& visit, const std::string& where) const {
  const DatabaseHandle& connection = *connection_;
  Statement filtered;
  if (!where.empty()) {
    const std::string what = concat({"the filter \"", where, "\" is not an SQL expression on the runs' columns"});
    const std::string sql = concat({kSelectRunsFrom, " WHERE (", where, ")", kSelectRunsInOrder});
    sqlite3_stmt* statement = nullptr;
    const char* tail = nullptr;
    const int status = sqlite3_prepare_v2(connection.db.get(), sql.c_str(), -1, &statement, &tail);
    filtered.reset(statement);
    if (status != SQLITE_OK) connection.fail(what);
    // One read-only statement: nothing after the expression, nothing it could change.
    if (std::string_view(tail).find_first_not_of(" \t\n") != std::string_view::npos ||
        !sqlite3_stmt_readonly(statement))
      fail(connection.file, what);
  }
  Use use(connection, where.empty() ? connection.select_runs : filtered);
  while (use.row("cannot read the runs")) visit(read_run(connection, use));
}

long StudyDatabase::row_counts(std::array<long, kOutcomeCount>& outcomes, long& boundaries) const {
  const DatabaseHandle& connection = *connection_;
  constexpr std::string_view what = "cannot count the rows";
  long total = 0;
  outcomes.fill(0);
  {
    const Statement count = connection.prepare("SELECT outcome, COUNT(*) FROM runs GROUP BY outcome", what);
    Use use(connection, count);
    while (use.row(what)) {
      const std::string name = use.text();
      const long n = use.integer();
      const std::optional<Outcome> outcome = outcome_named(connection, "runs", name);
      outcomes[static_cast<std::size_t>(*outcome)] = n;
      total += n;
    }
  }
  const Statement count = connection.prepare("SELECT COUNT(*) FROM boundary", what);
  Use use(connection, count);
  boundaries = use.row(what) ? use.integer() : 0;
  return total;
}

void StudyDatabase::for_each_run_key(const std::function<void(const RowKey&)>& visit) const {
  Use use(*connection_, connection_->select_run_keys);
  RowKey key;
  while (use.row("cannot read the runs")) {
    key.index = use.integer();
    key.hash = use.text();
    key.outcome = *outcome_named(*connection_, concat({"run ", std::to_string(key.index)}), use.text());
    visit(key);
  }
}

void StudyDatabase::for_each_boundary_key(const std::function<void(const RowKey&)>& visit) const {
  Use use(*connection_, connection_->select_boundary_keys);
  RowKey key;
  while (use.row("cannot read the boundary")) {
    key.index = use.integer();
    key.hash = use.text();
    visit(key);
  }
}

std::vector<BoundaryRecord> StudyDatabase::boundaries() const {
  std::vector<BoundaryRecord> records;
  Use use(*connection_, connection_->select_boundaries);
  while (use.row("cannot read the boundary")) records.push_back(read_boundary(*connection_, use));
  return records;
}

}  // namespace whipple::study
