#pragma once
// HeapOptional<T>: std::optional's interface, with the value on the heap.
//
// For the parts of a scenario spec that are large and mostly absent: a
// behavior's sets and a follower's extra profile. Empty, it is one pointer
// (an std::optional<SetSpec> is 200 bytes); a resolved composition is
// copied into every behavior and robot that names it, so a scenario of 10⁴
// robots carried some 70,000 such empty optionals.
//
// Guarantees:
//  - value semantics: a copy copies the value (deep), and copies are
//    independent;
//  - has_value(), operator bool, *, ->, value(), reset(), emplace() and
//    assignment from T or std::nullopt behave as std::optional's;
//  - unlike std::optional, a moved-from HeapOptional is empty, and moving
//    never allocates or throws.
#include <memory>
#include <optional>
#include <utility>

namespace viabot::io {

template <class T>
class HeapOptional {
 public:
  HeapOptional() noexcept = default;
  // Implicit, as std::optional's: `HeapOptional<SetSpec> s = spec;`.
  HeapOptional(std::nullopt_t) noexcept {}
  HeapOptional(const T& value) : value_(std::make_unique<T>(value)) {}
  HeapOptional(T&& value) : value_(std::make_unique<T>(std::move(value))) {}
  HeapOptional(const HeapOptional& other) : value_(other ? std::make_unique<T>(*other) : nullptr) {}
  HeapOptional(HeapOptional&&) noexcept = default;
  ~HeapOptional() = default;

  HeapOptional& operator=(const HeapOptional& other) {
    // The copy is made before the old value goes: safe for self-assignment.
    value_ = other ? std::make_unique<T>(*other) : nullptr;
    return *this;
  }
  HeapOptional& operator=(HeapOptional&&) noexcept = default;
  HeapOptional& operator=(std::nullopt_t) noexcept {
    value_.reset();
    return *this;
  }
  HeapOptional& operator=(const T& value) {
    emplace(value);
    return *this;
  }
  HeapOptional& operator=(T&& value) {
    emplace(std::move(value));
    return *this;
  }

  template <class... Args>
  T& emplace(Args&&... args) {
    value_ = std::make_unique<T>(std::forward<Args>(args)...);
    return *value_;
  }
  void reset() noexcept { value_.reset(); }

  bool has_value() const noexcept { return value_ != nullptr; }
  explicit operator bool() const noexcept { return has_value(); }

  /// The value; undefined when empty, as std::optional's.
  T& operator*() noexcept { return *value_; }
  const T& operator*() const noexcept { return *value_; }
  T* operator->() noexcept { return value_.get(); }
  const T* operator->() const noexcept { return value_.get(); }

  /// The value; throws std::bad_optional_access when empty.
  T& value() {
    if (!value_) throw std::bad_optional_access();
    return *value_;
  }
  const T& value() const {
    if (!value_) throw std::bad_optional_access();
    return *value_;
  }

 private:
  std::unique_ptr<T> value_;
};

}  // namespace viabot::io
