// Internal to pantopt::core (the results store): thin RAII wrappers over the sqlite3 C API.
//
// Database owns a connection, Statement a prepared statement (bound by parameter name), Transaction
// a BEGIN IMMEDIATE ... COMMIT that rolls back when left by an exception (inside another
// transaction: a SAVEPOINT, so that the outer one decides; ResultsStore::in_one_transaction). Every
// failure throws pantopt::Error as "<path>: <what>: <sqlite message>". <sqlite3.h> stays in
// sqlite.cpp.
//
//   store::Database db("study.db", 10000);
//   store::Transaction tx(db);
//   store::Statement insert(db, "INSERT INTO campaigns (name) VALUES (:name)");
//   insert.bind(":name", "paper").run("adding campaign 'paper'");
//   tx.commit();
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace pantopt::store {

class Database {
 public:
  // Opens read-write, creating the file when it does not exist. A statement that finds the file
  // locked by another connection retries for up to busy_timeout_ms before failing.
  Database(const std::string& path, int busy_timeout_ms);
  // Opens an existing file read-only (SQLITE_OPEN_READONLY, URI mode=ro); when SQLite cannot
  // read it so (a WAL file whose -shm cannot be created in a read-only folder), as immutable.
  // With `immutable`, as immutable only: SQLite then makes no -wal or -shm file beside it (for a
  // file with no -wal, whose main file holds every commit).
  struct ReadOnly {
    bool immutable = false;
  };
  Database(const std::string& path, int busy_timeout_ms, ReadOnly);
  bool read_only() const { return read_only_; }

  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_.get(); }

  // Runs one or more statements that return no rows.
  void exec(const std::string& sql, const std::string& what);
  // Throws "<path>: <what>: <sqlite's message for the last failure>".
  [[noreturn]] void fail(const std::string& what) const;
  // The extended result code of the last fail() (SQLITE_CONSTRAINT_FOREIGNKEY, ...), kept apart
  // from SQLite's own so that the statements finalised while the exception unwinds cannot reset it.
  int last_error_code() const { return failure_code_; }
  std::int64_t changes() const;

 private:
  struct Close {
    void operator()(sqlite3* db) const;
  };
  std::string path_;
  std::unique_ptr<sqlite3, Close> db_;
  mutable int failure_code_ = 0;
  bool read_only_ = false;
};

class Statement {
 public:
  Statement(Database& db, const std::string& sql);

  Statement& bind(const char* name, std::int64_t value);
  Statement& bind(const char* name, double value);
  Statement& bind(const char* name, const std::string& value);
  Statement& bind(const char* name, const std::optional<double>& value);
  Statement& bind(const char* name, const std::optional<std::int64_t>& value);

  // True while there is a row to read; false when done. `what` names the action in errors.
  bool step(const std::string& what);
  // Steps to completion, expecting no rows.
  void run(const std::string& what);

  bool is_null(int column) const;
  std::int64_t integer(int column) const;
  double real(int column) const;
  std::optional<double> optional_real(int column) const;
  std::string text(int column) const;

 private:
  struct Finalize {
    void operator()(sqlite3_stmt* statement) const;
  };
  int parameter(const char* name) const;
  void check_bind(int rc, const char* name) const;

  Database* db_;
  std::string sql_;
  std::unique_ptr<sqlite3_stmt, Finalize> statement_;
};

// BEGIN IMMEDIATE on construction (waits up to the busy timeout for other writers); commit() makes
// it durable; destruction without commit() rolls back.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit();

 private:
  Database* db_;
  bool open_ = true;
  bool nested_ = false;  // a SAVEPOINT inside an outer transaction
};

}  // namespace pantopt::store
