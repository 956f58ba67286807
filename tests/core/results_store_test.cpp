#include "pantopt/core/results_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/evaluation_csv.hpp"
#include "support/temp_dir.hpp"
#include "support/text_files.hpp"

namespace pantopt {
namespace {

using test_support::TempDir;

const std::string kPaperTable = std::string(PANTOPT_DATA_DIR) + "/paper/uplift_350kmh.csv";

// Direct SQLite access, to inspect or tamper with a file behind the store's back.
class RawDb {
 public:
  explicit RawDb(const std::string& path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) ADD_FAILURE() << sqlite3_errmsg(db_);
  }
  ~RawDb() { sqlite3_close(db_); }
  void exec(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK)
      ADD_FAILURE() << sql << ": " << (message ? message : "?");
    sqlite3_free(message);
  }
  std::int64_t integer(const std::string& sql) {
    sqlite3_stmt* statement = nullptr;
    std::int64_t value = -1;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW)
      value = sqlite3_column_int64(statement, 0);
    else
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
    sqlite3_finalize(statement);
    return value;
  }

 private:
  sqlite3* db_ = nullptr;
};

Evaluation full_evaluation() {
  Evaluation e;
  e.point = {4.75, Direction::upstream, 350.0};
  e.status = EvaluationStatus::ok;
  e.uplift_N = 49.15;
  e.baffle_lift_N = 1.89;
  e.outputs = {{"drag_N", 312.5}, {"panhead_lift_N", -3.25}};
  e.components_json = R"({"panhead":{"Fx":1.5,"Fz":2.5}})";
  e.source = "rom";
  e.message = "converged";
  e.started_at = "2024-01-02T03:04:05.000Z";
  e.finished_at = "2024-01-02T04:05:06.000Z";
  e.run_dir = "runs/0007";
  e.job_id = "slurm-4242";
  e.attempt = 2;
  return e;
}

void expect_same(const Evaluation& a, const Evaluation& b) {
  EXPECT_EQ(a.point.key(), b.point.key());
  EXPECT_EQ(a.point.angle_deg.has_value(), b.point.angle_deg.has_value());
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.uplift_N, b.uplift_N);
  EXPECT_EQ(a.baffle_lift_N, b.baffle_lift_N);
  EXPECT_EQ(a.outputs, b.outputs);
  EXPECT_EQ(a.components_json, b.components_json);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.started_at, b.started_at);
  EXPECT_EQ(a.finished_at, b.finished_at);
  EXPECT_EQ(a.run_dir, b.run_dir);
  EXPECT_EQ(a.job_id, b.job_id);
  EXPECT_EQ(a.attempt, b.attempt);
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no pantopt::Error thrown";
}

TEST(ResultsStore, CreatesAStoreAtTheCurrentSchemaVersionMarkedAsPantopt) {
  TempDir dir;
  const std::string path = dir.file("study.db");
  {
    ResultsStore store(path);
    EXPECT_EQ(store.schema_version(), ResultsStore::kSchemaVersion);
    EXPECT_EQ(store.path(), path);
  }
  RawDb raw(path);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), ResultsStore::kSchemaVersion);
  EXPECT_EQ(raw.integer("PRAGMA application_id"), 0x50414E54);
  EXPECT_EQ(raw.integer("SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name IN "
                        "('campaigns', 'evaluations', 'fits', 'optima')"),
            4);
}

TEST(ResultsStore, RunsInWalMode) {
  TempDir dir;
  const std::string path = dir.file("study.db");
  ResultsStore store(path);
  store.record_evaluation(store.ensure_campaign("c", "", ""), "f", full_evaluation());
  // Bytes 18 and 19 of the database header are the read/write format versions: 2 = WAL.
  const std::string header = test_support::read_text(path).substr(0, 20);
  ASSERT_EQ(header.substr(0, 16), std::string("SQLite format 3\0", 16));
  EXPECT_EQ(header[18], 2);
  EXPECT_EQ(header[19], 2);
  EXPECT_TRUE(std::ifstream(path + "-wal").good());
}

