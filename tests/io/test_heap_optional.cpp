// HeapOptional<T> against std::optional<T>: the same answers after every
// operation of a long random sequence, and the two ways they differ on
// purpose (a moved-from HeapOptional is empty; copies are deep).
#include "viabot/io/heap_optional.hpp"

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <random>
#include <string>

#include "support/test_seed.hpp"

namespace viabot::io {
namespace {

void expect_same(const HeapOptional<std::string>& h, const std::optional<std::string>& o, int step) {
  ASSERT_EQ(h.has_value(), o.has_value()) << "step " << step;
  ASSERT_EQ(static_cast<bool>(h), static_cast<bool>(o)) << "step " << step;
  if (o) {
    EXPECT_EQ(*h, *o) << "step " << step;
    EXPECT_EQ(h->size(), o->size()) << "step " << step;
    EXPECT_EQ(h.value(), o.value()) << "step " << step;
  } else {
    EXPECT_THROW((void)h.value(), std::bad_optional_access) << "step " << step;
  }
}

// Four slots of each kind, operated on alike: assignment from a value or
// nullopt, copy construction and assignment between slots (self included),
// emplace, reset, and writes through * and ->.
TEST(HeapOptional, AnswersAsStdOptionalOverRandomOperations) {
  std::mt19937 rng(viabot::test_support::test_seed(20261218));
  constexpr int kSlots = 4;
  std::array<HeapOptional<std::string>, kSlots> h;
  std::array<std::optional<std::string>, kSlots> o;
  // Long enough to leave the small-string buffer: the heap's own copies.
  auto word = [&] {
    const auto length = 1 + rng() % 40;
    const auto letter = static_cast<char>('a' + rng() % 26);
    return std::string(length, letter);
  };
  for (int step = 0; step < 20000; ++step) {
    const auto i = rng() % kSlots, j = rng() % kSlots;
    switch (rng() % 8) {
      case 0: {
        const std::string w = word();
        h[i] = w;
        o[i] = w;
        break;
      }
      case 1:
        h[i] = std::nullopt;
        o[i] = std::nullopt;
        break;
      case 2:
        h[i] = h[j];
        o[i] = o[j];
        break;
      case 3: {
        const HeapOptional<std::string> copy(h[j]);
        h[i] = copy;
        o[i] = std::optional<std::string>(o[j]);
        break;
      }
      case 4: {
        const std::string w = word();
        h[i].emplace(w);
        o[i].emplace(w);
        break;
      }
      case 5:
        h[i].reset();
        o[i].reset();
        break;
      case 6:
        if (o[i]) {
          *h[i] += "x";
          *o[i] += "x";
        }
        break;
      default:
        if (o[i]) {
          h[i]->push_back('y');
          o[i]->push_back('y');
        }
    }
    for (int k = 0; k < kSlots; ++k) expect_same(h[static_cast<std::size_t>(k)], o[static_cast<std::size_t>(k)], step);
  }
}

TEST(HeapOptional, CopiesAreDeepAndMovesLeaveTheSourceEmpty) {
  HeapOptional<std::string> a = std::string(30, 'a');
  HeapOptional<std::string> b = a;
  *b += "b";
  EXPECT_EQ(*a, std::string(30, 'a'));  // b's change is not a's
  EXPECT_NE(&*a, &*b);
  HeapOptional<std::string> c = std::move(a);
  EXPECT_FALSE(a.has_value());  // what the header promises of a moved-from one
  EXPECT_EQ(*c, std::string(30, 'a'));
  const HeapOptional<std::string> empty;
  HeapOptional<std::string> d = empty;
  EXPECT_FALSE(d.has_value());
  EXPECT_EQ(sizeof(HeapOptional<std::string>), sizeof(void*));
}

}  // namespace
}  // namespace viabot::io
