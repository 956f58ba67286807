#include "pantopt/core/results_store.hpp"

#include <sqlite3.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/core/store/schema.hpp"
#include "pantopt/core/store/sqlite.hpp"
#include "pantopt/core/utf8_text.hpp"

namespace pantopt {
namespace {

constexpr int kBusyTimeout_ms = 10000;

// SQLite keeps a store's journal (-wal, -shm) beside the name it is opened by, and pantopt its run
// lock (run_lock.hpp): through two hard links of one file, two writers would each see half of the
// commits and could corrupt it ("How To Corrupt An SQLite Database File", 2.5). A symbolic link
// is resolved to the one name and passes.
void refuse_hard_links(const std::string& path) {
  const std::uintmax_t links = ResultsStore::hard_link_count(path);
  if (links <= 1) return;
  std::error_code error;
  const std::string real = std::filesystem::is_symlink(path, error)
                               ? " (" + std::filesystem::canonical(path, error).string() + ")"
                               : "";
  throw Error(path + (error ? "" : real) + ": the results store has " + std::to_string(links) +
              " hard links (names of one file); SQLite keeps its journal beside each name, so "
              "writing through more than one could corrupt the store; give the file one name "
              "(copy it with cp, or make the other names symbolic links, which pantopt follows)");
}

const char* const kSelectEvaluation = R"sql(
SELECT e.id, e.campaign_id, c.name, e.fingerprint, e.angle_deg, e.direction, e.speed_kmh, e.status,
       e.uplift_N, e.baffle_lift_N, e.outputs_json, e.components_json, e.source, e.message,
       e.started_at, e.finished_at, e.attempt, e.run_dir, e.job_id, e.replicate
FROM evaluations e JOIN campaigns c ON c.id = e.campaign_id
)sql";

void require_finite(const std::optional<double>& value, const char* name,
                    const Evaluation& evaluation, const std::string& path) {
  if (value && !std::isfinite(*value))
    throw Error(path + ": refusing to record " + evaluation.point.describe() + ": " + name +
                " is not finite (" + std::to_string(*value) + ")");
}

std::string outputs_to_json(const Evaluation& evaluation, const std::string& path) {
  nlohmann::json outputs = nlohmann::json::object();
  for (const auto& [name, value] : evaluation.outputs) {
    require_finite(value, ("output '" + name + "'").c_str(), evaluation, path);
    outputs[valid_utf8(name)] = value;  // a table's column name may be any bytes
  }
  return outputs.dump();
}

std::map<std::string, double> outputs_from_json(const std::string& text, std::int64_t id,
                                                const std::string& path) {
  const nlohmann::json outputs = nlohmann::json::parse(text, nullptr, false);
  if (!outputs.is_object())
    throw Error(path + ": evaluation " + std::to_string(id) + ": outputs_json is not an object");
  std::map<std::string, double> result;
  for (const auto& [name, value] : outputs.items()) {
    if (!value.is_number())
      throw Error(path + ": evaluation " + std::to_string(id) + ": output '" + name +
                  "' is not a number");
    result[name] = value.get<double>();
  }
  return result;
}

StoredEvaluation read_evaluation(const store::Statement& row, const std::string& path) {
  StoredEvaluation stored;
  stored.id = row.integer(0);
  stored.campaign_id = row.integer(1);
  stored.campaign = row.text(2);
  stored.fingerprint = row.text(3);
  Evaluation& e = stored.evaluation;
  e.point.angle_deg = row.optional_real(4);
  e.point.direction = parse_direction(row.text(5));
  e.point.speed_kmh = row.real(6);
  e.status = parse_evaluation_status(row.text(7));
  e.uplift_N = row.optional_real(8);
  e.baffle_lift_N = row.optional_real(9);
  e.outputs = outputs_from_json(row.text(10), stored.id, path);
  e.components_json = row.text(11);
  e.source = row.text(12);
  e.message = row.text(13);
  e.started_at = row.text(14);
  e.finished_at = row.text(15);
  e.attempt = static_cast<int>(row.integer(16));
  e.run_dir = row.text(17);
  if (!row.is_null(18)) e.job_id = row.text(18);
  e.replicate = static_cast<int>(row.integer(19));
  return stored;
}

CampaignRecord read_campaign(const store::Statement& row) {
  return {row.integer(0), row.text(1), row.text(2), row.text(3), row.text(4)};
}

void require_json(const std::string& text, const std::string& what, const std::string& path) {
  if (!nlohmann::json::accept(text))
    throw Error(path + ": " + what + ": the document is not valid JSON");
}

}  // namespace

