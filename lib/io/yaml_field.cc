#include "io/yaml_field.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "io/printable_text.h"
#include "vigil/scenario.h"

namespace vigil::internal {
namespace {

// Edit distance, for "did you mean" suggestions on misspelt keys.
int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string TypeName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return (node.Tag() == "!" ? "the quoted string '" : "'") +
             Excerpt(node.Scalar()) + "'";
    case YAML::NodeType::Null:
      return "no value (null)";
    default:
      return "nothing";
  }
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// Digits from text[*i]; false when a multi-digit run starts with 0.
bool Digits(const std::string& text, size_t* i, size_t* count) {
  const size_t first = *i;
  while (*i < text.size() && IsDigit(text[*i])) ++*i;
  *count = *i - first;
  return !(*count > 1 && text[first] == '0');
}

// Plain decimal, as JSON writes numbers: an optional sign, an integer part
// without leading zeros (YAML 1.1 readers take 010 as octal 8), an
// optional fraction and exponent.  No hex, octal, underscores or sexagesimal.
bool IsDecimalNumber(const std::string& text, bool integer) {
  size_t i = text.empty() || (text[0] != '-' && text[0] != '+') ? 0 : 1;
  size_t whole = 0, fraction = 0, exponent = 0;
  if (!Digits(text, &i, &whole)) return false;
  if (!integer && i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && IsDigit(text[i])) ++i, ++fraction;
  }
  if (whole + fraction == 0) return false;
  if (!integer && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    while (i < text.size() && IsDigit(text[i])) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == text.size();
}

// Starts like a number (a digit after an optional sign or point): the
// message then says which numbers are read.
bool LooksNumeric(const std::string& text) {
  size_t i = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (i < text.size() && text[i] == '.') ++i;
  return i < text.size() && IsDigit(text[i]);
}

bool IsYamlNonFinite(std::string text) {
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) text.erase(0, 1);
  for (const char* word : {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"}) {
    if (text == word) return true;
  }
  return false;
}

// from_chars takes no leading '+'.
const char* NumberStart(const std::string& text) {
  return text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
}

}  // namespace

std::string Where(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file + ": ";
  return file + ":" + std::to_string(mark.line + 1) + ":" +
         std::to_string(mark.column + 1) + ": ";
}

YamlField::YamlField(YAML::Node node, std::string path, const std::string* file,
                     YAML::Mark fallback)
    : node_(std::move(node)),
      mark_(fallback),
      path_(std::move(path)),
      file_(file) {
  if (node_.IsDefined()) {
    const YAML::Mark own = node_.Mark();
    if (!own.is_null()) mark_ = own;
  }
}

YamlField YamlField::Child(YAML::Node node, std::string path) const {
  return YamlField(std::move(node), std::move(path), file_, mark_);
}

void YamlField::FailAt(const YAML::Mark& mark, const std::string& what) const {
  const std::string field = path_.empty() ? "" : path_ + ": ";
  throw ScenarioError(ScenarioError::Kind::kBadData,
                      PrintableText(Where(*file_, mark) + field + what));
}

void YamlField::Fail(const std::string& what) const { FailAt(mark_, what); }

void YamlField::FailAtNamedChild(const std::string& message) const {
  if (exists() && node_.IsMap()) {
    for (const auto& entry : node_) {
      const std::string key = entry.first.Scalar();
      if (message.size() > key.size() && message.rfind(key, 0) == 0 &&
          (message[key.size()] == ' ' || message[key.size()] == ':')) {
        (*this)[key.c_str()].Fail(message);
      }
    }
  }
  Fail(message);
}

// yaml-cpp gives an untagged node the tag "?" (plain) or "!" (quoted or
// flow); anything else was written as a tag, which the format does not
// have: `!!str 5` would otherwise be read as the number 5.
void YamlField::RejectTag() const {
  const std::string& tag = node_.Tag();
  if (tag != "?" && tag != "!") {
    Fail("tags are not part of the format, got the tag '" + tag + "'");
  }
}

void YamlField::ExpectMap() const {
  if (!exists()) Fail("missing (expected a mapping)");
  RejectTag();
  if (!node_.IsMap()) Fail("expected a mapping, got " + TypeName(node_));
}

void YamlField::CheckKeys(const std::vector<std::string>& allowed) const {
  ExpectMap();
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    const std::string where = path_.empty() ? key : path_ + "." + key;
    const YamlField key_field(entry.first, where, file_, mark_);
    if (!seen.insert(key).second) key_field.Fail("key given twice");
    bool known = false;
    std::string suggestion;
    int best = 3;  // suggest only near misses
    for (const std::string& name : allowed) {
      if (key == name) known = true;
      const int distance = EditDistance(key, name);
      if (distance < best) best = distance, suggestion = name;
    }
    if (known) continue;
    key_field.Fail(
        "unknown key" +
        (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
        "; expected one of: " + Joined(allowed));
  }
}

bool YamlField::Has(const char* key) const { return (*this)[key].exists(); }

YamlField YamlField::operator[](const char* key) const {
  const std::string path = path_.empty() ? key : path_ + "." + key;
  // An absent key: an undefined node (YAML::Node() would be a null one).
  if (!node_.IsDefined() || !node_.IsMap()) {
    return Child(YAML::Node(YAML::NodeType::Undefined), path);
  }
  return Child(node_[key], path);
}

