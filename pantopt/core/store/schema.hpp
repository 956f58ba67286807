// Internal to pantopt::core (the results store): the schema, its migrations, and the checks made
// when a file is opened.
//
// A pantopt store is recognised by its PRAGMA application_id; its schema version is PRAGMA
// user_version. open_store() refuses files that are not SQLite, SQLite files of another program and
// stores newer than this build, each time naming the path; it then sets WAL, foreign keys and full
// sync, and applies the missing migrations, each in one transaction.
//
//   store::Database db(path, 10000);
//   int version = store::open_store(db);  // == store::latest_schema_version()
#pragma once

#include "pantopt/core/store/sqlite.hpp"

namespace pantopt::store {

// "PANT": marks the file as a pantopt results store.
inline constexpr int kApplicationId = 0x50414E54;

int latest_schema_version();

// Checks, configures and migrates the connection; returns the schema version now in the file.
int open_store(Database& db);
// open_store() of a file that must hold a store already: throws pantopt::Error naming the path,
// having written nothing, when the file is empty (a new file open_store() would make a store).
int open_existing_store(Database& db);
// Checks a read-only connection (no configuration, no migration): throws pantopt::Error when the
// file is not a pantopt store, is new and empty, or has another schema version than this build's.
int open_store_read_only(Database& db);
// The check open_store() starts with, alone (it reads only): throws pantopt::Error naming the path
// when the file is not SQLite, is another program's SQLite file, or is a store newer than this
// build. A new, empty file passes.
void check_identity(Database& db);

}  // namespace pantopt::store
