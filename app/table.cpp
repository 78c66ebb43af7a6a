#include "app/table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace hevdp::app {

std::size_t Column::size() const {
  switch (kind) {
    case Kind::real: return reals.size();
    case Kind::integer: return integers.size();
    case Kind::text: return texts.size();
  }
  return 0;
}

Column& Table::add(std::string name, Column::Kind kind) {
  columns.push_back(Column{std::move(name), kind, {}, {}, {}});
  return columns.back();
}

const Column& Table::at(const std::string& name) const {
  for (const Column& c : columns)
    if (c.name == name) return c;
  throw std::out_of_range("no column " + name);
}

std::string table_csv(const Table& table, bool nan_empty) {
  std::string out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) out += (c ? "," : "") + table.columns[c].name;
  out += "\n";
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const Column& col = table.columns[c];
      if (c) out += ",";
      switch (col.kind) {
        case Column::Kind::real:
          if (!(nan_empty && std::isnan(col.reals[r]))) out += fmt::format("{}", col.reals[r]);
          break;
        case Column::Kind::integer: out += fmt::format("{}", col.integers[r]); break;
        case Column::Kind::text: out += col.texts[r]; break;
      }
    }
    out += "\n";
  }
  return out;
}

namespace {

const char* kind_name(Column::Kind k) {
  return k == Column::Kind::real ? "real" : k == Column::Kind::integer ? "integer" : "text";
}

}  // namespace

nlohmann::ordered_json table_json(const Table& table) {
  nlohmann::ordered_json columns = nlohmann::ordered_json::array();
  for (const Column& c : table.columns) {
    nlohmann::ordered_json j{{"name", c.name}, {"kind", kind_name(c.kind)}};
    // JSON has no NaN: reals cross as their bits.
    if (c.kind == Column::Kind::real) {
      std::vector<std::uint64_t> bits(c.reals.size());
      for (std::size_t i = 0; i < bits.size(); ++i) std::memcpy(&bits[i], &c.reals[i], sizeof(double));
      j["values"] = bits;
    } else if (c.kind == Column::Kind::integer) {
      j["values"] = c.integers;
    } else {
      j["values"] = c.texts;
    }
    columns.push_back(std::move(j));
  }
  return {{"columns", columns}};
}

Table table_from_json(const nlohmann::ordered_json& json) {
  Table t;
  for (const auto& j : json.at("columns")) {
    const std::string kind = j.at("kind").get<std::string>();
    Column& c = t.add(j.at("name").get<std::string>(), kind == "real"      ? Column::Kind::real
                                                        : kind == "integer" ? Column::Kind::integer
                                                                            : Column::Kind::text);
    if (c.kind == Column::Kind::real) {
      const auto bits = j.at("values").get<std::vector<std::uint64_t>>();
      c.reals.resize(bits.size());
      for (std::size_t i = 0; i < bits.size(); ++i) std::memcpy(&c.reals[i], &bits[i], sizeof(double));
    } else if (c.kind == Column::Kind::integer) {
      c.integers = j.at("values").get<std::vector<long long>>();
    } else {
      c.texts = j.at("values").get<std::vector<std::string>>();
    }
  }
  return t;
}

}  // namespace hevdp::app
