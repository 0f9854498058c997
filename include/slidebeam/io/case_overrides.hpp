#pragma once
// Overrides of case-file fields before validation (the CLI's `--set key=value`):
// a dotted key into the TOML tree (`sliding.elements`, `analysis.dt`, `motion.V0`; an
// integer component indexes an array, `loads.0.f2`) and a value read as a TOML value
// (numbers, booleans, "quoted strings", arrays, inline tables); anything that is not a
// TOML value is taken as a bare-word string (`analysis.integrator=ida`). Missing tables
// and keys are created (the case's validation then rejects unknown keys, and the message
// names the --set that introduced them); a path that cannot be followed (into a number,
// past the end of an array) is an InputError naming the --set.
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "slidebeam/base/error.hpp"
#include "slidebeam/io/case_file.hpp"

namespace slidebeam::io {

struct CaseOverride {
  std::string path;   ///< dotted key, e.g. "loads.0.f2"
  std::string value;  ///< the value text, e.g. "2.0"
  std::string option() const { return "--set " + path + "=" + value; }
};

namespace detail {

inline bool is_index(const std::string& k) {
  if (k.empty() || k.size() > 9) return false;
  for (char ch : k)
    if (ch < '0' || ch > '9') return false;
  return true;
}

inline std::vector<std::string> override_keys(const CaseOverride& o) {
  std::vector<std::string> keys(1);
  for (char ch : o.path) {
    if (ch == '.') {
      keys.emplace_back();
      continue;
    }
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    if (!ok) throw InputError("--set", "'" + o.path + "' is not a dotted key (letters, digits, _ and -, separated by '.')");
    keys.back() += ch;
  }
  for (const auto& k : keys)
    if (k.empty()) throw InputError("--set", "'" + o.path + "' has an empty key component (give e.g. sliding.elements or loads.0.f2)");
  return keys;
}

/// The name a validator gives the field at keys[0..n): "loads[0].f2", "analysis.dt".
inline std::string field_name(const std::vector<std::string>& keys, const std::vector<bool>& in_array, std::size_t n) {
  std::string f;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && in_array[i]) f += "[" + keys[i] + "]";
    else f += (i > 0 ? "." : "") + keys[i];
  }
  return f;
}

inline bool field_within(const std::string& field, const std::string& prefix) {
  if (prefix.empty() || field.compare(0, prefix.size(), prefix) != 0) return false;
  return field.size() == prefix.size() || field[prefix.size()] == '.' || field[prefix.size()] == '[';
}

}  // namespace detail

/// Splits a `key=value` argument at the first '='.
inline CaseOverride parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", "'" + arg + "' must be key=value, e.g. --set sliding.elements=16 or --set analysis.integrator=ida");
  CaseOverride o{arg.substr(0, eq), arg.substr(eq + 1)};
  detail::override_keys(o);  // checks the key syntax
  return o;
}

/// The override's value as the single entry "v" of a table: a TOML value, else a bare string.
inline toml::table override_value(const CaseOverride& o) {
  try {
    const std::string doc = "v = " + o.value + "\n";
    toml::table t = toml::parse(std::string_view(doc), std::string_view("--set"));
    if (t.size() == 1 && t.contains("v")) return t;
  } catch (const toml::parse_error& e) {
    const char c0 = o.value.empty() ? '\0' : o.value.front();
    if (c0 == '[' || c0 == '{' || c0 == '"' || c0 == '\'')  // meant as an array, table or quoted string
      throw InputError(o.option(), "the value is not valid TOML: " + std::string(e.description()));
  }
  toml::table t;
  t.insert_or_assign("v", o.value);  // a bare word: a string
  return t;
}

