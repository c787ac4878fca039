// runs.csv: one row per run, appended and flushed as each run ends, so an interrupted
// benchmark keeps every finished row.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace tracs::harness {

class CsvWriter {
 public:
  // Starts a new file (truncating an old one) and writes the header.
  CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  // fields[i] belongs to columns()[i]; throws std::invalid_argument on a size mismatch.
  void append(const std::vector<std::string>& fields);

 private:
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

// RFC 4180 quoting: fields with a comma, quote or line break are quoted, quotes doubled.
std::string csv_field(const std::string& s);

// Reads a file written by CsvWriter (used by the summaries and the tests): the header row
// and the data rows.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 when absent
};
CsvTable read_csv(const std::filesystem::path& file);

}  // namespace tracs::harness
