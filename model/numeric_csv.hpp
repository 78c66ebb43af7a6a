// Numeric CSV: the number parser and error wording shared by the cycle reader
// (model/cycle.cpp) and the tables of component maps (model/em4hev_vehicle.cpp).
#pragma once

#include <string>
#include <vector>

#include "model/errors.hpp"

namespace hevdp {

// "path line N: what".
InputError csv_error_at(const std::string& path, unsigned line, const std::string& what);

// A correctly rounded, finite number, or an InputError naming the file, line
// and column (the CSV library's own parser reads an empty field as 0).
double parse_csv_number(const char* field, const char* column, const std::string& path, unsigned line);

// A whole table of numbers whose header is exactly `columns`, one row per
// line (no quoting, no blank lines inside); at least one row.
std::vector<std::vector<double>> read_numeric_csv(const std::string& path, const std::vector<std::string>& columns);

}  // namespace hevdp
