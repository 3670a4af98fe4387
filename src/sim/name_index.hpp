#pragma once
// Name → index for the simulator's robots (internal to the sim layer): an
// open-addressing hash table of indices, the names themselves kept by the
// caller. It replaced an std::unordered_map<std::string, int>, whose node per
// robot held a second copy of the name: 56 bytes per robot on the heap,
// against 4–8 here (one int32 slot per robot at a load factor between 1/4
// and 1/2).
//
// Guarantees:
//   - find() returns the index that insert() was given for an equal name, or
//     −1; insert() of a name already present is refused by the caller's
//     find() first, so every name has one index;
//   - the names are read through `name_of(index)` at every probe and at
//     growth, so the caller may move the strings (a growing vector of
//     records does) as long as index i keeps naming the same string;
//   - find() allocates nothing; insert() allocates only when the table
//     grows, which doubles it (amortised O(1)); reserve(n) grows it once for
//     n names.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

namespace viabot {

class NameIndex {
 public:
  /// Room for `names` names without growing.
  template <class NameOf>
  void reserve(std::size_t names, NameOf name_of) {
    if (2 * names > slots_.size()) rehash(capacity_for(names), name_of);
  }

  /// The index stored for `name`, or −1.
  template <class NameOf>
  int find(std::string_view name, NameOf name_of) const {
    if (slots_.empty()) return -1;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t k = hash(name) & mask;; k = (k + 1) & mask) {
      const std::int32_t i = slots_[k];
      if (i < 0) return -1;
      if (name_of(i) == name) return i;
    }
  }

  /// Stores `index` under name_of(index), which find() must not hold yet.
  template <class NameOf>
  void insert(int index, NameOf name_of) {
    if (2 * (count_ + 1) > slots_.size()) rehash(capacity_for(count_ + 1), name_of);
    place(index, name_of);
    ++count_;
  }

  std::size_t size() const { return count_; }

 private:
  static std::size_t hash(std::string_view name) { return std::hash<std::string_view>{}(name); }
  // The smallest power of two ≥ 2·names (and ≥ 16): load factor ≤ 1/2, so a
  // probe ends at an empty slot after about 1.5–2.5 looks on average.
  static std::size_t capacity_for(std::size_t names) {
    std::size_t c = 16;
    while (c < 2 * names) c *= 2;
    return c;
  }
  template <class NameOf>
  void place(int index, NameOf name_of) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t k = hash(name_of(index)) & mask;
    while (slots_[k] >= 0) k = (k + 1) & mask;
    slots_[k] = static_cast<std::int32_t>(index);
  }
  template <class NameOf>
  void rehash(std::size_t capacity, NameOf name_of) {
    std::vector<std::int32_t> old(capacity, -1);
    old.swap(slots_);
    for (const std::int32_t i : old) {
      if (i >= 0) place(i, name_of);
    }
  }

  std::vector<std::int32_t> slots_;  // robot indices, −1 for an empty slot
  std::size_t count_ = 0;
};

}  // namespace viabot