/// Applies the overrides in order to a parsed case tree. Returns, per override, the field
/// (validator spelling, e.g. "sliding.elemnts") of the first key it had to create, or "".
inline std::vector<std::string> apply_overrides(toml::table& root, const std::vector<CaseOverride>& overrides) {
  std::vector<std::string> created;
  for (const CaseOverride& o : overrides) {
    const std::vector<std::string> keys = detail::override_keys(o);
    std::vector<bool> in_array(keys.size(), false);
    toml::table value = override_value(o);
    std::string first_created;
    toml::node* cur = &root;  // the container holding keys[i]
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const bool leaf = i + 1 == keys.size();
      const std::string here = detail::field_name(keys, in_array, i);  // the container's field
      // What keys[i] must become when created: a value (leaf), an array (next key is an index) or a table.
      auto make = [&](auto&& insert) {
        if (first_created.empty()) first_created = detail::field_name(keys, in_array, i + 1);
        if (leaf) value.get("v")->visit([&](auto&& v) { insert(std::move(v)); });
        else if (detail::is_index(keys[i + 1])) insert(toml::array{});
        else insert(toml::table{});
      };
      if (toml::table* t = cur->as_table()) {
        toml::node* next = t->get(keys[i]);
        if (!next || leaf) {
          make([&](auto&& v) { t->insert_or_assign(keys[i], std::move(v)); });
          next = t->get(keys[i]);
          if (leaf) break;
        }
        cur = next;
      } else if (toml::array* a = cur->as_array()) {
        in_array[i] = true;
        if (!detail::is_index(keys[i]))
          throw InputError(o.option(), here + " is an array: give an index, e.g. " + here + ".0" + (leaf ? "" : "." + keys[i + 1]));
        const std::size_t idx = static_cast<std::size_t>(std::stoul(keys[i]));
        if (idx > a->size())
          throw InputError(o.option(), here + " has " + std::to_string(a->size()) + " entries: no entry " + keys[i] + " (indices 0.." +
                                           std::to_string(a->size()) + ", the last appends one)");
        if (idx == a->size()) make([&](auto&& v) { a->push_back(std::move(v)); });
        else if (leaf) value.get("v")->visit([&](auto&& v) { a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(idx), std::move(v)); });
        if (leaf) break;
        cur = a->get(idx);
      } else {
        throw InputError(o.option(), here + " is " + TableReader::describe(*cur) + ", not a table: it has no field '" + keys[i] + "'");
      }
    }
    created.push_back(first_created);
  }
  return created;
}

/// Parses TOML text, applies the overrides and validates the case. A validation error on
/// a field an override set (or created) names that --set.
inline CaseSpec parse_case_with_overrides(const std::string& text, const std::string& source, const std::vector<CaseOverride>& overrides) {
  toml::table root = parse_case_tree(text, source);
  if (overrides.empty()) return parse_case(root, source);
  const std::vector<std::string> created = apply_overrides(root, overrides);
  try {
    return parse_case(root, source);
  } catch (const InputError& e) {
    for (std::size_t i = overrides.size(); i-- > 0;) {
      const std::vector<std::string> keys = detail::override_keys(overrides[i]);
      // The field as validators spell it: indices of arrays in brackets (the tree tells which are arrays).
      std::vector<bool> in_array(keys.size(), false);
      const toml::node* cur = &root;
      for (std::size_t k = 0; k < keys.size() && cur; ++k) {
        if (const toml::array* a = cur->as_array()) {
          in_array[k] = true;
          cur = a->get(static_cast<std::size_t>(std::stoul(keys[k])));
        } else if (const toml::table* t = cur->as_table()) {
          cur = t->get(keys[k]);
        } else {
          cur = nullptr;
        }
      }
      const std::string field = detail::field_name(keys, in_array, keys.size());
      if (detail::field_within(e.field(), field) || detail::field_within(e.field(), created[i])) {
        std::string msg = e.what();
        const std::string prefix = e.field() + ": ";
        if (msg.compare(0, prefix.size(), prefix) == 0) msg = msg.substr(prefix.size());
        throw InputError(e.field(), msg + " (from " + overrides[i].option() + ")");
      }
    }
    throw;
  }
}

/// A case file with overrides.
inline CaseSpec load_case_file(const std::string& path, const std::vector<CaseOverride>& overrides) {
  return parse_case_with_overrides(read_text_file(path), path, overrides);
}

}  // namespace slidebeam::io
