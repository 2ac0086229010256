#pragma once
// Column-oriented tables for the CSV outputs: one row per point, units in column names
// ("r_hat", "rho_max_m", "gamma_rad"). Numbers are written in shortest round-trip form.
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

namespace standoff {

class Table {
 public:
  using NumberColumn = std::vector<double>;
  using TextColumn = std::vector<std::string>;

  // Adds a column; every column must have the same number of rows (checked on add).
  Table& add(std::string name, NumberColumn values);
  Table& add(std::string name, TextColumn values);
  // Appends the rows of `other` (same columns, same kinds, same order).
  Table& append(const Table& other);

  std::size_t rows() const;
  std::size_t columns() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  bool has(const std::string& name) const;
  const NumberColumn& numbers(const std::string& name) const;  // throws std::out_of_range
  const TextColumn& text(const std::string& name) const;

  // CSV text with a header line; RFC 4180 quoting for text that needs it.
  std::string to_csv() const;

 private:
  std::vector<std::string> names_;
  std::vector<std::variant<NumberColumn, TextColumn>> data_;
};

// An Eigen vector (or a column/row of a matrix, any scalar type) as a table column of doubles.
template <typename Derived>
std::vector<double> to_number_column(const Eigen::DenseBase<Derived>& values) {
  std::vector<double> column(static_cast<std::size_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    column[static_cast<std::size_t>(i)] = static_cast<double>(values(i));
  }
  return column;
}

// A paper artifact or any other output: a table plus a JSON record of every parameter that
// produced it (written beside the CSV as <name>.json, with standoff's version added).
struct Artifact {
  std::string name;
  Table table;
  nlohmann::json parameters = nlohmann::json::object();
};

// Writes `contents` to `path` atomically: to a temporary file in the same folder, flushed, then
// renamed over `path`. A reader never sees a half-written file. Throws standoff::Error.
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

// Writes DIR/<name>.csv and DIR/<name>.json (parameters + "standoff_version" + "columns").
void write_artifact(const std::filesystem::path& directory, const Artifact& artifact);

// Throws InputError("--out", dir, ...) unless `directory` exists (or can be created) and is
// writable; creates it if needed. Probes writability with a temporary file it removes.
void prepare_output_directory(const std::filesystem::path& directory);

}  // namespace standoff
