#include "pantopt/core/process/json_result.hpp"

#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "pantopt/core/evaluation_csv.hpp"
#include "pantopt/core/json_numbers.hpp"

namespace pantopt {
namespace {

using nlohmann::json;

// The non-finite token a marked value stands for, if it is one.
std::optional<std::string> non_finite_token(const json& value) {
  if (!value.is_string()) return std::nullopt;
  return non_finite_number(value.get_ref<const std::string&>());
}

std::string type_name(const json& value) {
  if (non_finite_token(value)) return "a non-finite number";
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    default:
      return "a number";
  }
}

void add_note(Evaluation& evaluation, const std::string& note) {
  evaluation.message += (evaluation.message.empty() ? "" : "; ") + note;
}

std::string apply(const json& object, Evaluation& evaluation) {
  const auto uplift = object.find("uplift_N");
  const auto components = object.find("components");
  const bool has_components = components != object.end() && components->is_object();
  std::optional<double> uplift_N;
  if (uplift == object.end()) {
    // Component loads alone: the caller turns them into an uplift by the multibody statics.
    if (!has_components) return "the result has neither \"uplift_N\" nor a \"components\" object";
  } else {
    if (auto token = non_finite_token(*uplift))
      return "\"uplift_N\" is not finite (" + *token + ")";
    if (!uplift->is_number()) return "\"uplift_N\" is " + type_name(*uplift) + ", not a number";
    uplift_N = uplift->get<double>();
    if (!std::isfinite(*uplift_N)) return "\"uplift_N\" is not finite";
  }

  for (const auto& [name, value] : object.items()) {
    // The store keeps the point's angle, direction and speed (and its own columns) itself: a
    // pipeline echoing them must not add a second column of the name, nor one without a name.
    if (name == "uplift_N" || name.empty() || (name != "baffle_lift_N" && is_table_column(name)))
      continue;
    if (name == "components") {
      if (value.is_object())
        evaluation.components_json = value.dump();
      else
        add_note(evaluation, "\"components\" is " + type_name(value) + ", not an object: ignored");
      continue;
    }
    if (auto token = non_finite_token(value)) {
      add_note(evaluation, "\"" + name + "\" is not finite (" + *token + "): ignored");
      continue;
    }
    if (!value.is_number()) continue;
    const double number = value.get<double>();
    if (name == "baffle_lift_N")
      evaluation.baffle_lift_N = number;
    else
      evaluation.outputs[name] = number;
  }
  evaluation.uplift_N = uplift_N;
  return {};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string shorten(std::string_view s) {
  constexpr std::size_t kMax = 200;
  return s.size() <= kMax ? std::string(s) : std::string(s.substr(0, kMax)) + "...";
}

// The JSON object that ends `text` over several lines (as Python's json.dump(..., indent=2)
// prints it): the text from a line that opens with '{' to the end, tried from the last such line
// up; none when the last line is not a lone '}' or no such tail parses as an object.
std::optional<json> trailing_multiline_object(std::string_view text) {
  constexpr int kMaxStarts = 64;  // lines tried: a pretty-printed result opens a few lines up
  const std::string_view content = trim(text);
  if (content.size() < 2 || content.back() != '}') return std::nullopt;
  const std::size_t last_newline = content.rfind('\n');
  if (last_newline == std::string_view::npos || trim(content.substr(last_newline)) != "}")
    return std::nullopt;
  std::size_t end = last_newline;
  for (int tried = 0; end > 0 && tried < kMaxStarts;) {
    const std::size_t newline = content.rfind('\n', end - 1);
    const std::size_t begin = newline == std::string_view::npos ? 0 : newline + 1;
    end = newline == std::string_view::npos ? 0 : newline;
    const std::string_view tail = content.substr(begin);
    if (trim(tail).front() != '{') continue;
    ++tried;
    json object = json::parse(mark_non_finite(tail), nullptr, false);
    if (!object.is_discarded() && object.is_object()) return object;
  }
  return std::nullopt;
}

}  // namespace

std::string read_stdout_result(std::string_view text, Evaluation& evaluation) {
  if (const auto object = trailing_multiline_object(text)) return apply(*object, evaluation);
  std::string last_line;
  std::string candidate_error;
  std::size_t end = text.size();
  while (end > 0) {
    const std::size_t newline = text.rfind('\n', end - 1);
    const std::size_t begin = newline == std::string_view::npos ? 0 : newline + 1;
    const std::string_view line = trim(text.substr(begin, end - begin));
    end = newline == std::string_view::npos ? 0 : newline;
    if (line.empty()) continue;
    if (last_line.empty()) last_line = shorten(line);
    if (line.front() != '{' || line.back() != '}') continue;
    try {
      const json object = json::parse(mark_non_finite(line));
      if (object.is_object()) return apply(object, evaluation);
    } catch (const json::exception& e) {
      if (candidate_error.empty())
        candidate_error = "the last line that looks like one ('" + shorten(line) +
                          "') does not parse: " + e.what();
    }
  }
  if (!candidate_error.empty()) return "no JSON object on stdout: " + candidate_error;
  if (last_line.empty()) return "no JSON object on stdout (stdout is empty)";
  return "no JSON object on stdout (last line: '" + last_line + "')";
}

std::string read_file_result(std::string_view text, const std::string& name,
                             Evaluation& evaluation) {
  try {
    const json object = json::parse(mark_non_finite(text));
    if (!object.is_object())
      return "result file '" + name + "' holds " + type_name(object) + ", not a JSON object";
    return apply(object, evaluation);
  } catch (const json::exception& e) {
    return "result file '" + name + "' is not valid JSON: " + e.what();
  }
}

}  // namespace pantopt
