// Writing and reading the named values of SolverState::carry: each part of
// the solver that carries quantities across iterations saves them under its
// own prefix and reads them back.  Integers and flags are stored as doubles
// (exact below 2^53).
#ifndef VIGIL_SOLVER_STATE_CARRY_H_
#define VIGIL_SOLVER_STATE_CARRY_H_

#include <map>
#include <span>
#include <string>
#include <vector>

#include "vigil/solver_state.h"

namespace vigil::internal {

using Carry = std::map<std::string, std::vector<double>>;

class CarryWriter {
 public:
  CarryWriter(Carry* carry, std::string prefix)
      : carry_(*carry), prefix_(std::move(prefix)) {}

  template <class T>
  void Put(const std::string& name, T value) {
    carry_[prefix_ + name] = {static_cast<double>(value)};
  }
  template <class T>
  void PutVector(const std::string& name, std::span<const T> values) {
    carry_[prefix_ + name].assign(values.begin(), values.end());
  }
  template <class T>
  void PutVector(const std::string& name, const std::vector<T>& values) {
    PutVector(name, std::span<const T>(values));
  }

 private:
  Carry& carry_;
  std::string prefix_;
};

// Every Get leaves its target alone and clears ok() when the value is
// missing or of another shape.
class CarryReader {
 public:
  CarryReader(const Carry& carry, std::string prefix)
      : carry_(carry), prefix_(std::move(prefix)) {}

  bool ok() const { return ok_; }
  bool Has(const std::string& name) const {
    return carry_.contains(prefix_ + name);
  }

  template <class T>
  void Get(const std::string& name, T* value) {
    const std::vector<double>* found = Find(name);
    if (found == nullptr || found->size() != 1) return Fail();
    *value = static_cast<T>((*found)[0]);
  }
  // Any length, or exactly `size` values when size >= 0.
  template <class T>
  void GetVector(const std::string& name, std::vector<T>* values,
                 long long size = -1) {
    const std::vector<double>* found = Find(name);
    if (found == nullptr ||
        (size >= 0 && static_cast<long long>(found->size()) != size)) {
      return Fail();
    }
    values->assign(found->begin(), found->end());
  }

 private:
  const std::vector<double>* Find(const std::string& name) const {
    const auto found = carry_.find(prefix_ + name);
    return found == carry_.end() ? nullptr : &found->second;
  }
  void Fail() { ok_ = false; }

  const Carry& carry_;
  std::string prefix_;
  bool ok_ = true;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_STATE_CARRY_H_