struct ResultsStore::Impl {
  // `open`: store::open_store or store::open_existing_store.
  Impl(const std::string& path, int (*open)(store::Database&)) : db(path, kBusyTimeout_ms) {
    schema_version = open(db);
  }
  Impl(const std::string& path, store::Database::ReadOnly read_only)
      : db(path, kBusyTimeout_ms, read_only) {
    schema_version = store::open_store_read_only(db);
  }

  void require_writable(const std::string& what) const {
    if (db.read_only())
      throw Error(db.path() + ": " + what + ": the store is open read-only (no write permission)");
  }

  // Runs a statement that inserts one row and returns its id, in its own transaction. A foreign
  // key failure is reported as the missing campaign.
  std::int64_t insert(store::Statement& statement, const std::string& what,
                      std::optional<std::int64_t> campaign_id) {
    require_writable(what);
    store::Transaction transaction(db);
    try {
      if (!statement.step(what)) db.fail(what + ": no id returned");
    } catch (const Error&) {
      if (db.last_error_code() == SQLITE_CONSTRAINT_FOREIGNKEY && campaign_id)
        throw Error(db.path() + ": " + what + ": no campaign with id " +
                    std::to_string(*campaign_id));
      throw;
    }
    const std::int64_t id = statement.integer(0);
    statement.run(what);
    transaction.commit();
    return id;
  }

  std::size_t count(const char* table) {
    store::Statement statement(db, std::string("SELECT count(*) FROM ") + table);
    statement.step(std::string("counting ") + table);
    return static_cast<std::size_t>(statement.integer(0));
  }

  store::Database db;
  int schema_version = 0;
};

ResultsStore::ResultsStore(const std::string& path) : ResultsStore(path, false) {}
ResultsStore::ResultsStore(const std::string& path, bool must_exist) {
  refuse_hard_links(path);
  impl_ = std::make_unique<Impl>(path, must_exist ? store::open_existing_store : store::open_store);
}
ResultsStore::ResultsStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ResultsStore ResultsStore::open_existing(const std::string& path) {
  return ResultsStore(path, true);
}

ResultsStore ResultsStore::open_read_only(const std::string& path) {
  // A file with hard links and no -wal beside this name: an immutable open reads it without
  // leaving -wal and -shm files beside a second name.
  std::error_code error;
  const bool immutable =
      hard_link_count(path) > 1 && !std::filesystem::exists(path + "-wal", error) && !error;
  return ResultsStore(std::make_unique<Impl>(path, store::Database::ReadOnly{immutable}));
}

std::uintmax_t ResultsStore::hard_link_count(const std::string& path) {
  std::error_code error;
  const std::uintmax_t links = std::filesystem::hard_link_count(path, error);
  return error ? 0 : links;
}

void ResultsStore::refuse_foreign_file(const std::string& path) {
  check_regular_if_present(path, "results store");  // a folder or a FIFO
  refuse_hard_links(path);
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error || size == 0) return;  // missing or empty: the constructor makes it a store
  std::ifstream file(path, std::ios::binary);
  if (!file)
    throw Error(path + ": cannot read the results store: " + std::strerror(errno) +
                " (may this user read it?)");
  static constexpr char kSqliteHeader[] = "SQLite format 3";  // and its '\0': 16 bytes
  char header[sizeof kSqliteHeader] = {};
  file.read(header, sizeof header);
  if (file.gcount() != static_cast<std::streamsize>(sizeof header) ||
      std::memcmp(header, kSqliteHeader, sizeof header) != 0)
    throw Error(path +
                ": not a pantopt results store: the file is not an SQLite database; give "
                "the path of a pantopt store or of a new file");
  // Without a -wal file the main file holds every commit, and an immutable open reads it without
  // making -wal and -shm files beside it (a read-only WAL open would, and leave them).
  const bool has_wal = std::filesystem::exists(path + "-wal", error);
  store::Database db(path, kBusyTimeout_ms, store::Database::ReadOnly{!has_wal});
  store::check_identity(db);
}

