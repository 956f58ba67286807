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

// The lines of a text from the last one up (without their '\n').
class LinesFromEnd {
 public:
  explicit LinesFromEnd(std::string_view text) : text_(text), end_(text.size()) {}
  std::optional<std::string_view> previous() {
    if (end_ == 0) return std::nullopt;
    const std::size_t newline = text_.rfind('\n', end_ - 1);
    const std::size_t begin = newline == std::string_view::npos ? 0 : newline + 1;
    const std::string_view line = text_.substr(begin, end_ - begin);
    end_ = newline == std::string_view::npos ? 0 : newline;
    return line;
  }

 private:
  std::string_view text_;
  std::size_t end_;
};

// Leading blanks (spaces, tabs) of a line.
std::size_t indentation(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first == std::string_view::npos ? line.size() : first;
}

// A JSON object that ends stdout over several lines, as Python's json.dump(..., indent=2) and
// nlohmann's dump(2) print one: the closing '}' alone on the last line and the opening '{' alone
// on a line of the same indentation, followed by a member ("...) or the '}'. Openings are tried
// from the end up, at most kMaxOpenings (each parses the text to its end; a log may hold other
// braces, OpenFOAM's dictionaries among them). `error`: why the nearest opening tried did not
// parse, when none did.
struct TrailingObject {
  std::optional<json> object;
  std::string error;
};

TrailingObject trailing_multiline_object(std::string_view text) {
  constexpr int kMaxOpenings = 16;
  TrailingObject result;
  LinesFromEnd lines(text);  // the trailing blank ones skipped; `below` is the line under `line`
  std::optional<std::string_view> closing = lines.previous();
  while (closing && trim(*closing).empty()) closing = lines.previous();
  if (!closing || trim(*closing) != "}") return result;
  const std::size_t closing_indentation = indentation(*closing);
  std::string_view below = *closing;
  int tried = 0;
  for (auto line = lines.previous(); line && tried < kMaxOpenings;
       below = *line, line = lines.previous()) {
    if (trim(*line) != "{" || indentation(*line) != closing_indentation) continue;
    const std::string_view next = trim(below);
    if (next.empty() || (next.front() != '"' && next.front() != '}')) continue;
    ++tried;
    const std::string_view tail = text.substr(static_cast<std::size_t>(line->data() - text.data()));
    try {
      json object = json::parse(mark_non_finite(tail));
      if (object.is_object()) {
        result.object = std::move(object);
        return result;
      }
    } catch (const json::exception& e) {
      if (result.error.empty()) result.error = e.what();
    }
  }
  return result;
}

}  // namespace

std::string read_stdout_result(std::string_view text, Evaluation& evaluation) {
  const TrailingObject trailing = trailing_multiline_object(text);
  if (trailing.object) return apply(*trailing.object, evaluation);
  // An object over several lines ends stdout but does not parse: its one-line members are not
  // the result.
  if (!trailing.error.empty())
    return "no JSON object on stdout: the object over several lines that ends it does not parse: " +
           trailing.error;
  std::string last_line;
  std::string candidate_error;
  LinesFromEnd lines(text);
  while (const auto untrimmed = lines.previous()) {
    const std::string_view line = trim(*untrimmed);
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
