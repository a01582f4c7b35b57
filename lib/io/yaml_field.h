// Checked access to one field of a YAML document, for the scenario loader:
// every failure becomes a one-line ScenarioError naming the file, the line
// and the field path ("agents[2].start").
#ifndef VIGIL_IO_YAML_FIELD_H_
#define VIGIL_IO_YAML_FIELD_H_

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <vector>

#include "vigil/constraints.h"

namespace vigil::internal {

class YamlField {
 public:
  // `file` must outlive the field and its children.  `fallback` locates
  // messages about a field that is absent (its parent's position).
  YamlField(YAML::Node node, std::string path, const std::string* file,
            YAML::Mark fallback = YAML::Mark::null_mark());

  const std::string& path() const { return path_; }
  // Present, with a value or not: "key:" and "key: null" exist, and every
  // reader below rejects them (the null rule, docs/robustness.md), so that
  // an empty value is never read as an absent field.
  bool exists() const { return node_.IsDefined(); }
  // Present without a value ("key:", "key: null" or "key: ~").
  bool present_but_null() const { return node_.IsDefined() && node_.IsNull(); }

  // Throws ScenarioError: "<file>:<line>:<col>: <path>: <what>".
  [[noreturn]] void Fail(const std::string& what) const;

  // Fails at the child whose key starts `message` ("sigma = -1: ..."), as
  // validators name their field first; at this field otherwise.
  [[noreturn]] void FailAtNamedChild(const std::string& message) const;

  // Mappings.  CheckKeys fails on keys outside `allowed` (with a
  // suggestion for near misses) and on repeated keys.
  void ExpectMap() const;
  void CheckKeys(const std::vector<std::string>& allowed) const;
  void CheckKeys(std::initializer_list<const char*> allowed) const {
    CheckKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
  }
  bool Has(const char* key) const;
  YamlField operator[](const char* key) const;  // may not exist
  YamlField Required(const char* key) const;

  // Sequences.
  void ExpectSequence() const;
  int size() const;
  YamlField operator[](int index) const;

  // Scalars.  Numbers are plain decimal (no leading zeros, octal or hex,
  // not quoted) and within range; strings are well-formed UTF-8.
  double Number() const;          // finite
  double PositiveNumber() const;  // finite and > 0
  double NonNegativeNumber() const;
  int Integer() const;
  bool Boolean() const;
  std::string String() const;  // non-empty, no control characters
  std::string Text() const;    // as String(), newlines and tabs allowed
  // Exactly `dimension` finite numbers.
  Eigen::VectorXd Point(int dimension) const;
  // [first, last] with 0 <= first <= last <= horizon.
  StepWindow Window(int horizon) const;

 private:
  [[noreturn]] void FailAt(const YAML::Mark& mark,
                           const std::string& what) const;
  YamlField Child(YAML::Node node, std::string path) const;
  // Fails unless the field holds an unquoted scalar; `expected` names it.
  void RejectTag() const;
  void ExpectPlainScalar(const char* expected) const;
  std::string CheckedText(bool multiline) const;

  YAML::Node node_;
  YAML::Mark mark_;
  std::string path_;
  const std::string* file_;
};

// "<file>:<line>:<col>: " (or "<file>: " without a mark).
std::string Where(const std::string& file, const YAML::Mark& mark);

}  // namespace vigil::internal

#endif  // VIGIL_IO_YAML_FIELD_H_