bool ResultsStore::read_only() const { return impl_->db.read_only(); }
ResultsStore::~ResultsStore() = default;
ResultsStore::ResultsStore(ResultsStore&&) noexcept = default;
ResultsStore& ResultsStore::operator=(ResultsStore&&) noexcept = default;

const std::string& ResultsStore::path() const { return impl_->db.path(); }

int ResultsStore::schema_version() const { return impl_->schema_version; }

std::int64_t ResultsStore::ensure_campaign(const std::string& name, const std::string& spec_text,
                                           const std::string& spec_hash) {
  const std::string what = "adding campaign '" + name + "'";
  impl_->require_writable(what);
  store::Transaction transaction(impl_->db);
  store::Statement insert(impl_->db, R"sql(
INSERT INTO campaigns (name, spec_text, spec_hash, created_at)
VALUES (:name, :spec_text, :spec_hash, :created_at)
ON CONFLICT (name) DO NOTHING)sql");
  insert.bind(":name", name)
      .bind(":spec_text", spec_text)
      .bind(":spec_hash", spec_hash)
      .bind(":created_at", utc_now_iso8601())
      .run(what);
  store::Statement select(impl_->db, "SELECT id FROM campaigns WHERE name = :name");
  select.bind(":name", name);
  if (!select.step(what)) impl_->db.fail(what + ": not found after insert");
  const std::int64_t id = select.integer(0);
  select.run(what);
  transaction.commit();
  return id;
}

void ResultsStore::update_campaign_spec(std::int64_t campaign_id, const std::string& spec_text,
                                        const std::string& spec_hash) {
  const std::string what = "updating the spec of campaign " + std::to_string(campaign_id);
  impl_->require_writable(what);
  store::Transaction transaction(impl_->db);
  store::Statement update(
      impl_->db,
      "UPDATE campaigns SET spec_text = :spec_text, spec_hash = :spec_hash WHERE id = :id");
  update.bind(":spec_text", spec_text)
      .bind(":spec_hash", spec_hash)
      .bind(":id", campaign_id)
      .run(what);
  if (impl_->db.changes() != 1)
    throw Error(path() + ": " + what + ": no campaign with id " + std::to_string(campaign_id));
  transaction.commit();
}

std::optional<CampaignRecord> ResultsStore::campaign(const std::string& name) const {
  store::Statement select(impl_->db,
                          "SELECT id, name, spec_text, spec_hash, created_at FROM campaigns "
                          "WHERE name = :name");
  select.bind(":name", name);
  if (!select.step("reading campaign '" + name + "'")) return std::nullopt;
  return read_campaign(select);
}

std::vector<CampaignRecord> ResultsStore::campaigns() const {
  store::Statement select(impl_->db,
                          "SELECT id, name, spec_text, spec_hash, created_at FROM campaigns "
                          "ORDER BY id");
  std::vector<CampaignRecord> result;
  while (select.step("reading campaigns")) result.push_back(read_campaign(select));
  return result;
}

void ResultsStore::in_one_transaction(const std::function<void()>& writes) {
  impl_->require_writable("writing");
  store::Transaction transaction(impl_->db);
  writes();
  transaction.commit();
}

