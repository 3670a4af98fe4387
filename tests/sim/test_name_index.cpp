#include "sim/name_index.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "support/test_seed.hpp"

namespace viabot {
namespace {

// The table against std::unordered_map, the map it replaced: random names
// (short ones that share prefixes, as "r12" and "r120" do, and long ones
// that live on the heap), inserted into a vector that grows and so moves
// every string, with lookups of present and absent names after every
// insertion, with and without a reserve() first.
TEST(NameIndex, AgreesWithAnUnorderedMap) {
  std::mt19937_64 rng(viabot::test_support::test_seed(20261218));
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<std::string> names;
    std::unordered_map<std::string, int> reference;
    NameIndex index;
    auto name_of = [&names](int i) -> const std::string& { return names[static_cast<std::size_t>(i)]; };
    const int count = static_cast<int>(rng() % 700);
    if (trial % 3 == 0) index.reserve(static_cast<std::size_t>(count), name_of);
    auto random_name = [&] {
      switch (rng() % 4) {
        case 0: return std::string("r").append(std::to_string(rng() % 1000));
        case 1: return std::string(1, static_cast<char>('a' + rng() % 26));
        case 2:
          return std::string("squad_")
              .append(std::to_string(rng() % 400))
              .append("_wing_with_a_long_name_")
              .append(std::to_string(rng() % 3));
        default: return std::string(rng() % 5, 'x');  // includes ""
      }
    };
    for (int k = 0; k < count; ++k) {
      const std::string name = random_name();
      const int expected = reference.count(name) ? reference.at(name) : -1;
      ASSERT_EQ(index.find(name, name_of), expected) << name;
      if (expected >= 0) continue;  // the simulator refuses a second robot of that name
      names.push_back(name);
      const int i = static_cast<int>(names.size()) - 1;
      reference.emplace(name, i);
      index.insert(i, name_of);
      ASSERT_EQ(index.find(name, name_of), i);
      const std::string probe = random_name();
      ASSERT_EQ(index.find(probe, name_of), reference.count(probe) ? reference.at(probe) : -1) << probe;
    }
    ASSERT_EQ(index.size(), reference.size());
    for (const auto& [name, i] : reference) ASSERT_EQ(index.find(name, name_of), i);
  }
}

TEST(NameIndex, EmptyTableFindsNothing) {
  std::vector<std::string> names;
  auto name_of = [&names](int i) -> const std::string& { return names[static_cast<std::size_t>(i)]; };
  NameIndex index;
  EXPECT_EQ(index.find("r0", name_of), -1);
  EXPECT_EQ(index.find("", name_of), -1);
}

}  // namespace
}  // namespace viabot
