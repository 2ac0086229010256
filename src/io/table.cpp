#include "standoff/io/table.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>
#include <system_error>

#include "standoff/error.hpp"
#include "standoff/version.hpp"

namespace standoff {
namespace {

std::size_t column_size(const std::variant<Table::NumberColumn, Table::TextColumn>& column) {
  return std::visit([](const auto& values) { return values.size(); }, column);
}

std::string quote_csv(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

std::string temporary_sibling(const std::filesystem::path& path) {
  static thread_local std::mt19937_64 generator{std::random_device{}()};
  return fmt::format("{}.tmp-{}-{:x}", path.string(), static_cast<long>(::getpid()), generator());
}

}  // namespace

Table& Table::add(std::string name, NumberColumn values) {
  if (!names_.empty() && values.size() != rows()) {
    throw InternalError(fmt::format("table column '{}' has {} rows, the table has {}", name,
                                    values.size(), rows()));
  }
  names_.push_back(std::move(name));
  data_.emplace_back(std::move(values));
  return *this;
}

Table& Table::add(std::string name, TextColumn values) {
  if (!names_.empty() && values.size() != rows()) {
    throw InternalError(fmt::format("table column '{}' has {} rows, the table has {}", name,
                                    values.size(), rows()));
  }
  names_.push_back(std::move(name));
  data_.emplace_back(std::move(values));
  return *this;
}

Table& Table::append(const Table& other) {
  if (names_.empty()) {
    *this = other;
    return *this;
  }
  if (other.names_ != names_) throw InternalError("table append: the columns differ");
  for (std::size_t c = 0; c < data_.size(); ++c) {
    if (data_[c].index() != other.data_[c].index()) {
      throw InternalError(fmt::format("table append: column '{}' changes kind", names_[c]));
    }
    std::visit(
        [&](auto& mine) {
          using Column = std::decay_t<decltype(mine)>;
          const auto& theirs = std::get<Column>(other.data_[c]);
          mine.insert(mine.end(), theirs.begin(), theirs.end());
        },
        data_[c]);
  }
  return *this;
}

std::size_t Table::rows() const { return data_.empty() ? 0 : column_size(data_.front()); }

bool Table::has(const std::string& name) const {
  for (const auto& n : names_)
    if (n == name) return true;
  return false;
}

const Table::NumberColumn& Table::numbers(const std::string& name) const {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c] == name) {
      if (const auto* values = std::get_if<NumberColumn>(&data_[c])) return *values;
      throw std::out_of_range("table column '" + name + "' is text, not numbers");
    }
  }
  throw std::out_of_range("table has no column '" + name + "'");
}

const Table::TextColumn& Table::text(const std::string& name) const {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c] == name) {
      if (const auto* values = std::get_if<TextColumn>(&data_[c])) return *values;
      throw std::out_of_range("table column '" + name + "' is numbers, not text");
    }
  }
  throw std::out_of_range("table has no column '" + name + "'");
}

std::string Table::to_csv() const {
  std::string out;
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (c) out += ',';
    out += quote_csv(names_[c]);
  }
  out += '\n';
  const std::size_t n = rows();
  out.reserve(out.size() + n * names_.size() * 12);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < data_.size(); ++c) {
      if (c) out += ',';
      if (const auto* numbers = std::get_if<NumberColumn>(&data_[c])) {
        out += format_number((*numbers)[r]);
      } else {
        out += quote_csv(std::get<TextColumn>(data_[c])[r]);
      }
    }
    out += '\n';
  }
  return out;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
  const std::string temporary = temporary_sibling(path);
  {
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream)
      throw IoError(fmt::format("cannot write '{}': cannot create the file", path.string()));
    stream.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    stream.flush();
    if (!stream) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw IoError(fmt::format("cannot write '{}': write failed (disk full?)", path.string()));
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw IoError(fmt::format("cannot write '{}': {}", path.string(), error.message()));
  }
}

void write_artifact(const std::filesystem::path& directory, const Artifact& artifact) {
  nlohmann::json record = artifact.parameters;
  record["artifact"] = artifact.name;
  record["standoff_version"] = kVersion;
  record["columns"] = artifact.table.names();
  record["rows"] = artifact.table.rows();
  write_file_atomically(directory / (artifact.name + ".csv"), artifact.table.to_csv());
  write_file_atomically(directory / (artifact.name + ".json"), record.dump(2) + "\n");
}

void prepare_output_directory(const std::filesystem::path& directory) {
  const std::string shown = directory.string();
  if (shown.empty()) throw InputError("--out", "\"\"", "must name a folder");
  std::error_code error;
  if (std::filesystem::exists(directory, error) &&
      !std::filesystem::is_directory(directory, error)) {
    throw InputError("--out", shown, "exists and is not a folder");
  }
  std::filesystem::create_directories(directory, error);
  if (error) throw InputError("--out", shown, "cannot be created: " + error.message());
  const std::string probe = temporary_sibling(directory / ".standoff-write-probe");
  {
    std::ofstream stream(probe);
    if (!stream) throw InputError("--out", shown, "is not writable");
  }
  std::filesystem::remove(probe, error);
}

}  // namespace standoff
