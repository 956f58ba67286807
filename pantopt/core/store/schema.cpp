#include "pantopt/core/store/schema.hpp"

#include <cstdio>
#include <iterator>
#include <string>

#include "pantopt/core/error.hpp"

namespace pantopt::store {
namespace {

// One entry per schema version, applied in order to bring a file from version - 1 to version.
// A later change of the schema is a new entry here (ALTER TABLE ..., CREATE INDEX ...), never an
// edit of an old one: files written by earlier builds depend on them.
struct Migration {
  int version;
  const char* sql;
};

const Migration kMigrations[] = {
    {1, R"sql(
CREATE TABLE campaigns (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  spec_text TEXT NOT NULL,
  spec_hash TEXT NOT NULL,
  created_at TEXT NOT NULL
);
CREATE TABLE evaluations (
  id INTEGER PRIMARY KEY,
  campaign_id INTEGER NOT NULL REFERENCES campaigns(id) ON DELETE CASCADE,
  point_key TEXT NOT NULL,
  angle_deg REAL,
  direction TEXT NOT NULL CHECK (direction IN ('downstream', 'upstream')),
  speed_kmh REAL NOT NULL,
  fingerprint TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('pending', 'ok', 'failed')),
  uplift_N REAL,
  baffle_lift_N REAL,
  outputs_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(outputs_json)),
  components_json TEXT NOT NULL DEFAULT '',
  source TEXT NOT NULL DEFAULT '',
  message TEXT NOT NULL DEFAULT '',
  started_at TEXT NOT NULL DEFAULT '',
  finished_at TEXT NOT NULL DEFAULT '',
  attempt INTEGER NOT NULL DEFAULT 1,
  run_dir TEXT NOT NULL DEFAULT '',
  UNIQUE (campaign_id, point_key, fingerprint)
);
CREATE INDEX evaluations_by_speed ON evaluations (speed_kmh);
CREATE TABLE fits (
  id INTEGER PRIMARY KEY,
  campaign_id INTEGER REFERENCES campaigns(id) ON DELETE CASCADE,
  direction TEXT NOT NULL,
  model TEXT NOT NULL,
  summary_json TEXT NOT NULL CHECK (json_valid(summary_json)),
  created_at TEXT NOT NULL
);
CREATE TABLE optima (
  id INTEGER PRIMARY KEY,
  campaign_id INTEGER REFERENCES campaigns(id) ON DELETE CASCADE,
  model TEXT NOT NULL,
  speed_kmh REAL NOT NULL,
  optimum_json TEXT NOT NULL CHECK (json_valid(optimum_json)),
  created_at TEXT NOT NULL
);
)sql"},
    // The executor's id of the job evaluating a pending row (a Slurm job id, "local-3"), so that a
    // resumed campaign can re-attach to it; NULL for rows written before version 2 or imported.
    {2, R"sql(
ALTER TABLE evaluations ADD COLUMN job_id TEXT;
)sql"},
    // Replicates: repeated runs of one point (noise) are distinct rows, numbered 0, 1, ... by
    // import; the unique key gains the replicate index, which SQLite can only do by rebuilding
    // the table. Every existing row becomes replicate 0 and keeps its id.
    {3, R"sql(
CREATE TABLE evaluations_v3 (
  id INTEGER PRIMARY KEY,
  campaign_id INTEGER NOT NULL REFERENCES campaigns(id) ON DELETE CASCADE,
  point_key TEXT NOT NULL,
  angle_deg REAL,
  direction TEXT NOT NULL CHECK (direction IN ('downstream', 'upstream')),
  speed_kmh REAL NOT NULL,
  fingerprint TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('pending', 'ok', 'failed')),
  uplift_N REAL,
  baffle_lift_N REAL,
  outputs_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(outputs_json)),
  components_json TEXT NOT NULL DEFAULT '',
  source TEXT NOT NULL DEFAULT '',
  message TEXT NOT NULL DEFAULT '',
  started_at TEXT NOT NULL DEFAULT '',
  finished_at TEXT NOT NULL DEFAULT '',
  attempt INTEGER NOT NULL DEFAULT 1,
  run_dir TEXT NOT NULL DEFAULT '',
  job_id TEXT,
  replicate INTEGER NOT NULL DEFAULT 0 CHECK (replicate >= 0),
  UNIQUE (campaign_id, point_key, fingerprint, replicate)
);
INSERT INTO evaluations_v3 (id, campaign_id, point_key, angle_deg, direction, speed_kmh,
                            fingerprint, status, uplift_N, baffle_lift_N, outputs_json,
                            components_json, source, message, started_at, finished_at, attempt,
                            run_dir, job_id)
