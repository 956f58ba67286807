#include "pantopt/core/process/json_result.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>

#include "pantopt/core/evaluation_csv.hpp"

namespace pantopt {
namespace {

using nlohmann::json;

// Non-finite numbers become strings starting with this marker (a control character no pipeline
// writes in a name), so that nlohmann::json, which follows the JSON grammar, accepts them.
constexpr char kNonFinite[] = "\x01non-finite:";

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool is_number_char(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.' ||
         c == 'e' || c == 'E';
}

// The length of the number at text[i] when it is beyond the range of a double (1e400, which the
// JSON grammar allows and a double cannot hold), else 0.
std::size_t overflowing_number_length(std::string_view text, std::size_t i) {
  const char c = text[i];
  if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-')) return 0;
  if (i > 0 && (is_word_char(text[i - 1]) || text[i - 1] == '.')) return 0;
  std::size_t end = i + 1;
  while (end < text.size() && is_number_char(text[end])) ++end;
  const std::string token(text.substr(i, end - i));
  char* parsed_end = nullptr;
  errno = 0;
  const double value = std::strtod(token.c_str(), &parsed_end);
  const bool whole = parsed_end == token.c_str() + token.size();
  return whole && errno == ERANGE && std::isinf(value) ? token.size() : 0;
}

std::string mark_non_finite(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) {
        out += text[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    if (const std::size_t length = overflowing_number_length(text, i)) {
      out += "\"\\u0001non-finite:" + std::string(text.substr(i, length)) + "\"";
      i += length - 1;
      continue;
    }
    bool replaced = false;
    for (std::string_view token : {"-Infinity", "Infinity", "NaN"}) {
      const bool starts = text.compare(i, token.size(), token) == 0;
      const bool bounded_before = i == 0 || !is_word_char(text[i - 1]);
      const bool bounded_after =
          i + token.size() >= text.size() || !is_word_char(text[i + token.size()]);
      if (starts && bounded_before && bounded_after) {
        out += "\"\\u0001non-finite:" + std::string(token) + "\"";
        i += token.size() - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += c;
  }
  return out;
}

// The non-finite token a marked value stands for, if it is one.
std::optional<std::string> non_finite_token(const json& value) {
  if (!value.is_string()) return std::nullopt;
  const std::string& s = value.get_ref<const std::string&>();
  const std::string marker = kNonFinite;
  if (s.compare(0, marker.size(), marker) != 0) return std::nullopt;
  return s.substr(marker.size());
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
    // The store keeps the point's angle, direction and speed (and its own columns) itself; a
    // pipeline echoing them must not add a second column of the name.
    // A member without a name cannot be a column of a table either.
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

}  // namespace

std::string read_stdout_result(std::string_view text, Evaluation& evaluation) {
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
