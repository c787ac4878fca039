#include "csv_writer.hpp"

#include <sstream>
#include <stdexcept>

namespace tracs::harness {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns)
    : file_(file), columns_(std::move(columns)), out_(file, std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + file.string());
  append(columns_);
}

void CsvWriter::append(const std::vector<std::string>& fields) {
  if (fields.size() != columns_.size()) {
    throw std::invalid_argument("CSV row has " + std::to_string(fields.size()) + " fields for " +
                                std::to_string(columns_.size()) + " columns");
  }
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out_ << ',';
    out_ << csv_field(fields[i]);
  }
  out_ << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + file_.string());
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {
// One record; quoted fields may span lines. Returns false at end of input.
bool read_record(std::istream& in, std::vector<std::string>& fields) {
  fields.clear();
  std::string field;
  bool quoted = false;
  bool any = false;
  char c;
  while (in.get(c)) {
    any = true;
    if (quoted) {
      if (c == '"') {
        if (in.peek() == '"') {
          in.get(c);
          field += '"';
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      break;
    } else if (c != '\r') {
      field += c;
    }
  }
  if (!any) return false;
  fields.push_back(std::move(field));
  return true;
}
}  // namespace

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  CsvTable t;
  std::vector<std::string> rec;
  if (!read_record(in, t.columns)) return t;
  while (read_record(in, rec)) t.rows.push_back(rec);
  return t;
}

}  // namespace tracs::harness