YamlField YamlField::Required(const char* key) const {
  YamlField child = (*this)[key];
  if (!child.exists()) child.Fail("missing (required)");
  return child;
}

void YamlField::ExpectSequence() const {
  if (!exists()) Fail("missing (expected a list)");
  RejectTag();
  if (!node_.IsSequence()) Fail("expected a list, got " + TypeName(node_));
}

void YamlField::ExpectPlainScalar(const char* expected) const {
  if (!exists()) Fail(std::string("missing (expected ") + expected + ")");
  RejectTag();
  if (!node_.IsScalar() || node_.Tag() == "!") {
    Fail(std::string("expected ") + expected + ", got " + TypeName(node_));
  }
}

int YamlField::size() const {
  ExpectSequence();
  return static_cast<int>(node_.size());
}

YamlField YamlField::operator[](int index) const {
  ExpectSequence();
  return Child(node_[static_cast<size_t>(index)],
               path_ + "[" + std::to_string(index) + "]");
}

double YamlField::Number() const {
  ExpectPlainScalar("a number");
  const std::string& text = node_.Scalar();
  if (IsYamlNonFinite(text)) {
    Fail("expected a finite number, got " + TypeName(node_));
  }
  if (!IsDecimalNumber(text, false)) {
    Fail(std::string(LooksNumeric(text) ? "expected a plain decimal number (no "
                                          "leading zeros, hex or octal)"
                                        : "expected a number") +
         ", got " + TypeName(node_));
  }
  double value = 0.0;
  const auto [end, error] =
      std::from_chars(NumberStart(text), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value)) {
    Fail("expected a finite number within the range of a double, got " +
         TypeName(node_));
  }
  return value;
}

double YamlField::PositiveNumber() const {
  const double value = Number();
  if (!(value > 0.0)) Fail("expected a number > 0, got " + TypeName(node_));
  return value;
}

double YamlField::NonNegativeNumber() const {
  const double value = Number();
  if (value < 0.0) Fail("expected a number >= 0, got " + TypeName(node_));
  return value;
}

int YamlField::Integer() const {
  ExpectPlainScalar("an integer");
  const std::string& text = node_.Scalar();
  if (!IsDecimalNumber(text, true)) {
    Fail(std::string(LooksNumeric(text)
                         ? "expected a plain decimal integer (no "
                           "leading zeros, hex or octal)"
                         : "expected an integer") +
         ", got " + TypeName(node_));
  }
  int value = 0;
  const auto [end, error] =
      std::from_chars(NumberStart(text), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    Fail("expected an integer from " +
         std::to_string(std::numeric_limits<int>::min()) + " to " +
         std::to_string(std::numeric_limits<int>::max()) + ", got " +
         TypeName(node_));
  }
  return value;
}

bool YamlField::Boolean() const {
  ExpectPlainScalar("true or false");
  bool value = false;
  if (!YAML::convert<bool>::decode(node_, value)) {
    Fail("expected true or false, got " + TypeName(node_));
  }
  return value;
}

std::string YamlField::CheckedText(bool multiline) const {
  if (!exists() || !node_.IsScalar() || node_.Scalar().empty()) {
    Fail("expected a non-empty string, got " +
         (exists() ? TypeName(node_) : "nothing"));
  }
  RejectTag();
  const std::string& text = node_.Scalar();
  if (!IsWellFormedUtf8(text)) {
    Fail("expected UTF-8 text, got malformed bytes in " + TypeName(node_));
  }
  if (HasControlCharacters(text, multiline)) {
    Fail(std::string("control characters are not allowed") +
         (multiline ? " (except newline and tab)" : "") + ", got " +
         TypeName(node_));
  }
  const size_t limit = multiline ? kMaxTextBytes : kMaxNameBytes;
  if (text.size() > limit) {
    Fail("expected at most " + std::to_string(limit) + " bytes, got " +
         std::to_string(text.size()));
  }
  return text;
}

std::string YamlField::String() const { return CheckedText(false); }
std::string YamlField::Text() const { return CheckedText(true); }

Eigen::VectorXd YamlField::Point(int dimension) const {
  ExpectSequence();
  if (size() != dimension) {
    Fail("expected " + std::to_string(dimension) + " numbers, got " +
         std::to_string(size()));
  }
  Eigen::VectorXd p(dimension);
  for (int i = 0; i < dimension; ++i) p[i] = (*this)[i].Number();
  return p;
}

StepWindow YamlField::Window(int horizon) const {
  ExpectSequence();
  if (size() != 2) {
    Fail("expected [first, last] steps, got " + std::to_string(size()) +
         " values");
  }
  const StepWindow window{(*this)[0].Integer(), (*this)[1].Integer()};
  if (window.first < 0 || window.last > horizon || window.first > window.last) {
    Fail("window [" + std::to_string(window.first) + ", " +
         std::to_string(window.last) +
         "] must satisfy 0 <= first <= last <= horizon (" +
         std::to_string(horizon) + ")");
  }
  return window;
}

}  // namespace vigil::internal
