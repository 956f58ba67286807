#include "pantopt/doe/campaign/detail/campaign_tables.hpp"

#include <filesystem>

#include "pantopt/core/terminal_text.hpp"

namespace pantopt::doe::campaign_file {

const std::vector<std::string>& campaign_table_keys() {
  static const std::vector<std::string> keys = {"name", "store", "work_dir"};
  return keys;
}

void read_campaign_table(const TomlTable& t, const std::string& dir, CampaignSpec& spec) {
  t.check_keys(campaign_table_keys());
  t.require("name", "the campaign's name in the results store");
  spec.name = *t.string("name");
  if (spec.name.empty()) t.fail_at("name", "name must not be empty");
  // Names are printed to terminals and logs: a control character (newline, escape) would
  // forge lines or colours there.
  if (has_control_character(spec.name))
    t.fail_at("name", "name must not hold control characters (newlines, tabs, escapes)");
  // Without `store` the name is the store's file name in the campaign file's folder: it must not
  // lead elsewhere ("../x", "sub/x") or hide the file ("." gives "..db").
  if (!t.string("store") &&
      (spec.name.find_first_of("/\\") != std::string::npos || spec.name.front() == '.'))
    t.fail_at("name", "name '" + spec.name +
                          "' cannot name the default store file <name>.db beside the campaign "
                          "file (it holds a '/' or '\\' or starts with '.'): give `store = "
                          "\"FILE.db\"` too, or another name");
  const std::string store = t.string("store").value_or(spec.name + ".db");
  if (store.empty()) t.fail_at("store", "store must name a file");
  spec.store_path = absolute_path(dir, store);
  if (auto work = t.string("work_dir")) {
    if (work->empty()) t.fail_at("work_dir", "work_dir must name a folder");
    spec.work_dir = absolute_path(dir, *work);
  } else {
    std::filesystem::path store_path(spec.store_path);
    spec.work_dir = (store_path.parent_path() / (store_path.stem().string() + ".work")).string();
  }
}

}  // namespace pantopt::doe::campaign_file
