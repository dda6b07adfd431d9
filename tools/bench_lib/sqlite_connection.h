#pragma once
/// @file sqlite_connection.h
/// A minimal RAII wrapper of the SQLite C API: a connection and prepared statements.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace lesplan::bench {

/// A value of a column: NULL, integer, real or text.
using SqlValue = std::variant<std::monostate, std::int64_t, double, std::string>;

class SqliteStatement final {
 public:
  SqliteStatement(sqlite3* db, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  /// Binds the 1-based parameter `index`; non-finite doubles are bound as NULL.
  SqliteStatement& bind(int index, const SqlValue& value);
  /// Steps once; true while a row is available.
  bool step();
  /// Runs to completion and resets, keeping the bindings.
  void run();
  void reset();
  [[nodiscard]] int columnCount() const;
  [[nodiscard]] std::string columnName(int i) const;
  [[nodiscard]] SqlValue column(int i) const;
  [[nodiscard]] bool isNull(int i) const;
  [[nodiscard]] std::int64_t columnInt(int i) const;
  [[nodiscard]] double columnDouble(int i) const;
  [[nodiscard]] std::string columnText(int i) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

class SqliteConnection final {
 public:
  /// How a file is opened: for reading and writing (kCreate: created when missing), or for
  /// reading only (SQLITE_OPEN_READONLY: nothing this connection does writes the file).
  enum class Mode { kReadWrite, kCreate, kReadOnly };

  /// Opens the database file in `mode`; throws Error naming it on failure.
  SqliteConnection(const std::string& path, Mode mode);
  /// Opens (creating when `create`) the database file for reading and writing.
  SqliteConnection(const std::string& path, bool create)
      : SqliteConnection(path, create ? Mode::kCreate : Mode::kReadWrite) {}
  ~SqliteConnection();
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;

  void exec(const std::string& sql);
  /// Replaces this database's content by a copy of the database file `path` (SQLite's backup
  /// API; the file is opened read-only and left as it is).
  void copyFrom(const std::string& path);
  [[nodiscard]] SqliteStatement prepare(const std::string& sql) { return {db_, sql}; }
  [[nodiscard]] std::int64_t lastInsertId() const;
  /// Names of the columns of `table` (PRAGMA table_info), in order, with their declared types.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> columns(const std::string& table);
  [[nodiscard]] const std::string& path() const { return path_; }
  /// True when the file was opened for reading only (Mode::kReadOnly, or a write-protected file
  /// or directory).
  [[nodiscard]] bool readOnly() const;
  /// How long a statement waits for another connection's lock before it fails with "database is
  /// locked" (kBusyTimeoutMs from open).
  void setBusyTimeout(int milliseconds);

  static constexpr int kBusyTimeoutMs = 10000;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

/// BEGIN IMMEDIATE ... COMMIT; rolls back when destroyed uncommitted.
class SqliteTransaction final {
 public:
  explicit SqliteTransaction(SqliteConnection& db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  void commit();

 private:
  SqliteConnection& db_;
  bool done_ = false;
};

}  // namespace lesplan::bench
