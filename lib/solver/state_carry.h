// Writing and reading the named values of SolverState::carry: each part of
// the solver that carries quantities across iterations saves them under its
// own prefix and reads them back.  Integers and flags are stored as doubles
// (exact below 2^53).
//
// A part lists its carried fields once, in a visit template called with a
// CarryWriter by Save and with a CarryReader by Restore:
//
//   template <class Self, class Visitor>
//   void Part::VisitFields(Self& self, Visitor& v) {
//     v.Field("count", self.count_);
//     v.Field("history", self.history_, self.count_);  // exactly count_
//   }
//
// so that a field is saved exactly when it is restored.
#ifndef VIGIL_SOLVER_STATE_CARRY_H_
#define VIGIL_SOLVER_STATE_CARRY_H_

#include <map>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "vigil/solver_state.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

using Carry = std::map<std::string, std::vector<double>>;

template <class T>
inline constexpr bool kIsVector = false;
template <class T>
inline constexpr bool kIsVector<std::vector<T>> = true;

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

  // The visit's entry: a number, a flag, a vector or a trajectory's
  // positions.  `size` is the reader's (see CarryReader::Field).
  template <class T>
  void Field(const std::string& name, const T& value, long long /*size*/ = -1) {
    if constexpr (std::is_same_v<T, Trajectory>) {
      PutVector(name, value.data());
    } else if constexpr (kIsVector<T>) {
      PutVector(name, value);
    } else {
      Put(name, value);
    }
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

  // The visit's entry (CarryWriter::Field): a vector of any length, or of
  // exactly `size` values when size >= 0; a trajectory keeps its shape and
  // takes positions of exactly that size.
  template <class T>
  void Field(const std::string& name, T& value, long long size = -1) {
    if constexpr (std::is_same_v<T, Trajectory>) {
      GetVector(name, &value.data(),
                static_cast<long long>(value.data().size()));
    } else if constexpr (kIsVector<T>) {
      GetVector(name, &value, size);
    } else {
      Get(name, &value);
    }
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