std::int64_t ResultsStore::record_evaluation(std::int64_t campaign_id,
                                             const std::string& fingerprint,
                                             const Evaluation& evaluation) {
  const std::string& where = path();
  require_finite(evaluation.point.angle_deg, "angle_deg", evaluation, where);
  require_finite(evaluation.point.speed_kmh, "speed_kmh", evaluation, where);
  require_finite(evaluation.uplift_N, "uplift_N", evaluation, where);
  require_finite(evaluation.baffle_lift_N, "baffle_lift_N", evaluation, where);
  const std::string outputs = outputs_to_json(evaluation, where);

  store::Statement upsert(impl_->db, R"sql(
INSERT INTO evaluations (campaign_id, point_key, angle_deg, direction, speed_kmh, fingerprint,
                         status, uplift_N, baffle_lift_N, outputs_json, components_json, source,
                         message, started_at, finished_at, attempt, run_dir, job_id, replicate)
VALUES (:campaign_id, :point_key, :angle_deg, :direction, :speed_kmh, :fingerprint, :status,
        :uplift_N, :baffle_lift_N, :outputs_json, :components_json, :source, :message,
        :started_at, :finished_at, :attempt, :run_dir, NULLIF(:job_id, ''), :replicate)
ON CONFLICT (campaign_id, point_key, fingerprint, replicate) DO UPDATE SET
  angle_deg = excluded.angle_deg, direction = excluded.direction, speed_kmh = excluded.speed_kmh,
  status = excluded.status, uplift_N = excluded.uplift_N, baffle_lift_N = excluded.baffle_lift_N,
  outputs_json = excluded.outputs_json, components_json = excluded.components_json,
  source = excluded.source, message = excluded.message, started_at = excluded.started_at,
  finished_at = excluded.finished_at, attempt = excluded.attempt, run_dir = excluded.run_dir,
  job_id = excluded.job_id
RETURNING id)sql");
  upsert.bind(":campaign_id", campaign_id)
      .bind(":point_key", evaluation.point.key())
      .bind(":angle_deg", evaluation.point.angle_deg)
      .bind(":direction", to_string(evaluation.point.direction))
      .bind(":speed_kmh", evaluation.point.speed_kmh)
      .bind(":fingerprint", fingerprint)
      .bind(":status", to_string(evaluation.status))
      .bind(":uplift_N", evaluation.uplift_N)
      .bind(":baffle_lift_N", evaluation.baffle_lift_N)
      .bind(":outputs_json", outputs)
      .bind(":components_json", evaluation.components_json)
      .bind(":source", evaluation.source)
      .bind(":message", valid_utf8(evaluation.message))  // a pipeline's stderr may be any bytes
      .bind(":started_at", evaluation.started_at)
      .bind(":finished_at", evaluation.finished_at)
      .bind(":attempt", static_cast<std::int64_t>(evaluation.attempt))
      .bind(":run_dir", evaluation.run_dir)
      .bind(":job_id", evaluation.job_id)
      .bind(":replicate", static_cast<std::int64_t>(evaluation.replicate));
  if (evaluation.replicate < 0)
    throw Error(where + ": refusing to record " + evaluation.point.describe() +
                ": replicate index " + std::to_string(evaluation.replicate) + " is negative");
  return impl_->insert(upsert, "recording evaluation (" + evaluation.point.describe() + ")",
                       campaign_id);
}

std::optional<StoredEvaluation> ResultsStore::find_evaluation(std::int64_t campaign_id,
                                                              const std::string& fingerprint,
                                                              const DesignPoint& point) const {
  store::Statement select(impl_->db, std::string(kSelectEvaluation) + R"sql(
WHERE e.campaign_id = :campaign_id AND e.point_key = :point_key
  AND e.fingerprint = :fingerprint AND e.replicate = 0)sql");
  select.bind(":campaign_id", campaign_id)
      .bind(":point_key", point.key())
      .bind(":fingerprint", fingerprint);
  if (!select.step("reading evaluation (" + point.describe() + ")")) return std::nullopt;
  return read_evaluation(select, path());
}

