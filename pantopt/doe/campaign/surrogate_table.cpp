// [surrogate]: the names, the defaults and the rule for the nugget are the surrogate layer's
// (surrogate/surrogate_options.hpp); this reader only adds the file's line to its errors.
#include "pantopt/core/error.hpp"
#include "pantopt/doe/campaign/detail/campaign_tables.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::doe::campaign_file {
namespace {

// "\"none\", \"estimated\", \"auto\"": the accepted names quoted as the file writes them.
std::string quoted(const std::vector<std::string>& names) {
  std::vector<std::string> q;
  for (const auto& name : names) q.push_back("\"" + name + "\"");
  std::string text;
  for (std::size_t i = 0; i < q.size(); ++i) text += (i == 0 ? "" : ", ") + q[i];
  return text;
}

}  // namespace

const std::vector<std::string>& surrogate_table_keys() {
  static const std::vector<std::string> keys = {"model", "kernel", "trend", "nugget"};
  return keys;
}

void read_surrogate_table(const TomlTable& t, surrogate::SurrogateOptions& surrogate) {
  t.check_keys(surrogate_table_keys());
  if (auto model = t.choice("model", surrogate::model_names()))
    surrogate.kind = surrogate::parse_model_kind(*model);
  if (auto kernel = t.choice("kernel", surrogate::kernel_setting_names()))
    surrogate::set_kernel_setting(surrogate, *kernel);
  if (auto trend = t.choice("trend", surrogate::trend_names()))
    surrogate.trend = surrogate::parse_trend_kind(*trend);
  if (const toml::node* nugget = t.node("nugget")) {
    if (nugget->is_number()) {
      surrogate.nugget = surrogate::NuggetMode::fixed;
      surrogate.nugget_value = t.as_number(*nugget, "nugget");
    } else if (nugget->is_string()) {
      surrogate::set_nugget_setting(surrogate,
                                    *t.choice("nugget", surrogate::nugget_setting_names()));
    } else {
      t.fail_at("nugget", "nugget must be " + quoted(surrogate::nugget_setting_names()) +
                              " or a number (a fixed nugget), got " + type_name(*nugget));
    }
  }
  try {
    surrogate::validate(surrogate);
  } catch (const Error& e) {
    t.fail_at("nugget", e.what());  // the nugget value is what the rule is about
  }
}

}  // namespace pantopt::doe::campaign_file
