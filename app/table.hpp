// Columns of equal length, as a result holds them in memory: trajectories,
// costates, a sweep's points. A front end takes the columns as they are
// (Python: numpy arrays, MATLAB: column vectors); the CSV text of a result
// folder is written from the same values (table_csv), so that a double read
// back from the file is the same double.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hevdp::app {

struct Column {
  enum class Kind { real, integer, text };
  std::string name;
  Kind kind = Kind::real;
  std::vector<double> reals;           // Kind::real; NaN is written as an empty field
  std::vector<long long> integers;     // Kind::integer
  std::vector<std::string> texts;      // Kind::text
  std::size_t size() const;
};

struct Table {
  std::vector<Column> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  Column& add(std::string name, Column::Kind kind);
  const Column& at(const std::string& name) const;  // throws std::out_of_range
};

// A header line, then one line per row: doubles as their shortest
// round-trip text ({} of fmt), NaN as an empty field when `nan_empty`.
std::string table_csv(const Table& table, bool nan_empty = false);

// {columns: [{name, kind, values}]}, exact for doubles (how MPI ranks hand
// tables to the root; a single process never encodes them).
nlohmann::ordered_json table_json(const Table& table);
Table table_from_json(const nlohmann::ordered_json& json);

}  // namespace hevdp::app
