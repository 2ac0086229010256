// results.sqlite (docs/sweeps.md): table `sweep` (key, value: the canonical spec, the spec text,
// the columns, standoff's version) and table `cases`, one row per case. WAL journal with
// synchronous = NORMAL: a committed transaction survives the process being killed (SIGKILL
// included; not a power cut, which the sweep can simply resume from an earlier commit).
#include <fmt/format.h>
#include <sqlite3.h>

#include <cmath>
#include <limits>

#include "standoff/error.hpp"
#include "standoff/studies/sweep.hpp"
#include "standoff/version.hpp"

namespace standoff::studies {
namespace {

using json = nlohmann::json;

std::string quoted(const std::string& identifier) {
  std::string text = "\"";
  for (const char c : identifier) {
    text += c;
    if (c == '"') text += '"';
  }
  return text + "\"";
}

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      throw IoError(fmt::format("results.sqlite: {} ({})", sqlite3_errmsg(db), sql.substr(0, 80)));
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return statement_; }

 private:
  sqlite3_stmt* statement_ = nullptr;
};

void execute(sqlite3* db, const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? message : "unknown error";
    sqlite3_free(message);
    throw IoError(fmt::format("results.sqlite: {}", text));
  }
}

std::string column_text(sqlite3_stmt* statement, int column) {
  const unsigned char* text = sqlite3_column_text(statement, column);
  return text == nullptr ? std::string() : reinterpret_cast<const char*>(text);
}

CaseStatus parse_status(const std::string& text) {
  if (text == "invalid") return CaseStatus::invalid;
  if (text == "infeasible") return CaseStatus::infeasible;
  return CaseStatus::ok;
}

sqlite3* open_database(const std::filesystem::path& path, int flags) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw InputError("results database", path.string(),
                     fmt::format("cannot be opened ({})", message));
  }
  sqlite3_busy_timeout(db, 5000);
  return db;
}

std::string read_meta(sqlite3* db, const std::string& key) {
  Statement select(db, "SELECT value FROM sweep WHERE key = ?");
  sqlite3_bind_text(select.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(select.get()) != SQLITE_ROW) return {};
  return column_text(select.get(), 0);
}

}  // namespace

struct ResultStore::Impl {
  sqlite3* db = nullptr;
  const SweepPlan* plan = nullptr;
  std::filesystem::path path;
  ~Impl() { sqlite3_close(db); }
};

