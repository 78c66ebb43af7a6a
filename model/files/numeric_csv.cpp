#include "model/files/numeric_csv.hpp"

// The header-only parser copies file names with strncpy into fixed buffers,
// which GCC flags once inlined here; the truncation is its documented behaviour.
#pragma GCC diagnostic push
#ifndef __clang__  // a GCC warning; clang would warn about the unknown name
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#endif
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "model/files/input_file.hpp"

namespace hevdp {
namespace {

template <unsigned N>
using FccpReader = io::CSVReader<N, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                             io::empty_line_comment>;

std::string joined(const std::vector<std::string>& columns) {
  std::string out;
  for (const auto& c : columns) out += (out.empty() ? "" : ",") + c;
  return out;
}

// The library's own messages repeat a truncated file name and its own line
// wording; ours lead with the full path and line, so only the cause is kept.
std::string describe(const io::error::base& e, const std::vector<std::string>& columns) {
  namespace err = io::error;
  if (auto* m = dynamic_cast<const err::missing_column_in_header*>(&e))
    return "header lacks column \"" + std::string(m->column_name) + "\" (expected " + joined(columns) + ")";
  if (auto* x = dynamic_cast<const err::extra_column_in_header*>(&e))
    return "header has column \"" + std::string(x->column_name) + "\", expected only " + joined(columns);
  if (auto* d = dynamic_cast<const err::duplicated_column_in_header*>(&e))
    return "header has column \"" + std::string(d->column_name) + "\" twice";
  if (dynamic_cast<const err::header_missing*>(&e)) return "no header (expected " + joined(columns) + ")";
  if (dynamic_cast<const err::too_few_columns*>(&e)) return "truncated row: fewer columns than the header";
  if (dynamic_cast<const err::too_many_columns*>(&e)) return "more columns than the header";
  return e.what();
}

// libfccp fixes the number of columns at compile time.
template <unsigned N>
unsigned read_n(const std::string& text, const std::string& path, const std::vector<std::string>& columns,
                CsvHeader header, const CsvRow& row) {
  FccpReader<N> csv(path, text.data(), text.data() + text.size());
  const io::ignore_column policy = header == CsvHeader::exactly ? io::ignore_no_column : io::ignore_extra_column;
  std::array<std::string, N> names;
  std::copy(columns.begin(), columns.end(), names.begin());
  try {
    std::apply([&](const auto&... name) { csv.read_header(policy, name...); }, names);
  } catch (const io::error::base& e) {
    throw csv_error_at(path, std::max(1u, csv.get_file_line()), describe(e, columns));
  }
  std::array<char*, N> fields{};
  std::vector<const char*> view(N);
  try {
    while (std::apply([&](auto&... f) { return csv.read_row(f...); }, fields)) {
      std::copy(fields.begin(), fields.end(), view.begin());
      row(csv.get_file_line(), view);
    }
  } catch (const io::error::base& e) {
    throw csv_error_at(path, csv.get_file_line(), describe(e, columns));
  }
  return std::max(1u, csv.get_file_line());
}

}  // namespace

InputError csv_error_at(const std::string& path, unsigned line, const std::string& what) {
  return InputError({{}, path, line}, path + " line " + std::to_string(line) + ": " + what);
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

std::string read_csv_file(const std::string& path, const std::string& kind) {
  return read_input_file(path, kMaxCsvFileBytes, kind);
}

unsigned read_csv(const std::string& text, const std::string& path, const std::vector<std::string>& columns,
                  CsvHeader header, const CsvRow& row) {
  // The parser hands out NUL-terminated fields, so a NUL byte would silently cut one short.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw csv_error_at(path, 1 + static_cast<unsigned>(std::count(text.begin(), text.begin() + nul, '\n')),
                       "NUL byte in the file (a CSV file is text)");
  switch (columns.size()) {
    case 1: return read_n<1>(text, path, columns, header, row);
    case 2: return read_n<2>(text, path, columns, header, row);
    case 3: return read_n<3>(text, path, columns, header, row);
    case 4: return read_n<4>(text, path, columns, header, row);
    case 5: return read_n<5>(text, path, columns, header, row);
    case 6: return read_n<6>(text, path, columns, header, row);
    default: throw std::logic_error("read_csv: 1 to 6 columns");
  }
}

std::vector<std::vector<double>> read_numeric_csv(const std::string& path, const std::vector<std::string>& columns) {
  std::vector<std::vector<double>> rows;
  read_csv(read_csv_file(path, "CSV table"), path, columns, CsvHeader::exactly,
           [&](unsigned line, const std::vector<const char*>& fields) {
             std::vector<double> r;
             for (std::size_t c = 0; c < fields.size(); ++c)
               r.push_back(parse_csv_number(fields[c], columns[c].c_str(), path, line));
             rows.push_back(std::move(r));
           });
  if (rows.empty()) throw csv_error_at(path, 2, "no rows after the header");
  return rows;
}

}  // namespace hevdp
