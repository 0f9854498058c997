#pragma once
// Strict reading of TOML tables: every key must be known (misspellings get a "did you
// mean"), every value must have the expected type, and errors name the dotted field.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "slidebeam/base/error.hpp"
#include "slidebeam/io/limits.hpp"
#include "slidebeam/io/suggest.hpp"

namespace slidebeam::io {

class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, std::vector<std::string> allowed)
      : table_(table), path_(std::move(path)), allowed_(std::move(allowed)) {
    for (const auto& [key, node] : table_) {
      (void)node;
      const std::string k(key.str());
      if (std::find(allowed_.begin(), allowed_.end(), k) == allowed_.end())
        throw InputError(field(k), "unknown key" + did_you_mean(k, allowed_) + "; allowed here: " + join(allowed_));
    }
  }

  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) const { return table_.contains(key); }
  const toml::node* node(const std::string& key) const { return table_.get(key); }

  double number(const std::string& key, std::optional<double> fallback = std::nullopt) const {
    const toml::node* n = table_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      throw InputError(field(key), "is required (a number)");
    }
    if (auto v = n->value_exact<double>()) return *v;
    if (auto i = n->value_exact<int64_t>()) return static_cast<double>(*i);
    throw InputError(field(key), "must be a number, got " + describe(*n));
  }

  int integer(const std::string& key, std::optional<int> fallback = std::nullopt) const {
    const toml::node* n = table_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      throw InputError(field(key), "is required (an integer)");
    }
    if (auto i = n->value_exact<int64_t>()) {
      if (*i < -kMaxInteger || *i > kMaxInteger)
        throw InputError(field(key), "integer out of range: must be in -1e9..1e9, got " + std::to_string(*i));
      return static_cast<int>(*i);
    }
    throw InputError(field(key), "must be an integer, got " + describe(*n));
  }

  bool boolean(const std::string& key, bool fallback) const {
    const toml::node* n = table_.get(key);
    if (!n) return fallback;
    if (auto b = n->value_exact<bool>()) return *b;
    throw InputError(field(key), "must be true or false, got " + describe(*n));
  }

  std::string string(const std::string& key, std::optional<std::string> fallback = std::nullopt) const {
    const toml::node* n = table_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      throw InputError(field(key), "is required (a string)");
    }
    if (auto s = n->value_exact<std::string>()) return *s;
    throw InputError(field(key), "must be a string, got " + describe(*n));
  }

  /// One of `choices` (case-insensitive), normalised to lower case.
  std::string choice(const std::string& key, const std::vector<std::string>& choices, std::optional<std::string> fallback) const {
    std::string s = string(key, fallback);
    std::string lower;
    for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (std::find(choices.begin(), choices.end(), lower) == choices.end())
      throw InputError(field(key), "'" + s + "' is not allowed" + did_you_mean(lower, choices) + "; choose one of " + join(choices));
    return lower;
  }

  Eigen::Vector2d point2(const std::string& key) const {
    const toml::node* n = table_.get(key);
    if (!n) throw InputError(field(key), "is required (a point [x, y])");
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2) throw InputError(field(key), "must be a point [x, y], got " + describe(*n));
    Eigen::Vector2d p;
    for (int i = 0; i < 2; ++i) {
      const toml::node& e = *a->get(i);
      if (auto v = e.value_exact<double>()) p[i] = *v;
      else if (auto iv = e.value_exact<int64_t>()) p[i] = static_cast<double>(*iv);
      else throw InputError(field(key), "coordinates must be numbers, got " + describe(e));
      require_finite(field(key), p[i]);
    }
    return p;
  }

  const toml::table* subtable(const std::string& key, bool required) const {
    const toml::node* n = table_.get(key);
    if (!n) {
      if (required) throw InputError(field(key), "the table [" + field(key) + "] is required");
      return nullptr;
    }
    if (!n->is_table()) throw InputError(field(key), "must be a table, got " + describe(*n));
    return n->as_table();
  }

  static std::string describe(const toml::node& n) {
    std::ostringstream os;
    switch (n.type()) {
      case toml::node_type::string: os << "the string \"" << *n.value<std::string>() << "\""; break;
      case toml::node_type::integer: os << "the integer " << *n.value<int64_t>(); break;
      case toml::node_type::floating_point: os << "the number " << *n.value<double>(); break;
      case toml::node_type::boolean: os << (*n.value<bool>() ? "true" : "false"); break;
      case toml::node_type::array: os << "an array of " << n.as_array()->size() << " items"; break;
      case toml::node_type::table: os << "a table"; break;
      default: os << "a date/time value"; break;
    }
    return os.str();
  }

 private:
  const toml::table& table_;
  std::string path_;
  std::vector<std::string> allowed_;
};

}  // namespace slidebeam::io
