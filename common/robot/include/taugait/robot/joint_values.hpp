// One value per joint of a robot whose joint count is known only at run time (1..kMaxJoints).
// Fixed capacity, so a joint state or command never allocates in the control loop; the size is the
// robot's joint count and indexing past it throws instead of reading a stale slot.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace taugait::robot {

// The most joints a robot may have: the wire's bound (idl/joint.idl JOINT_MAX).
inline constexpr std::size_t kMaxJoints = 32;

template <class T>
class JointValues {
 public:
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  JointValues() = default;
  // `joints` values, each `fill`.
  explicit JointValues(std::size_t joints, T fill = T{}) : size_(checked_size(joints)) {
    std::fill_n(v_.begin(), size_, fill);
  }
  JointValues(std::initializer_list<T> values) : size_(checked_size(values.size())) {
    std::copy(values.begin(), values.end(), v_.begin());
  }
  template <class It>
  JointValues(It first, It last) : size_(checked_size(static_cast<std::size_t>(std::distance(first, last)))) {
    std::copy(first, last, v_.begin());
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t j) { return v_[checked_index(j)]; }
  const T& operator[](std::size_t j) const { return v_[checked_index(j)]; }
  T* begin() { return v_.data(); }
  T* end() { return v_.data() + size_; }
  const T* begin() const { return v_.data(); }
  const T* end() const { return v_.data() + size_; }
  void fill(T value) { std::fill_n(v_.begin(), size_, value); }

  friend bool operator==(const JointValues& a, const JointValues& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }

 private:
  static std::size_t checked_size(std::size_t n) {
    if (n > kMaxJoints)
      throw std::length_error(std::to_string(n) + " joints; a robot has at most " + std::to_string(kMaxJoints));
    return n;
  }
  std::size_t checked_index(std::size_t j) const {
    if (j >= size_) [[unlikely]]
      throw std::out_of_range("joint " + std::to_string(j) + " of a robot with " + std::to_string(size_) + " joints");
    return j;
  }

  std::array<T, kMaxJoints> v_{};
  std::size_t size_ = 0;
};

}  // namespace taugait::robot