TEST(ResultsStore, RecordsAnEvaluationAndReadsBackEveryField) {
  TempDir dir;
  ResultsStore store(dir.file("study.db"));
  const std::int64_t c = store.ensure_campaign("paper", "spec", "hash");
  const Evaluation e = full_evaluation();
  const std::int64_t id = store.record_evaluation(c, "rom-v1", e);

  const std::vector<StoredEvaluation> rows = store.evaluations({});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].id, id);
  EXPECT_EQ(rows[0].campaign_id, c);
  EXPECT_EQ(rows[0].campaign, "paper");
  EXPECT_EQ(rows[0].fingerprint, "rom-v1");
  expect_same(rows[0].evaluation, e);
  EXPECT_EQ(*rows[0].evaluation.point.angle_deg, 4.75);
  EXPECT_EQ(rows[0].evaluation.point.direction, Direction::upstream);

  const std::optional<StoredEvaluation> found = store.find_evaluation(c, "rom-v1", e.point);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->id, id);
  EXPECT_FALSE(store.find_evaluation(c, "rom-v2", e.point));
  EXPECT_FALSE(store.find_evaluation(c, "rom-v1", {4.75, Direction::downstream, 350.0}));
}

TEST(ResultsStore, KeepsNoBaffleApartFromZeroDegrees) {
  TempDir dir;
  ResultsStore store(dir.file("study.db"));
  const std::int64_t c = store.ensure_campaign("c", "", "");
  Evaluation none = full_evaluation();
  none.point.angle_deg.reset();
  Evaluation zero = full_evaluation();
  zero.point.angle_deg = 0.0;
  store.record_evaluation(c, "f", none);
  store.record_evaluation(c, "f", zero);
  const std::vector<StoredEvaluation> rows = store.evaluations({});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].evaluation.point.angle_deg.has_value());
  ASSERT_TRUE(rows[1].evaluation.point.angle_deg.has_value());
  EXPECT_EQ(*rows[1].evaluation.point.angle_deg, 0.0);
}

TEST(ResultsStore, RecordingThePointAgainUpdatesItsRow) {
  TempDir dir;
  ResultsStore store(dir.file("study.db"));
  const std::int64_t c = store.ensure_campaign("c", "", "");
  // A pending row as the ledger writes it: the point, no results yet.
  Evaluation pending;
  pending.point = full_evaluation().point;
  pending.status = EvaluationStatus::pending;
  const std::int64_t first = store.record_evaluation(c, "f", pending);
  ASSERT_TRUE(store.evaluations({})[0].evaluation.outputs.empty());
  const Evaluation done = full_evaluation();
  EXPECT_EQ(store.record_evaluation(c, "f", done), first);

  std::vector<StoredEvaluation> rows = store.evaluations({});
  ASSERT_EQ(rows.size(), 1u);
  expect_same(rows[0].evaluation, done);

  // Another fingerprint or campaign is another row.
  EXPECT_NE(store.record_evaluation(c, "g", done), first);
  EXPECT_NE(store.record_evaluation(store.ensure_campaign("d", "", ""), "f", done), first);
  EXPECT_EQ(store.evaluations({}).size(), 3u);
}

TEST(ResultsStore, ImportingATableTwiceKeepsOneRowPerPoint) {
  TempDir dir;
  ResultsStore store(dir.file("study.db"));
  const std::int64_t c = store.ensure_campaign("paper", "import", "");
  const std::vector<Evaluation> table = read_evaluations_csv(kPaperTable);
  for (int pass = 0; pass < 2; ++pass)
    for (const Evaluation& e : table) store.record_evaluation(c, "import", e);
  const std::vector<StoredEvaluation> rows = store.evaluations({});
  ASSERT_EQ(rows.size(), table.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    expect_same(rows[i].evaluation, table[i]);
    if (i > 0) {
      EXPECT_LT(rows[i - 1].id, rows[i].id);
    }
  }
}