SELECT id, campaign_id, point_key, angle_deg, direction, speed_kmh, fingerprint, status, uplift_N,
       baffle_lift_N, outputs_json, components_json, source, message, started_at, finished_at,
       attempt, run_dir, job_id
FROM evaluations;
DROP TABLE evaluations;
ALTER TABLE evaluations_v3 RENAME TO evaluations;
CREATE INDEX evaluations_by_speed ON evaluations (speed_kmh);
)sql"},
};

std::int64_t pragma_integer(Database& db, const std::string& pragma, const std::string& what) {
  Statement statement(db, "PRAGMA " + pragma);
  if (!statement.step(what)) db.fail(what + ": PRAGMA " + pragma + " returned nothing");
  return statement.integer(0);
}

std::string pragma_text(Database& db, const std::string& pragma, const std::string& what) {
  Statement statement(db, "PRAGMA " + pragma);
  if (!statement.step(what)) throw Error(db.path() + ": " + what + ": no answer");
  return statement.text(0);
}

}  // namespace

// Refuses what this build must not open or change; runs before anything is written.
void check_identity(Database& db) {
  const std::string what = "opening results store";
  const std::int64_t application_id = pragma_integer(db, "application_id", what);
  const std::int64_t version = pragma_integer(db, "user_version", what);
  if (application_id == kApplicationId) {
    if (version > latest_schema_version())
      throw Error(db.path() + ": results store has schema version " + std::to_string(version) +
                  ", newer than this build of pantopt supports (" +
                  std::to_string(latest_schema_version()) +
                  "); open it with a newer pantopt, or give another file");
    return;
  }
  Statement tables(db, "SELECT count(*) FROM sqlite_schema");
  tables.step(what);
  const std::int64_t objects = tables.integer(0);
  if (application_id == 0 && version == 0 && objects == 0) return;  // new, empty file
  char id[16];
  std::snprintf(id, sizeof id, "0x%08llX", static_cast<unsigned long long>(application_id));
  throw Error(db.path() + ": an SQLite database but not a pantopt results store (application_id " +
              id + ", " + std::to_string(objects) +
              " schema objects); give the path of a pantopt store or of a new file");
}

namespace {

void configure(Database& db) {
  const std::string mode = pragma_text(db, "journal_mode = WAL", "switching to WAL journal mode");
  if (mode != "wal")
    throw Error(db.path() + ": cannot use WAL journal mode (SQLite kept '" + mode +
                "'); put the store on a local file system");
  db.exec("PRAGMA foreign_keys = ON", "enabling foreign keys");
  if (pragma_integer(db, "foreign_keys", "enabling foreign keys") != 1)
    throw Error(db.path() + ": this SQLite library does not enforce foreign keys");
  db.exec("PRAGMA synchronous = FULL", "setting full synchronisation");
}

void migrate(Database& db) {
  for (const Migration& migration : kMigrations) {
    const std::string what = "migrating to schema version " + std::to_string(migration.version);
    if (pragma_integer(db, "user_version", what) >= migration.version) continue;
    Transaction transaction(db);
    // Read inside the write lock: another process may have migrated since we looked.
    if (pragma_integer(db, "user_version", what) >= migration.version) continue;
    db.exec(migration.sql, what);
    db.exec("PRAGMA application_id = " + std::to_string(kApplicationId), what);
    db.exec("PRAGMA user_version = " + std::to_string(migration.version), what);
    transaction.commit();
  }
}

int configure_and_migrate(Database& db) {
  configure(db);
  migrate(db);
  return static_cast<int>(pragma_integer(db, "user_version", "reading the schema version"));
}

}  // namespace

int latest_schema_version() { return kMigrations[std::size(kMigrations) - 1].version; }

int open_store(Database& db) {
  check_identity(db);
  return configure_and_migrate(db);
}

int open_existing_store(Database& db) {
  check_identity(db);
  if (pragma_integer(db, "application_id", "opening results store") != kApplicationId)
    throw Error(db.path() +
                ": not a pantopt results store: the file is empty (create a store with `pantopt "
                "import` or `pantopt run`)");
  return configure_and_migrate(db);
}

int open_store_read_only(Database& db) {
  check_identity(db);
  const std::string what = "opening results store (read-only)";
  const std::int64_t version = pragma_integer(db, "user_version", what);
  if (version == 0)
    throw Error(db.path() + ": not a pantopt results store (empty file), and read-only");
  if (version != latest_schema_version())
    throw Error(db.path() + ": results store has schema version " + std::to_string(version) +
                " and this pantopt needs " + std::to_string(latest_schema_version()) +
                "; it cannot migrate a read-only file: open it once where it may be written "
                "(e.g. `pantopt status` as its owner)");
  return static_cast<int>(version);
}

}  // namespace pantopt::store
