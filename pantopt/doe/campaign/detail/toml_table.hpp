// TomlTable (internal to the campaign file reader; includes toml++): one table of a campaign file
// with typed, checked reads whose errors name the file, the line, the table and the key.
//
//   TomlTable t(file, root["refine"].as_table(), "refine");
//   t.check_keys({"criterion", "tolerance_deg"});     // unknown keys: error with did-you-mean
//   double tolerance = t.number("tolerance_deg", 0.05);
//   t.fail_at("tolerance_deg", "tolerance_deg must be positive, got -1");
//   // file.toml:14: [refine] tolerance_deg must be positive, got -1
#pragma once

#include <toml++/toml.h>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pantopt::doe::campaign_file {

// "a string", "an integer", ...: what a node is, for messages.
std::string type_name(const toml::node& node);

class TomlTable {
 public:
  // `table` may be null: a table the file leaves out (every read gives nothing).
  TomlTable(std::string file, const toml::table* table, std::string name);

  bool present() const { return table_ != nullptr; }
  bool has(const std::string& key) const { return node(key) != nullptr; }
  const toml::node* node(const std::string& key) const;

  [[noreturn]] void fail(const toml::source_region& where, const std::string& message) const;
  [[noreturn]] void fail_at(const std::string& key, const std::string& message) const;
  // Where the table starts (line 0 when it is not in the file).
  toml::source_region where() const;

  // Every key must be one of `allowed`.
  void check_keys(const std::vector<std::string>& allowed) const;
  void require(const std::string& key, const std::string& what) const;

  std::optional<double> number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double as_number(const toml::node& n, const std::string& what) const;
  std::optional<std::int64_t> integer(const std::string& key, std::int64_t min,
                                      std::int64_t max) const;
  // An integer in [min, max] (max defaults to the largest int): the value, or fallback when the
  // key is absent; out of range, "KEY must be between MIN and MAX, got V".
  int count(const std::string& key, int min, int fallback) const;
  int count(const std::string& key, int min, int max, int fallback) const;
  std::optional<std::string> string(const std::string& key) const;
  std::optional<bool> boolean(const std::string& key) const;  // true or false
  // A string that must be one of `names` (else an error with a did-you-mean).
  std::optional<std::string> choice(const std::string& key,
                                    const std::vector<std::string>& names) const;
  const toml::array& array(const std::string& key, const std::string& expected) const;
  std::vector<double> numbers(const std::string& key, const std::string& expected) const;
  // A sub-table (an inline table such as direction_names = {...}).
  TomlTable sub_table(const std::string& key) const;

  const toml::table* raw() const { return table_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  const toml::table* table_;
  std::string name_;
};

}  // namespace pantopt::doe::campaign_file