TEST(ResultsStore, FiltersByCampaignSpeedFingerprintAndStatus) {
  TempDir dir;
  ResultsStore store(dir.file("study.db"));
  const std::int64_t a = store.ensure_campaign("a", "", "");
  const std::int64_t b = store.ensure_campaign("b", "", "");
  Evaluation e = full_evaluation();
  store.record_evaluation(a, "f", e);  // 1
  e.point.speed_kmh = 300.0;
  store.record_evaluation(a, "f", e);  // 2
  e.status = EvaluationStatus::failed;
  e.uplift_N.reset();
  e.point.angle_deg = 1.0;
  store.record_evaluation(a, "g", e);                  // 3
  store.record_evaluation(b, "f", full_evaluation());  // 4

  const auto ids = [&](const EvaluationFilter& filter) {
    std::vector<std::int64_t> result;
    for (const StoredEvaluation& row : store.evaluations(filter)) result.push_back(row.id);
    return result;
  };
  EXPECT_EQ(ids({}), (std::vector<std::int64_t>{1, 2, 3, 4}));
  EXPECT_EQ(ids({a, {}, {}, false}), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(ids({{}, 350.0 + 1e-7, {}, false}), (std::vector<std::int64_t>{1, 4}));
  EXPECT_EQ(ids({{}, 300.0, {}, false}), (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(ids({{}, {}, std::string("g"), false}), (std::vector<std::int64_t>{3}));
  EXPECT_EQ(ids({a, 300.0, {}, true}), (std::vector<std::int64_t>{2}));
  EXPECT_EQ(store.evaluations({a, 300.0, std::string("g"), false})[0].evaluation.status,
            EvaluationStatus::failed);
}

TEST(ResultsStore, EnforcesForeignKeysNamingTheMissingCampaign) {
  TempDir dir;
  const std::string path = dir.file("study.db");
  ResultsStore store(path);
  const std::string message =
      error_of([&] { store.record_evaluation(999, "f", full_evaluation()); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("no campaign with id 999"), std::string::npos) << message;
  EXPECT_NE(error_of([&] {
              store.record_fit(999, "upstream", "kriging", "{}");
            }).find("no campaign with id 999"),
            std::string::npos);
  EXPECT_TRUE(store.evaluations({}).empty());
  EXPECT_EQ(store.count_fits(), 0u);
}

TEST(ResultsStore, CampaignsAreUniqueByNameAndKeepTheirFirstSpecUntilUpdated) {
  TempDir dir;
  ResultsStore store(dir.file("study.db"));
  const std::int64_t id = store.ensure_campaign("paper", "angles = [0]", "h1");
  EXPECT_EQ(store.ensure_campaign("paper", "angles = [1]", "h2"), id);
  EXPECT_EQ(store.campaign("paper")->spec_hash, "h1");
  store.update_campaign_spec(id, "angles = [1]", "h2");
  const CampaignRecord record = *store.campaign("paper");
  EXPECT_EQ(record.spec_text, "angles = [1]");
  EXPECT_EQ(record.spec_hash, "h2");
  EXPECT_FALSE(record.created_at.empty());
  EXPECT_FALSE(store.campaign("other"));
  store.ensure_campaign("other", "", "");
  ASSERT_EQ(store.campaigns().size(), 2u);
  EXPECT_EQ(store.campaigns()[1].name, "other");
  EXPECT_NE(
      error_of([&] { store.update_campaign_spec(42, "", ""); }).find("no campaign with id 42"),
      std::string::npos);
}

TEST(ResultsStore, RecordsFitsAndOptimaAsJsonDocuments) {
  TempDir dir;
  ResultsStore store(dir.file("study.db"));
  const std::int64_t c = store.ensure_campaign("c", "", "");
  EXPECT_EQ(store.record_fit(c, "upstream", "kriging", R"({"q2":0.98})"), 1);
  EXPECT_EQ(store.record_fit(std::nullopt, "downstream", "poly2", "{}"), 2);
  EXPECT_EQ(store.record_optimum(c, "kriging", 350.0, R"({"angle_deg":4.9})"), 1);
  EXPECT_EQ(store.count_fits(), 2u);
  EXPECT_EQ(store.count_optima(), 1u);
  EXPECT_NE(
      error_of([&] { store.record_optimum(c, "kriging", 350.0, "{angle"); }).find("not valid JSON"),
      std::string::npos);
  EXPECT_EQ(store.count_optima(), 1u);
}

TEST(ResultsStore, RefusesNonFiniteValues) {
  TempDir dir;
  ResultsStore store(dir.file("study.db"));
  const std::int64_t c = store.ensure_campaign("c", "", "");
  Evaluation e = full_evaluation();
  e.uplift_N = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of([&] { store.record_evaluation(c, "f", e); }).find("uplift_N is not finite"),
            std::string::npos);
  e = full_evaluation();
  e.outputs["drag_N"] = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of([&] { store.record_evaluation(c, "f", e); }).find("'drag_N'"),
            std::string::npos);
  EXPECT_TRUE(store.evaluations({}).empty());
}

TEST(ResultsStore, ReopeningKeepsEverything) {
  TempDir dir;
  const std::string path = dir.file("study.db");
  std::int64_t c = 0;
  {
    ResultsStore store(path);
    c = store.ensure_campaign("paper", "spec", "hash");
    store.record_evaluation(c, "f", full_evaluation());
    store.record_fit(c, "upstream", "kriging", "{}");
  }
  ResultsStore store(path);
  EXPECT_EQ(store.schema_version(), ResultsStore::kSchemaVersion);
  EXPECT_EQ(store.campaign("paper")->id, c);
  const std::vector<StoredEvaluation> rows = store.evaluations({});
  ASSERT_EQ(rows.size(), 1u);
  expect_same(rows[0].evaluation, full_evaluation());
  EXPECT_EQ(store.count_fits(), 1u);
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST(ResultsStore, TwoConnectionsSeeEachOthersWrites) {
  TempDir dir;
  const std::string path = dir.file("study.db");
  ResultsStore writer(path);
  ResultsStore reader(path);
  const std::int64_t c = writer.ensure_campaign("c", "", "");
  writer.record_evaluation(c, "f", full_evaluation());
  EXPECT_EQ(reader.evaluations({}).size(), 1u);
  reader.record_evaluation(c, "g", full_evaluation());
  EXPECT_EQ(writer.evaluations({}).size(), 2u);
}

TEST(ResultsStore, RefusesAStoreFromANewerBuildNamingThePath) {
  TempDir dir;
  const std::string path = dir.file("future.db");
  { ResultsStore store(path); }
  RawDb(path).exec("PRAGMA user_version = " + std::to_string(ResultsStore::kSchemaVersion + 1));
  const std::string message = error_of([&] { ResultsStore store(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("schema version " + std::to_string(ResultsStore::kSchemaVersion + 1) +
                         ", newer than this build"),
            std::string::npos)
      << message;
  EXPECT_EQ(RawDb(path).integer("PRAGMA user_version"), ResultsStore::kSchemaVersion + 1);
}

TEST(ResultsStore, RefusesAFileThatIsNotSqliteAndLeavesItAlone) {
  TempDir dir;
  const std::string path = dir.file("notes.txt");
  const std::string text = "direction,angle_deg\nthis is not a database, but it is long enough\n";
  std::ofstream(path) << text;
  const std::string message = error_of([&] { ResultsStore store(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("not a database"), std::string::npos) << message;
  EXPECT_EQ(test_support::read_text(path), text);
}

TEST(ResultsStore, RefusesAnotherProgramsSqliteFile) {
  TempDir dir;
  const std::string path = dir.file("other.db");
  RawDb(path).exec("CREATE TABLE things (x); INSERT INTO things VALUES (1)");
  const std::string message = error_of([&] { ResultsStore store(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("not a pantopt results store"), std::string::npos) << message;
  EXPECT_EQ(RawDb(path).integer("SELECT count(*) FROM things"), 1);
}

// What run and import check before they take the store's lock: it refuses what the constructor
// would refuse for not being a store, reading only, and passes a store, a new path or an empty
// file (which the constructor makes a store).
TEST(ResultsStore, RefuseForeignFileReadsOnlyAndPassesStoresAndNewFiles) {
  TempDir dir;
  const std::string other = dir.file("other.db");
  RawDb(other).exec("CREATE TABLE things (x); INSERT INTO things VALUES (1)");
  std::string message = error_of([&] { ResultsStore::refuse_foreign_file(other); });
  EXPECT_NE(message.find(other + ": an SQLite database but not a pantopt results store"),
            std::string::npos)
      << message;
  EXPECT_EQ(RawDb(other).integer("SELECT count(*) FROM things"), 1);

  const std::string text = dir.file("notes.txt");
  std::ofstream(text) << "SQLite format";  // shorter than the 16-byte header
  message = error_of([&] { ResultsStore::refuse_foreign_file(text); });
  EXPECT_NE(message.find(text + ": not a pantopt results store: the file is not an SQLite"),
            std::string::npos)
      << message;
  EXPECT_EQ(test_support::read_text(text), "SQLite format");

  // Another program's file in WAL mode: refused without leaving -wal and -shm files beside it.
  const std::string wal = dir.file("wal.db");
  RawDb(wal).exec("PRAGMA journal_mode = WAL; CREATE TABLE things (x)");
  ASSERT_FALSE(std::filesystem::exists(wal + "-wal"));  // removed when its writer closed it
  message = error_of([&] { ResultsStore::refuse_foreign_file(wal); });
  EXPECT_NE(message.find("an SQLite database but not a pantopt results store"), std::string::npos)
      << message;
  EXPECT_FALSE(std::filesystem::exists(wal + "-wal"));
  EXPECT_FALSE(std::filesystem::exists(wal + "-shm"));
  // A folder and a FIFO are refused as the constructor refuses them (a FIFO would block it).
  std::filesystem::create_directory(dir.file("folder.db"));
  EXPECT_NE(
      error_of([&] { ResultsStore::refuse_foreign_file(dir.file("folder.db")); }).find("folder.db"),
      std::string::npos);
  ASSERT_EQ(::mkfifo(dir.file("fifo.db").c_str(), 0600), 0);
  EXPECT_NE(error_of([&] { ResultsStore::refuse_foreign_file(dir.file("fifo.db")); }).find("FIFO"),
            std::string::npos);

  const std::string study = dir.file("study.db");
  { ResultsStore store(study); }
  EXPECT_NO_THROW(ResultsStore::refuse_foreign_file(study));
  EXPECT_NO_THROW(ResultsStore::refuse_foreign_file(dir.file("new.db")));
  std::ofstream(dir.file("empty.db")).flush();
  EXPECT_NO_THROW(ResultsStore::refuse_foreign_file(dir.file("empty.db")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("new.db")));
  EXPECT_EQ(std::filesystem::file_size(dir.file("empty.db")), 0u);
}

// Two hard links of one store: SQLite's journal and pantopt's run lock sit beside each name, so
// writers through both could corrupt it. Opening for writing through either name is refused, as
// is run's and import's check before the lock; reading (open_read_only) and a symbolic link pass.
TEST(ResultsStore, AStoreWithHardLinksIsNotOpenedForWriting) {
  TempDir dir;
  const std::string study = dir.file("study.db");
  {
    ResultsStore store(study);
    store.ensure_campaign("c", "spec", "hash");
  }
  const std::string linked = dir.file("linked.db");
  std::filesystem::create_hard_link(study, linked);
  for (const std::string& path : {study, linked}) {
    SCOPED_TRACE(path);
    for (const auto& open : std::vector<std::function<void()>>{
             [&] { ResultsStore store(path); }, [&] { ResultsStore::open_existing(path); },
             [&] { ResultsStore::refuse_foreign_file(path); }}) {
      const std::string message = error_of(open);
      EXPECT_NE(message.find(path + ": the results store has 2 hard links (names of one file)"),
                std::string::npos)
          << message;
    }
    EXPECT_TRUE(ResultsStore::open_read_only(path).campaign("c").has_value());
  }
  const std::string symbolic = dir.file("symbolic.db");
  std::filesystem::remove(linked);
  std::filesystem::create_symlink(study, symbolic);
  EXPECT_TRUE(ResultsStore(symbolic).campaign("c").has_value());
}

TEST(ResultsStore, NamesThePathWhenTheFileCannotBeCreated) {
  TempDir dir;
  const std::string path = dir.file("missing-folder/study.db");
  const std::string message = error_of([&] { ResultsStore store(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
}

// The tables of schema version 1, as a version-1 build wrote them, with one campaign (id 1).
const char* const kVersion1Schema = R"sql(
CREATE TABLE campaigns (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,
  spec_text TEXT NOT NULL, spec_hash TEXT NOT NULL, created_at TEXT NOT NULL);
CREATE TABLE evaluations (
  id INTEGER PRIMARY KEY,
  campaign_id INTEGER NOT NULL REFERENCES campaigns(id) ON DELETE CASCADE,
  point_key TEXT NOT NULL, angle_deg REAL,
  direction TEXT NOT NULL CHECK (direction IN ('downstream', 'upstream')),
  speed_kmh REAL NOT NULL, fingerprint TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('pending', 'ok', 'failed')),
  uplift_N REAL, baffle_lift_N REAL,
  outputs_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(outputs_json)),
  components_json TEXT NOT NULL DEFAULT '', source TEXT NOT NULL DEFAULT '',
  message TEXT NOT NULL DEFAULT '', started_at TEXT NOT NULL DEFAULT '',
  finished_at TEXT NOT NULL DEFAULT '', attempt INTEGER NOT NULL DEFAULT 1,
  run_dir TEXT NOT NULL DEFAULT '', UNIQUE (campaign_id, point_key, fingerprint));
CREATE INDEX evaluations_by_speed ON evaluations (speed_kmh);
CREATE TABLE fits (id INTEGER PRIMARY KEY,
  campaign_id INTEGER REFERENCES campaigns(id) ON DELETE CASCADE, direction TEXT NOT NULL,
  model TEXT NOT NULL, summary_json TEXT NOT NULL CHECK (json_valid(summary_json)),
  created_at TEXT NOT NULL);
CREATE TABLE optima (id INTEGER PRIMARY KEY,
  campaign_id INTEGER REFERENCES campaigns(id) ON DELETE CASCADE, model TEXT NOT NULL,
  speed_kmh REAL NOT NULL, optimum_json TEXT NOT NULL CHECK (json_valid(optimum_json)),
  created_at TEXT NOT NULL);
INSERT INTO campaigns VALUES (1, 'old', 'spec', 'hash', '2024-01-01T00:00:00.000Z');
PRAGMA application_id = 1346457172;
PRAGMA user_version = 1;
)sql";

// A store written by a build of schema version 1 (no job_id column), made by hand here with that
// version's tables: it opens, migrates to the current version and keeps its rows.
TEST(ResultsStore, AVersion1StoreOpensAndGainsTheJobIdColumn) {
  TempDir dir;
  const std::string path = dir.file("v1.db");
  {
    RawDb raw(path);
    raw.exec(kVersion1Schema);
  }
  const Evaluation row = [] {
    Evaluation e = full_evaluation();
    e.status = EvaluationStatus::pending;
    e.job_id.clear();
    return e;
  }();
  {
    // Written at version 1 through the same columns a version-1 build used.
    RawDb raw(path);
    raw.exec(
        "INSERT INTO evaluations (campaign_id, point_key, angle_deg, direction, speed_kmh, "
        "fingerprint, status, run_dir, attempt) VALUES (1, '" +
        row.point.key() + "', 4.75, 'upstream', 350.0, 'f', 'pending', 'runs/0007', 2)");
  }
  ResultsStore store(path);
  EXPECT_EQ(store.schema_version(), ResultsStore::kSchemaVersion);
  EXPECT_EQ(RawDb(path).integer("PRAGMA user_version"), ResultsStore::kSchemaVersion);
  const auto old = store.find_evaluation(1, "f", row.point);
  ASSERT_TRUE(old.has_value());
  EXPECT_EQ(old->evaluation.status, EvaluationStatus::pending);
  EXPECT_EQ(old->evaluation.run_dir, "runs/0007");
  EXPECT_EQ(old->evaluation.job_id, "");
  EXPECT_EQ(RawDb(path).integer("SELECT count(*) FROM evaluations WHERE job_id IS NULL"), 1);
  // The migrated row takes a job id like any other.
  Evaluation pending = row;
  pending.job_id = "local-1";
  store.record_evaluation(1, "f", pending);
  EXPECT_EQ(store.find_evaluation(1, "f", row.point)->evaluation.job_id, "local-1");
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST(ResultsStore, AnEmptyJobIdIsStoredAsNull) {
  TempDir dir;
  const std::string path = dir.file("study.db");
  {
    ResultsStore store(path);
    const std::int64_t c = store.ensure_campaign("c", "", "");
    Evaluation e = full_evaluation();
    e.job_id.clear();
    store.record_evaluation(c, "f", e);
  }
  EXPECT_EQ(RawDb(path).integer("SELECT count(*) FROM evaluations WHERE job_id IS NULL"), 1);
}

// A version-2 store (job_id, no replicate index) opens, migrates to version 3 keeping every row and
// id as replicate 0, and then takes replicates of a point as rows of their own.
TEST(ResultsStore, AVersion2StoreMigratesToReplicateRows) {
  TempDir dir;
  const std::string path = dir.file("v2.db");
  const DesignPoint point{4.75, Direction::upstream, 350.0};
  {
    RawDb raw(path);
    raw.exec(kVersion1Schema);
    raw.exec("ALTER TABLE evaluations ADD COLUMN job_id TEXT; PRAGMA user_version = 2;");
    raw.exec(
        "INSERT INTO evaluations (id, campaign_id, point_key, angle_deg, direction, speed_kmh, "
        "fingerprint, status, uplift_N, job_id) VALUES (7, 1, '" +
        point.key() + "', 4.75, 'upstream', 350.0, 'import', 'ok', 49.5, 'local-3')");
  }
  ResultsStore store(path);
  EXPECT_EQ(store.schema_version(), 3);
  EXPECT_EQ(RawDb(path).integer("PRAGMA user_version"), 3);
  const auto old = store.find_evaluation(1, "import", point);
  ASSERT_TRUE(old.has_value());
  EXPECT_EQ(old->id, 7);
  EXPECT_EQ(old->evaluation.replicate, 0);
  EXPECT_EQ(*old->evaluation.uplift_N, 49.5);
  EXPECT_EQ(old->evaluation.job_id, "local-3");
  Evaluation again = old->evaluation;
  again.replicate = 1;
  again.uplift_N = 50.5;
  store.record_evaluation(1, "import", again);
  const auto rows = store.evaluations({});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(*rows[0].evaluation.uplift_N, 49.5);
  EXPECT_EQ(rows[1].evaluation.replicate, 1);
  EXPECT_EQ(*rows[1].evaluation.uplift_N, 50.5);
  EXPECT_EQ(*store.find_evaluation(1, "import", point)->evaluation.uplift_N, 49.5);
  EXPECT_EQ(RawDb(path).integer("SELECT count(*) FROM sqlite_schema WHERE name = "
                                "'evaluations_by_speed'"),
            1);
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST(ResultsStore, AReadOnlyStoreReadsAndRefusesEveryWrite) {
  TempDir dir;
  const std::string path = dir.file("study.db");
  {
    ResultsStore store(path);
    store.record_evaluation(store.ensure_campaign("c", "", ""), "f", full_evaluation());
  }
  ASSERT_FALSE(std::filesystem::exists(path + "-wal"));
  const std::string before = test_support::read_text(path);
  const ResultsStore shared = ResultsStore::open_read_only(path);
  EXPECT_TRUE(shared.read_only());
  EXPECT_EQ(shared.evaluations({}).size(), 1u);
  EXPECT_EQ(shared.campaigns().size(), 1u);
  ResultsStore& store = const_cast<ResultsStore&>(shared);
  const std::string message = error_of([&] { store.record_fit(std::nullopt, "up", "k", "{}"); });
  EXPECT_NE(message.find("the store is open read-only"), std::string::npos) << message;
  EXPECT_THROW(store.ensure_campaign("d", "", ""), Error);
  EXPECT_THROW(store.record_evaluation(1, "f", full_evaluation()), Error);
  EXPECT_EQ(test_support::read_text(path), before);
  EXPECT_THROW(ResultsStore::open_read_only(dir.file("missing.db")), Error);
}

TEST(ResultsStore, OneTransactionStoresAllOrNothing) {
  TempDir dir;
  const std::string path = dir.file("study.db");
  ResultsStore store(path);
  const std::int64_t c = store.ensure_campaign("c", "", "");
  EXPECT_THROW(store.in_one_transaction([&] {
    for (int i = 0; i < 1000; ++i) {
      if (i == 900) throw Error("row 900 is bad");
      Evaluation e = full_evaluation();
      e.point.angle_deg = 0.01 * i;
      store.record_evaluation(c, "import", e);
    }
  }),
               Error);
  EXPECT_TRUE(store.evaluations({}).empty());
  store.in_one_transaction([&] {
    for (int i = 0; i < 3; ++i) {
      Evaluation e = full_evaluation();
      e.point.angle_deg = 0.01 * i;
      store.record_evaluation(c, "import", e);
    }
  });
  EXPECT_EQ(store.evaluations({}).size(), 3u);
  EXPECT_EQ(store.integrity_check(), "ok");
}

}  // namespace
}  // namespace pantopt
