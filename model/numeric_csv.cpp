#include "model/numeric_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace hevdp {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

InputError csv_error_at(const std::string& path, unsigned line, const std::string& what) {
  return InputError(path + " line " + std::to_string(line) + ": " + what);
}

double parse_csv_number(const char* field, const char* column, const std::string& path, unsigned line) {
  const char* end = field + std::strlen(field);
  if (field == end) throw csv_error_at(path, line, std::string("empty field in column ") + column);
  double x = 0;
  auto [ptr, ec] = std::from_chars(field, end, x);
  if (ec == std::errc::result_out_of_range)
    throw csv_error_at(path, line, std::string("value \"") + field + "\" in column " + column + " is out of range");
  if (ec != std::errc() || ptr != end)
    throw csv_error_at(path, line, std::string("malformed number \"") + field + "\" in column " + column);
  if (!std::isfinite(x))
    throw csv_error_at(path, line, std::string("non-finite value \"") + field + "\" in column " + column);
  return x;
}

std::vector<std::vector<double>> read_numeric_csv(const std::string& path, const std::vector<std::string>& columns) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::string line;
  std::string expected;
  for (const auto& c : columns) expected += (expected.empty() ? "" : ",") + c;
  if (!std::getline(in, line) || split_fields(line) != columns)
    throw csv_error_at(path, 1, "header \"" + line + "\", expected \"" + expected + "\"");
  std::vector<std::vector<double>> rows;
  for (unsigned number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() != columns.size())
      throw csv_error_at(path, number,
                         std::to_string(fields.size()) + " fields, expected " + std::to_string(columns.size()) + " (" + expected + ")");
    std::vector<double> row;
    for (size_t c = 0; c < fields.size(); ++c)
      row.push_back(parse_csv_number(fields[c].c_str(), columns[c].c_str(), path, number));
    rows.push_back(row);
  }
  if (rows.empty()) throw csv_error_at(path, 2, "no rows after the header");
  return rows;
}

}  // namespace hevdp
