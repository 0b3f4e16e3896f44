// particles/state_arrays: named host arrays (row-major tables of one element
// type), the plain form in which the engine hands its state to the host and
// takes it back: particle fields, the neighbour list with its contact
// history, the wall-contact history. Checkpoint files store each table under
// its name. No Kokkos here.
#pragma once
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tumble {

template <class T>
struct NamedTable {
  std::vector<T> values;  // row-major
  int cols = 1;
  std::size_t rows() const { return cols > 0 ? values.size() / static_cast<std::size_t>(cols) : 0; }
};

struct StateArrays {
  std::map<std::string, NamedTable<double>> reals;
  std::map<std::string, NamedTable<std::int32_t>> int32s;
  std::map<std::string, NamedTable<std::int64_t>> int64s;

  // The table `name`, checked to hold `rows` rows (any row count when rows
  // is npos) of `cols` columns; throws std::runtime_error naming the table.
  static constexpr std::size_t any_rows = static_cast<std::size_t>(-1);
  template <class T>
  static const NamedTable<T>& get(const std::map<std::string, NamedTable<T>>& tables, const std::string& name,
                                  std::size_t rows, int cols) {
    const auto it = tables.find(name);
    if (it == tables.end()) throw std::runtime_error("state array '" + name + "' missing");
    const NamedTable<T>& t = it->second;
    if (t.cols != cols || t.values.size() % static_cast<std::size_t>(cols) != 0 || (rows != any_rows && t.rows() != rows))
      throw std::runtime_error("state array '" + name + "' has " + std::to_string(t.rows()) + " rows of " +
                               std::to_string(t.cols) + ", expected " +
                               (rows == any_rows ? std::string("any number") : std::to_string(rows)) + " of " +
                               std::to_string(cols));
    return t;
  }
  const NamedTable<double>& real(const std::string& name, std::size_t rows, int cols) const {
    return get(reals, name, rows, cols);
  }
  const NamedTable<std::int32_t>& int32(const std::string& name, std::size_t rows, int cols) const {
    return get(int32s, name, rows, cols);
  }
  const NamedTable<std::int64_t>& int64(const std::string& name, std::size_t rows, int cols) const {
    return get(int64s, name, rows, cols);
  }
};

}  // namespace tumble
