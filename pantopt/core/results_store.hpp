// ResultsStore: every evaluation, fit and optimum of pantopt, in one SQLite file.
//
// The schema carries a version number (PRAGMA user_version) and is migrated forward on open; the
// file runs in WAL mode with foreign keys on, and every write is one transaction, so a crash loses
// at most the evaluation that was being written and never corrupts what is there. Evaluations are
// unique on (campaign, point key, evaluator fingerprint): recording the same point again updates
// that row (a pending row becoming ok/failed, a retry) instead of adding a duplicate, so that
// re-importing a table or resuming a campaign never repeats work. One ResultsStore is one SQLite
// connection: use it from one thread; several processes may open the same file (writers queue for
// up to 10 s).
//
// Example:
//   ResultsStore store("study.db");                          // creates or migrates
//   std::int64_t c = store.ensure_campaign("paper", "[campaign] ...", "0123456789abcdef");
//   Evaluation evaluation;
//   evaluation.point = {4.75, Direction::upstream, 350.0};
//   evaluation.status = EvaluationStatus::ok;
//   evaluation.uplift_N = 49.15;
//   store.record_evaluation(c, "import", evaluation);
//   std::vector<StoredEvaluation> rows = store.evaluations({});  // all campaigns
//   ResultsStore again = ResultsStore::open_existing("study.db");  // never creates one
//   const ResultsStore shared = ResultsStore::open_read_only("study.db");  // reads only
//   ResultsStore::refuse_foreign_file("notes.txt");  // throws: not a pantopt results store
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pantopt/core/evaluation.hpp"

namespace pantopt {

struct CampaignRecord {
  std::int64_t id = 0;
  std::string name;
  std::string spec_text;  // the campaign file (or import description) as text
  std::string spec_hash;
  std::string created_at;
};

struct StoredEvaluation {
  std::int64_t id = 0;
  std::int64_t campaign_id = 0;
  std::string campaign;
  std::string fingerprint;  // evaluator fingerprint
  Evaluation evaluation;
};

struct EvaluationFilter {
  std::optional<std::int64_t> campaign_id;
  std::optional<double> speed_kmh;  // matched to 1e-6 km/h
  std::optional<std::string> fingerprint;
  bool ok_only = false;
  bool baffle_only = false;  // rows with a baffle angle (not the no-baffle reference)
};

class ResultsStore {
 public:
  static constexpr int kSchemaVersion = 3;  // 2: evaluations.job_id; 3: evaluations.replicate

  // Opens (creating if needed) and migrates. Throws pantopt::Error naming the path when the file
  // is not a pantopt store, is newer than this build, cannot be opened, or has more than one hard
  // link (SQLite's journal sits beside each name: two writers through two names could corrupt it;
  // a symbolic link is fine).
  explicit ResultsStore(const std::string& path);
  ~ResultsStore();
  ResultsStore(ResultsStore&&) noexcept;
  ResultsStore& operator=(ResultsStore&&) noexcept;

  // Opens (and migrates) a store that exists already: throws pantopt::Error naming the path when
  // the file is empty, writing nothing to it, where the constructor would make it a store.
  static ResultsStore open_existing(const std::string& path);

  // Opens an existing store without writing to it (a file or folder without write permission:
  // SQLite's read-only mode, immutable when its -shm file cannot be made or when the file has hard
  // links and no -wal beside this name). Reads work as usual;
  // every write method throws pantopt::Error saying the store is read-only. Throws pantopt::Error
  // when the file is not a pantopt store or has another schema version (no migration here).
  static ResultsStore open_read_only(const std::string& path);

  // How many names (hard links) the file at `path` has, symbolic links followed: 1 for a plain
  // file, 0 when there is none. Above 1, the store is only opened read-only.
  static std::uintmax_t hard_link_count(const std::string& path);

  // Throws pantopt::Error, as the constructor would, when `path` names what is not a pantopt
  // store (a folder, a FIFO, a file it cannot read, a file that is not SQLite, another program's
  // SQLite file, or a store newer than this build) or a file with hard links; a missing or empty
  // file passes. Reads only,
  // and makes no -wal or -shm file beside a file without one: `pantopt run` and `import` call it
  // before they take the store's lock (run_lock.hpp), so that a wrong path leaves nothing beside
  // it.
  static void refuse_foreign_file(const std::string& path);

  const std::string& path() const;
  int schema_version() const;
  bool read_only() const;

  // Returns the campaign's id, creating it when the name is new. When it exists with another
  // spec_hash, the stored spec is left as it is; compare campaign(name)->spec_hash to detect that.
  std::int64_t ensure_campaign(const std::string& name, const std::string& spec_text,
                               const std::string& spec_hash);
  void update_campaign_spec(std::int64_t campaign_id, const std::string& spec_text,
                            const std::string& spec_hash);
  std::optional<CampaignRecord> campaign(const std::string& name) const;
  std::vector<CampaignRecord> campaigns() const;

  // Runs `writes` (calls of this store's write methods) as one transaction: all of them are
  // stored, or, when `writes` throws (or the process dies), none. Rethrows.
  void in_one_transaction(const std::function<void()>& writes);

  // Inserts, or updates the row with the same (campaign, point key, fingerprint, replicate).
  // Returns its id.
  std::int64_t record_evaluation(std::int64_t campaign_id, const std::string& fingerprint,
                                 const Evaluation& evaluation);
  // The row for that point and fingerprint (replicate 0), if any.
  std::optional<StoredEvaluation> find_evaluation(std::int64_t campaign_id,
                                                  const std::string& fingerprint,
                                                  const DesignPoint& point) const;
  std::vector<StoredEvaluation> evaluations(const EvaluationFilter& filter) const;
  // The distinct speeds (km/h, ascending; within kSpeedToleranceKmh one) of the rows `filter`
  // selects, read without the rows themselves.
  std::vector<double> speeds_kmh(const EvaluationFilter& filter) const;

  // Fits and optima as JSON documents, for the record (what was fitted, on which rows, when).
  std::int64_t record_fit(std::optional<std::int64_t> campaign_id, const std::string& direction,
                          const std::string& model, const std::string& summary_json);
  std::int64_t record_optimum(std::optional<std::int64_t> campaign_id, const std::string& model,
                              double speed_kmh, const std::string& optimum_json);
  std::size_t count_fits() const;
  std::size_t count_optima() const;

  // SQLite's PRAGMA integrity_check: "ok", or its list of problems one per line.
  std::string integrity_check() const;

 private:
  struct Impl;
  explicit ResultsStore(std::unique_ptr<Impl> impl);
  // Opens for writing, creating the store unless `must_exist`; refuses a file with hard links.
  ResultsStore(const std::string& path, bool must_exist);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pantopt