ResultStore::ResultStore(const std::filesystem::path& path, const SweepPlan& plan, bool resume)
    : impl_(std::make_unique<Impl>()) {
  impl_->plan = &plan;
  impl_->path = path;
  std::error_code error;
  const bool exists = std::filesystem::exists(path, error);
  if (exists && !resume) {
    throw InputError("--out", path.parent_path().string(),
                     "already holds results.sqlite of a sweep; pass --resume to finish it, "
                     "or choose a new folder");
  }
  impl_->db = open_database(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  sqlite3* db = impl_->db;
  execute(db, "PRAGMA journal_mode = WAL");
  execute(db, "PRAGMA synchronous = NORMAL");
  const std::string canonical = plan.spec.canonical().dump();
  if (exists) {
    bool is_sweep = false;
    {
      Statement check(db,
                      "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'sweep'");
      is_sweep = sqlite3_step(check.get()) == SQLITE_ROW && sqlite3_column_int(check.get(), 0) == 1;
    }
    if (!is_sweep) {
      throw InputError("--resume", path.string(), "is not a standoff sweep database");
    }
    if (read_meta(db, "canonical_spec") != canonical) {
      throw InputError("--resume", path.parent_path().string(),
                       "results.sqlite holds a different sweep (its base, axes, metrics or "
                       "[montecarlo] differ from this spec); choose a new folder for this spec");
    }
    return;
  }
  std::string columns = "case_index INTEGER PRIMARY KEY, status TEXT NOT NULL, error TEXT NOT NULL";
  for (const std::string& axis : plan.axis_columns) columns += ", " + quoted(axis);
  for (const std::string& metric : plan.metric_columns) columns += ", " + quoted(metric) + " REAL";
  columns += ", seconds REAL NOT NULL";
  execute(db, "BEGIN");
  execute(db, "CREATE TABLE sweep (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  execute(db, fmt::format("CREATE TABLE cases ({})", columns));
  Statement insert(db, "INSERT INTO sweep (key, value) VALUES (?, ?)");
  json column_names = json::array();
  for (const std::string& axis : plan.axis_columns) column_names.push_back(axis);
  for (const std::string& metric : plan.metric_columns) column_names.push_back(metric);
  const std::vector<std::pair<std::string, std::string>> meta = {
      {"canonical_spec", canonical},
      {"spec_text", plan.spec.text},
      {"spec_source", plan.spec.source_name},
      {"base_source", plan.spec.base_source},
      {"case_count", std::to_string(plan.cases.size())},
      {"columns", column_names.dump()},
      {"standoff_version", std::string(kVersion)},
  };
  for (const auto& [key, value] : meta) {
    sqlite3_reset(insert.get());
    sqlite3_bind_text(insert.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(insert.get(), 2, value.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(insert.get()) != SQLITE_DONE)
      throw IoError("results.sqlite: writing the spec failed");
  }
  execute(db, "COMMIT");
}

ResultStore::~ResultStore() = default;

std::vector<bool> ResultStore::stored() const {
  std::vector<bool> present(impl_->plan->cases.size(), false);
  Statement select(impl_->db, "SELECT case_index FROM cases");
  while (sqlite3_step(select.get()) == SQLITE_ROW) {
    const auto index = static_cast<std::size_t>(sqlite3_column_int64(select.get(), 0));
    if (index < present.size()) present[index] = true;
  }
  return present;
}

std::size_t ResultStore::stored_failures() const {
  Statement select(impl_->db, "SELECT count(*) FROM cases WHERE status != 'ok'");
  if (sqlite3_step(select.get()) != SQLITE_ROW) return 0;
  return static_cast<std::size_t>(sqlite3_column_int64(select.get(), 0));
}

void ResultStore::write(std::span<const CaseResult> results) {
  const SweepPlan& plan = *impl_->plan;
  sqlite3* db = impl_->db;
  std::string names = "case_index, status, error";
  std::string marks = "?, ?, ?";
  for (const std::string& axis : plan.axis_columns) {
    names += ", " + quoted(axis);
    marks += ", ?";
  }
  for (const std::string& metric : plan.metric_columns) {
    names += ", " + quoted(metric);
    marks += ", ?";
  }
  names += ", seconds";
  marks += ", ?";
  execute(db, "BEGIN");
  try {
    Statement insert(db,
                     fmt::format("INSERT OR REPLACE INTO cases ({}) VALUES ({})", names, marks));
    sqlite3_stmt* statement = insert.get();
    for (const CaseResult& result : results) {
      sqlite3_reset(statement);
      int column = 1;
      sqlite3_bind_int64(statement, column++, static_cast<sqlite3_int64>(result.index));
      sqlite3_bind_text(statement, column++, status_name(result.status), -1, SQLITE_STATIC);
      sqlite3_bind_text(statement, column++, result.error.c_str(), -1, SQLITE_TRANSIENT);
      const SweepCase& sweep_case = plan.cases.at(result.index);
      for (const json& value : sweep_case.values) {
        if (value.is_number()) {
          sqlite3_bind_double(statement, column++, value.get<double>());
        } else {
          const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
          sqlite3_bind_text(statement, column++, text.c_str(), -1, SQLITE_TRANSIENT);
        }
      }
      for (const double metric : result.metrics) {
        // NaN (not applicable) is stored as NULL, which SQLite would make of it anyway.
        if (std::isnan(metric)) {
          sqlite3_bind_null(statement, column++);
        } else {
          sqlite3_bind_double(statement, column++, metric);
        }
      }
      sqlite3_bind_double(statement, column++, result.seconds);
      if (sqlite3_step(statement) != SQLITE_DONE) {
        throw IoError(fmt::format("results.sqlite: {}", sqlite3_errmsg(db)));
      }
    }
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  execute(db, "COMMIT");
}

std::vector<CaseResult> ResultStore::read() const {
  const SweepPlan& plan = *impl_->plan;
  std::string names = "case_index, status, error, seconds";
  for (const std::string& metric : plan.metric_columns) names += ", " + quoted(metric);
  Statement select(impl_->db, fmt::format("SELECT {} FROM cases ORDER BY case_index", names));
  std::vector<CaseResult> results;
  while (sqlite3_step(select.get()) == SQLITE_ROW) {
    CaseResult result;
    result.index = static_cast<std::size_t>(sqlite3_column_int64(select.get(), 0));
    result.status = parse_status(column_text(select.get(), 1));
    result.error = column_text(select.get(), 2);
    result.seconds = sqlite3_column_double(select.get(), 3);
    for (std::size_t m = 0; m < plan.metric_columns.size(); ++m) {
      const int column = 4 + static_cast<int>(m);
      result.metrics.push_back(sqlite3_column_type(select.get(), column) == SQLITE_NULL
                                   ? std::numeric_limits<double>::quiet_NaN()
                                   : sqlite3_column_double(select.get(), column));
    }
    if (result.index < plan.cases.size()) results.push_back(std::move(result));
  }
  return results;
}

nlohmann::json stored_spec(const std::filesystem::path& database) {
  std::error_code error;
  if (!std::filesystem::exists(database, error)) {
    throw InputError("--export", database.parent_path().string(),
                     "holds no results.sqlite (give the --out folder of a sweep)");
  }
  sqlite3* db = open_database(database, SQLITE_OPEN_READONLY);
  std::string text;
  try {
    text = read_meta(db, "canonical_spec");
  } catch (const Error&) {
    text.clear();
  }
  sqlite3_close(db);
  if (text.empty()) {
    throw InputError("--export", database.string(), "is not a standoff sweep database");
  }
  return json::parse(text);
}

}  // namespace standoff::studies