namespace {

// " WHERE ..." of the rows of evaluations `e` that `filter` selects, with bind_filter() to bind
// its values.
std::string filter_clause(const EvaluationFilter& filter) {
  std::string sql = " WHERE 1";
  if (filter.campaign_id) sql += " AND e.campaign_id = :campaign_id";
  if (filter.speed_kmh)
    sql += " AND abs(e.speed_kmh - :speed_kmh) <= " + format_full_precision(kSpeedToleranceKmh);
  if (filter.fingerprint) sql += " AND e.fingerprint = :fingerprint";
  if (filter.ok_only) sql += " AND e.status = 'ok' AND e.uplift_N IS NOT NULL";
  if (filter.baffle_only) sql += " AND e.angle_deg IS NOT NULL";
  return sql;
}

void bind_filter(store::Statement& statement, const EvaluationFilter& filter) {
  if (filter.campaign_id) statement.bind(":campaign_id", *filter.campaign_id);
  if (filter.speed_kmh) statement.bind(":speed_kmh", *filter.speed_kmh);
  if (filter.fingerprint) statement.bind(":fingerprint", *filter.fingerprint);
}

}  // namespace

std::vector<StoredEvaluation> ResultsStore::evaluations(const EvaluationFilter& filter) const {
  store::Statement select(
      impl_->db, std::string(kSelectEvaluation) + filter_clause(filter) + " ORDER BY e.id");
  bind_filter(select, filter);
  std::vector<StoredEvaluation> result;
  while (select.step("reading evaluations")) result.push_back(read_evaluation(select, path()));
  return result;
}

std::vector<double> ResultsStore::speeds_kmh(const EvaluationFilter& filter) const {
  store::Statement select(impl_->db, "SELECT DISTINCT e.speed_kmh FROM evaluations e" +
                                         filter_clause(filter) + " ORDER BY e.speed_kmh");
  bind_filter(select, filter);
  std::vector<double> speeds;
  while (select.step("reading the stored speeds")) {
    const double speed = select.real(0);
    if (speeds.empty() || !same_speed(speeds.back(), speed)) speeds.push_back(speed);
  }
  return speeds;
}

std::int64_t ResultsStore::record_fit(std::optional<std::int64_t> campaign_id,
                                      const std::string& direction, const std::string& model,
                                      const std::string& summary_json) {
  const std::string what = "recording the " + model + " fit for " + direction;
  require_json(summary_json, what, path());
  store::Statement insert(impl_->db, R"sql(
INSERT INTO fits (campaign_id, direction, model, summary_json, created_at)
VALUES (:campaign_id, :direction, :model, :summary_json, :created_at) RETURNING id)sql");
  insert.bind(":campaign_id", campaign_id)
      .bind(":direction", direction)
      .bind(":model", model)
      .bind(":summary_json", summary_json)
      .bind(":created_at", utc_now_iso8601());
  return impl_->insert(insert, what, campaign_id);
}

std::int64_t ResultsStore::record_optimum(std::optional<std::int64_t> campaign_id,
                                          const std::string& model, double speed_kmh,
                                          const std::string& optimum_json) {
  const std::string what = "recording the " + model + " optimum";
  require_json(optimum_json, what, path());
  store::Statement insert(impl_->db, R"sql(
INSERT INTO optima (campaign_id, model, speed_kmh, optimum_json, created_at)
VALUES (:campaign_id, :model, :speed_kmh, :optimum_json, :created_at) RETURNING id)sql");
  insert.bind(":campaign_id", campaign_id)
      .bind(":model", model)
      .bind(":speed_kmh", speed_kmh)
      .bind(":optimum_json", optimum_json)
      .bind(":created_at", utc_now_iso8601());
  return impl_->insert(insert, what, campaign_id);
}

std::size_t ResultsStore::count_fits() const { return impl_->count("fits"); }

std::size_t ResultsStore::count_optima() const { return impl_->count("optima"); }

std::string ResultsStore::integrity_check() const {
  store::Statement check(impl_->db, "PRAGMA integrity_check");
  std::string report;
  while (check.step("checking integrity")) report += (report.empty() ? "" : "\n") + check.text(0);
  return report;
}

}  // namespace pantopt
