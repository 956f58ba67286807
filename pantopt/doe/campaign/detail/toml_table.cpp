#include "pantopt/doe/campaign/detail/toml_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "pantopt/core/did_you_mean.hpp"
#include "pantopt/core/error.hpp"

namespace pantopt::doe::campaign_file {

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

TomlTable::TomlTable(std::string file, const toml::table* table, std::string name)
    : file_(std::move(file)), table_(table), name_(std::move(name)) {}

const toml::node* TomlTable::node(const std::string& key) const {
  return table_ ? table_->get(key) : nullptr;
}

void TomlTable::fail(const toml::source_region& where, const std::string& message) const {
  std::string location = file_;
  if (where.begin.line > 0) location += ":" + std::to_string(where.begin.line);
  throw Error(location + ": [" + name_ + "] " + message);
}

void TomlTable::fail_at(const std::string& key, const std::string& message) const {
  const toml::node* n = node(key);
  fail(n ? n->source() : where(), message);
}

toml::source_region TomlTable::where() const {
  return table_ ? table_->source() : toml::source_region{};
}

void TomlTable::check_keys(const std::vector<std::string>& allowed) const {
  if (!table_) return;
  for (const auto& [key, value] : *table_) {
    const std::string name(key.str());
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      fail(key.source(), "unknown key '" + name + "'" + name_hint(name, allowed));
  }
}

void TomlTable::require(const std::string& key, const std::string& what) const {
  if (has(key)) return;
  if (!present())
    throw Error(file_ + ": missing table [" + name_ + "] (it needs " + key + ": " + what + ")");
  fail(where(), "missing required key '" + key + "' (" + what + ")");
}

std::optional<double> TomlTable::number(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  return as_number(*n, key);
}

double TomlTable::number(const std::string& key, double fallback) const {
  return number(key).value_or(fallback);
}

double TomlTable::as_number(const toml::node& n, const std::string& what) const {
  double value = 0.0;
  if (auto i = n.as_integer())
    value = static_cast<double>(i->get());
  else if (auto f = n.as_floating_point())
    value = f->get();
  else
    fail(n.source(), what + " must be a number, got " + type_name(n));
  if (!std::isfinite(value)) fail(n.source(), what + " must be a finite number");
  return value;
}

std::optional<std::int64_t> TomlTable::integer(const std::string& key, std::int64_t min,
                                               std::int64_t max) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const auto* i = n->as_integer();
  if (!i) fail(n->source(), key + " must be an integer, got " + type_name(*n));
  const std::int64_t value = i->get();
  if (value < min || value > max)
    fail(n->source(), key + " must be " +
                          (value < min && max == std::numeric_limits<int>::max()
                               ? "at least " + std::to_string(min)
                               : "between " + std::to_string(min) + " and " + std::to_string(max)) +
                          ", got " + std::to_string(value));
  return value;
}

int TomlTable::count(const std::string& key, int min, int fallback) const {
  return count(key, min, std::numeric_limits<int>::max(), fallback);
}

int TomlTable::count(const std::string& key, int min, int max, int fallback) const {
  return static_cast<int>(integer(key, min, max).value_or(fallback));
}

std::optional<std::string> TomlTable::string(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const auto* s = n->as_string();
  if (!s) fail(n->source(), key + " must be a string, got " + type_name(*n));
  return s->get();
}

std::optional<bool> TomlTable::boolean(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const auto* b = n->as_boolean();
  if (!b) fail(n->source(), key + " must be true or false, got " + type_name(*n));
  return b->get();
}

std::optional<std::string> TomlTable::choice(const std::string& key,
                                             const std::vector<std::string>& names) const {
  auto value = string(key);
  if (value && std::find(names.begin(), names.end(), *value) == names.end())
    fail_at(key, key + " \"" + *value + "\" is not known" + name_hint(*value, names));
  return value;
}

const toml::array& TomlTable::array(const std::string& key, const std::string& expected) const {
  const toml::node* n = node(key);
  if (!n) fail(where(), "missing required key '" + key + "' (" + expected + ")");
  const auto* a = n->as_array();
  if (!a) fail(n->source(), key + " must be " + expected + ", got " + type_name(*n));
  return *a;
}

std::vector<double> TomlTable::numbers(const std::string& key, const std::string& expected) const {
  std::vector<double> values;
  for (const toml::node& element : array(key, expected)) {
    if (!element.is_number())
      fail(element.source(),
           key + " must be " + expected + ", got an element that is " + type_name(element));
    values.push_back(as_number(element, key));
  }
  return values;
}

TomlTable TomlTable::sub_table(const std::string& key) const {
  const toml::node* n = node(key);
  if (n && !n->is_table()) fail_at(key, key + " must be a table, got " + type_name(*n));
  return TomlTable(file_, n ? n->as_table() : nullptr, name_ + "." + key);
}

}  // namespace pantopt::doe::campaign_file
