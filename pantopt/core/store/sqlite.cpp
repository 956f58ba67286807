#include "pantopt/core/store/sqlite.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"

namespace pantopt::store {

void Database::Close::operator()(sqlite3* db) const { sqlite3_close_v2(db); }

Database::Database(const std::string& path, int busy_timeout_ms) : path_(path) {
  check_regular_if_present(path, "results store");  // a FIFO: "disk I/O error"
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  db_.reset(raw);  // sqlite hands out a handle (to report the error) even when opening fails
  if (rc != SQLITE_OK) {
    if (!db_) throw Error(path + ": cannot open results store: out of memory");
    fail("cannot open results store");
  }
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, busy_timeout_ms);
}

namespace {

// "file:" URI of a path: '%', '?' and '#' escaped.
std::string file_uri(const std::string& path, const std::string& query) {
  std::string uri = "file:";
  for (char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", static_cast<unsigned char>(c));
      uri += escaped;
    } else {
      uri += c;
    }
  }
  return uri + "?" + query;
}

}  // namespace

Database::Database(const std::string& path, int busy_timeout_ms, ReadOnly mode)
    : path_(path), read_only_(true) {
  check_regular_if_present(path, "results store");  // SQLite's read-only open blocks on a FIFO
  constexpr int flags = SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
  const std::vector<const char*> queries =
      mode.immutable ? std::vector<const char*>{"mode=ro&immutable=1"}
                     : std::vector<const char*>{"mode=ro", "mode=ro&immutable=1"};
  for (const char* query : queries) {
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(file_uri(path, query).c_str(), &raw, flags, nullptr);
    db_.reset(raw);
    if (!db_) throw Error(path + ": cannot open results store: out of memory");
    if (rc == SQLITE_OK) {
      sqlite3_extended_result_codes(raw, 1);
      sqlite3_busy_timeout(raw, busy_timeout_ms);
      // The first read is where a WAL file without its -shm fails.
      if (sqlite3_exec(raw, "SELECT count(*) FROM sqlite_schema", nullptr, nullptr, nullptr) ==
          SQLITE_OK)
        return;
    }
  }
  fail("cannot open results store read-only");
}

void Database::exec(const std::string& sql, const std::string& what) {
  if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) fail(what);
}

void Database::fail(const std::string& what) const {
  failure_code_ = sqlite3_extended_errcode(db_.get());
  std::string hint;
  if ((failure_code_ & 0xff) == SQLITE_CANTOPEN)
    hint = " (does its folder exist, and may this user write there?)";
  else if ((failure_code_ & 0xff) == SQLITE_NOTADB)
    hint = " (so not a pantopt results store)";
  else if ((failure_code_ & 0xff) == SQLITE_READONLY)
    // A read of the store while it was read-only leaves its WAL companions with its mode then.
    for (const char* suffix : {"-shm", "-wal"}) {
      const std::string companion = path_ + suffix;
      if (::access(path_.c_str(), W_OK) == 0 && ::access(companion.c_str(), F_OK) == 0 &&
          ::access(companion.c_str(), W_OK) != 0) {
        hint = " (the store is writable but " + companion +
               " is not: made by a read of the store while it was read-only; with no pantopt "
               "using the store, delete it or make it writable)";
        break;
      }
    }
  throw Error(path_ + ": " + what + ": " + sqlite3_errmsg(db_.get()) + hint);
}

std::int64_t Database::changes() const { return sqlite3_changes64(db_.get()); }

void Statement::Finalize::operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }

Statement::Statement(Database& db, const std::string& sql) : db_(&db), sql_(sql) {
  sqlite3_stmt* raw = nullptr;
  const int rc = sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &raw, nullptr);
  statement_.reset(raw);
  if (rc != SQLITE_OK) db.fail("preparing '" + sql + "'");
}

int Statement::parameter(const char* name) const {
  const int index = sqlite3_bind_parameter_index(statement_.get(), name);
  if (index == 0)
    throw Error(db_->path() + ": internal error: no parameter " + name + " in '" + sql_ + "'");
  return index;
}

void Statement::check_bind(int rc, const char* name) const {
  if (rc != SQLITE_OK) db_->fail(std::string("binding ") + name);
}

Statement& Statement::bind(const char* name, std::int64_t value) {
  check_bind(sqlite3_bind_int64(statement_.get(), parameter(name), value), name);
  return *this;
}

Statement& Statement::bind(const char* name, double value) {
  check_bind(sqlite3_bind_double(statement_.get(), parameter(name), value), name);
  return *this;
}

Statement& Statement::bind(const char* name, const std::string& value) {
  check_bind(sqlite3_bind_text64(statement_.get(), parameter(name), value.data(), value.size(),
                                 SQLITE_TRANSIENT, SQLITE_UTF8),
             name);
  return *this;
}

Statement& Statement::bind(const char* name, const std::optional<double>& value) {
  if (value) return bind(name, *value);
  check_bind(sqlite3_bind_null(statement_.get(), parameter(name)), name);
  return *this;
}

Statement& Statement::bind(const char* name, const std::optional<std::int64_t>& value) {
  if (value) return bind(name, *value);
  check_bind(sqlite3_bind_null(statement_.get(), parameter(name)), name);
  return *this;
}

bool Statement::step(const std::string& what) {
  const int rc = sqlite3_step(statement_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_->fail(what);
}

void Statement::run(const std::string& what) {
  while (step(what)) {
  }
}

bool Statement::is_null(int column) const {
  return sqlite3_column_type(statement_.get(), column) == SQLITE_NULL;
}

std::int64_t Statement::integer(int column) const {
  return sqlite3_column_int64(statement_.get(), column);
}

double Statement::real(int column) const { return sqlite3_column_double(statement_.get(), column); }

std::optional<double> Statement::optional_real(int column) const {
  if (is_null(column)) return std::nullopt;
  return real(column);
}

std::string Statement::text(int column) const {
  const unsigned char* text = sqlite3_column_text(statement_.get(), column);
  if (!text) return {};
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<std::size_t>(sqlite3_column_bytes(statement_.get(), column)));
}

Transaction::Transaction(Database& db)
    : db_(&db), nested_(sqlite3_get_autocommit(db.handle()) == 0) {
  db.exec(nested_ ? "SAVEPOINT pantopt_nested" : "BEGIN IMMEDIATE", "starting a write transaction");
}

Transaction::~Transaction() {
  if (!open_) return;
  if (nested_)
    sqlite3_exec(db_->handle(), "ROLLBACK TO pantopt_nested; RELEASE pantopt_nested", nullptr,
                 nullptr, nullptr);
  else
    sqlite3_exec(db_->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  db_->exec(nested_ ? "RELEASE pantopt_nested" : "COMMIT", "committing");
  open_ = false;
}

}  // namespace pantopt::store
