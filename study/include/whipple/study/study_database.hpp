// The SQLite database of a study, DIR/study.sqlite: the study's identity (its description,
// the whipple version and commit, the date), the linear critical speeds of its bicycles, one
// row per finished run and per finished boundary speed. WAL journal mode, and the rows of each
// insert() committed in one transaction, so a study killed at any moment loses at most the
// rows not yet handed to insert(). Schema and units: docs/studies.md, "The database".
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "whipple/common/error.hpp"
#include "whipple/study/study_records.hpp"

struct sqlite3;

namespace whipple::study {

/// A database that cannot be created, opened, read or written, or that is not a whipple
/// study; the message names the file and SQLite's reason.
class StudyDatabaseError : public InputError {
 public:
  using InputError::InputError;
};

/// The linear model's critical speeds of one bicycle (whipple::critical_speeds), drawn on
/// the study's figures; nullopt where the bicycle has none in the search range.
struct BicycleSpeeds {
  std::string bicycle;        ///< the bicycle's name in the study
  std::optional<double> v_d;  ///< weave appears [m/s]
  std::optional<double> v_w;  ///< weave speed [m/s]
  std::optional<double> v_c;  ///< capsize speed [m/s]
};

/// What a study is: written once when the database is created, compared on resume.
struct StudyIdentity {
  std::string description;              ///< the description as canonical JSON (study_description.hpp)
  std::string description_hash;         ///< 16 hex digits of description and version
  std::string version;                  ///< whipple's version (WHIPPLE_VERSION)
  std::string commit;                   ///< the commit whipple was built from (WHIPPLE_COMMIT)
  std::string created;                  ///< UTC date and time of creation, ISO 8601 (set by create())
  long run_count{};                     ///< runs of the grid or sample
  long boundary_count{};                ///< (bicycle, speed) pairs of the boundary search
  std::vector<BicycleSpeeds> bicycles;  ///< in the study's order
};

/// What resuming needs of a row present: its index, hash and (runs) outcome.
struct RowKey {
  long index{};
  std::string hash;
  Outcome outcome = Outcome::failed;  ///< runs only
};

/// One connection to a study's database, for one thread at a time (it may pass between
/// threads, but no two may use it at once).
class StudyDatabase {
 public:
  /// The database file of the study folder `dir`.
  static std::filesystem::path file_in(const std::filesystem::path& dir);

  /// Creates `dir` (and its parents) if missing and a new database in it holding `identity`
  /// (its `created` is set here).
  /// @throws StudyDatabaseError if the file exists already or cannot be created.
  static StudyDatabase create(const std::filesystem::path& dir, StudyIdentity identity);

  /// Opens the database of an existing study folder for reading and writing.
  /// @throws StudyDatabaseError if there is none, or it is not a whipple study database.
  static StudyDatabase open(const std::filesystem::path& dir);

  StudyDatabase(StudyDatabase&&) noexcept;
  StudyDatabase& operator=(StudyDatabase&&) noexcept;
  ~StudyDatabase();

  const StudyIdentity& identity() const { return identity_; }

  /// Commits one run's row. @throws StudyDatabaseError if it cannot be written (a row of
  /// that index already present included).
  void insert(const RunRecord& record);
  /// Commits one boundary speed's row. @throws StudyDatabaseError as insert(RunRecord).
  void insert(const BoundaryRecord& record);
  /// Commits the rows in one transaction: all of them, or (on an error) none.
  /// @throws StudyDatabaseError naming the first row that cannot be written.
  void insert(std::span<const RunRecord> runs, std::span<const BoundaryRecord> boundaries);

  /// The run rows present, ordered by run index. Every double comes back with the bits it
  /// was inserted with, except that a NaN (stored as NULL) comes back as a quiet NaN, or as
  /// absent in an optional field.
  /// @throws StudyDatabaseError if the rows cannot be read.
  std::vector<RunRecord> runs() const;
  /// Each run row present, ordered by run index, read one at a time from a cursor (constant
  /// memory whatever the study's size), as runs() reads them; with `where`, only the rows
  /// for which that SQL expression over the columns of `runs` and `cpu_seconds` holds, for
  /// example "outcome = 'recovered' AND speed BETWEEN 4 AND 6".
  /// @throws StudyDatabaseError as runs(), and naming `where` when it is not one read-only
  ///   SQL expression on those columns.
  void for_each_run(const std::function<void(const RunRecord&)>& visit, const std::string& where = {}) const;
  /// The boundary rows present, ordered by task index. @throws StudyDatabaseError as runs().
  std::vector<BoundaryRecord> boundaries() const;

  /// The run rows present, counted by SQL without reading them: the total returned, each
  /// outcome's count in `outcomes` (by its value), the boundary rows in `boundaries`.
  /// @throws StudyDatabaseError as runs().
  long row_counts(std::array<long, kOutcomeCount>& outcomes, long& boundaries) const;

  /// The key of each run row present, ordered by run index, read one at a time from a cursor
  /// (without reading whole rows; constant memory whatever the study's size).
  /// @throws StudyDatabaseError as runs().
  void for_each_run_key(const std::function<void(const RowKey&)>& visit) const;
  /// The key of each boundary row present, ordered by task index, as for_each_run_key.
  void for_each_boundary_key(const std::function<void(const RowKey&)>& visit) const;

 private:
  struct Connection;  // the sqlite3 handle, closed by its destructor
  StudyDatabase(std::unique_ptr<Connection> connection, StudyIdentity identity);
  std::unique_ptr<Connection> connection_;
  StudyIdentity identity_;
};

}  // namespace whipple::study
