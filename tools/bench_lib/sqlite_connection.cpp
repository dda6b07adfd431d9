#include "bench_lib/sqlite_connection.h"

#include <sqlite3.h>

#include <cmath>

#include "lesplan/core/types.h"

namespace lesplan::bench {

SqliteStatement::SqliteStatement(sqlite3* db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
    throw Error("SQLite: " + std::string(sqlite3_errmsg(db)) + " in: " + sql);
  }
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

SqliteStatement& SqliteStatement::bind(int index, const SqlValue& value) {
  int rc = SQLITE_OK;
  if (const auto* i = std::get_if<std::int64_t>(&value)) {
    rc = sqlite3_bind_int64(stmt_, index, *i);
  } else if (const auto* d = std::get_if<double>(&value)) {
    rc =
        std::isfinite(*d) ? sqlite3_bind_double(stmt_, index, *d) : sqlite3_bind_null(stmt_, index);
  } else if (const auto* s = std::get_if<std::string>(&value)) {
    rc = sqlite3_bind_text(stmt_, index, s->c_str(), static_cast<int>(s->size()), SQLITE_TRANSIENT);
  } else {
    rc = sqlite3_bind_null(stmt_, index);
  }
  if (rc != SQLITE_OK) throw Error("SQLite bind: " + std::string(sqlite3_errmsg(db_)));
  return *this;
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const char* file = sqlite3_db_filename(db_, "main");
  throw Error("SQLite (" + std::string(file && *file ? file : ":memory:") +
              "): " + sqlite3_errmsg(db_));
}

void SqliteStatement::run() {
  while (step()) {
  }
  reset();
}

void SqliteStatement::reset() { sqlite3_reset(stmt_); }

int SqliteStatement::columnCount() const { return sqlite3_column_count(stmt_); }

std::string SqliteStatement::columnName(int i) const { return sqlite3_column_name(stmt_, i); }

SqlValue SqliteStatement::column(int i) const {
  switch (sqlite3_column_type(stmt_, i)) {
    case SQLITE_INTEGER:
      return static_cast<std::int64_t>(sqlite3_column_int64(stmt_, i));
    case SQLITE_FLOAT:
      return sqlite3_column_double(stmt_, i);
    case SQLITE_NULL:
      return std::monostate{};
    default:
      return columnText(i);
  }
}

bool SqliteStatement::isNull(int i) const { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }

std::int64_t SqliteStatement::columnInt(int i) const { return sqlite3_column_int64(stmt_, i); }

double SqliteStatement::columnDouble(int i) const {
  return isNull(i) ? kInfinity : sqlite3_column_double(stmt_, i);
}

std::string SqliteStatement::columnText(int i) const {
  const unsigned char* t = sqlite3_column_text(stmt_, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

SqliteConnection::SqliteConnection(const std::string& path, Mode mode) : path_(path) {
  const int flags = mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY
                    : mode == Mode::kCreate ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE
                                            : SQLITE_OPEN_READWRITE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw Error("cannot open database '" + path + "': " + msg);
  }
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  exec("PRAGMA foreign_keys = ON");
}

SqliteConnection::~SqliteConnection() { sqlite3_close(db_); }

void SqliteConnection::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw Error("SQLite (" + path_ + "): " + msg);
  }
}

bool SqliteConnection::readOnly() const { return sqlite3_db_readonly(db_, "main") == 1; }

void SqliteConnection::setBusyTimeout(int milliseconds) { sqlite3_busy_timeout(db_, milliseconds); }

void SqliteConnection::copyFrom(const std::string& path) {
  sqlite3* source = nullptr;
  if (sqlite3_open_v2(path.c_str(), &source, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string msg = source ? sqlite3_errmsg(source) : "out of memory";
    sqlite3_close(source);
    throw Error("cannot open database '" + path + "': " + msg);
  }
  sqlite3_busy_timeout(source, kBusyTimeoutMs);
  sqlite3_backup* backup = sqlite3_backup_init(db_, "main", source, "main");
  const int rc = backup ? sqlite3_backup_step(backup, -1) : sqlite3_errcode(db_);
  sqlite3_backup_finish(backup);
  const std::string msg = rc == SQLITE_DONE ? "" : sqlite3_errstr(rc);
  sqlite3_close(source);
  if (!msg.empty()) throw Error("SQLite: cannot copy '" + path + "': " + msg);
}

std::int64_t SqliteConnection::lastInsertId() const { return sqlite3_last_insert_rowid(db_); }

std::vector<std::pair<std::string, std::string>> SqliteConnection::columns(
    const std::string& table) {
  SqliteStatement s(db_, "PRAGMA table_info(" + table + ")");
  std::vector<std::pair<std::string, std::string>> out;
  while (s.step()) out.emplace_back(s.columnText(1), s.columnText(2));
  return out;
}

SqliteTransaction::SqliteTransaction(SqliteConnection& db) : db_(db) {
  db_.exec("BEGIN IMMEDIATE");
}

SqliteTransaction::~SqliteTransaction() {
  if (!done_) {
    try {
      db_.exec("ROLLBACK");
    } catch (...) {
    }
  }
}

void SqliteTransaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace lesplan::bench
