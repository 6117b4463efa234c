// Tests of the open-addressing map behind the caches of the curve selection (paper Section 6.1): the same answers as a std::map.
#include "core/key_map.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace remesh::detail {
namespace {

TEST(KeyMap, AnswersAsAnOrderedMapDoesThroughGrowthAndClear)
{
    // Random keys, many of them repeated and among them 0 (the key that marks empty slots) and keys that differ
    // in their high bits only; a std::map is the reference for find, insert, size and for_each.
    std::mt19937_64 rng(7);
    KeyMap<int> map;
    std::map<std::uint64_t, int> reference;
    for (int round = 0; round < 2; ++round) {
        for (int i = 0; i < 5000; ++i) {
            std::uint64_t key = rng() % 3000;
            if (i % 7 == 0)
                key <<= 40; // equal low bits
            const int value = static_cast<int>(rng() % 1000);
            EXPECT_EQ(map.insert(key, value), reference.emplace(key, value).second) << key;
        }
        EXPECT_EQ(map.size(), reference.size());
        for (std::uint64_t key = 0; key < 3500; ++key) {
            const int* found = map.find(key);
            const auto it = reference.find(key);
            ASSERT_EQ(found != nullptr, it != reference.end()) << key;
            if (found)
                EXPECT_EQ(*found, it->second) << key;
        }
        std::map<std::uint64_t, int> visited;
        map.for_each([&](std::uint64_t key, int value) { EXPECT_TRUE(visited.emplace(key, value).second) << key; });
        EXPECT_EQ(visited, reference);
        map.clear();
        reference.clear();
        EXPECT_EQ(map.size(), 0u);
        EXPECT_EQ(map.find(0), nullptr);
    }
}

} // namespace
} // namespace remesh::detail
