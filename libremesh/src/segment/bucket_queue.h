// A bucketed min-priority queue over non-negative float costs, for the VSA flooding (paper Section 3).
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

namespace remesh::segment_detail {

/// Costs are ordered by their leading 16 bits (sign, exponent and 7 mantissa bits: to within 1%), in
/// O(1) per push and pop; within a bucket the last pushed comes first. Memory is kept between uses.
template <class Item>
class BucketQueue {
public:
    BucketQueue() : buckets_(kBuckets), words_(kBuckets / 64, 0), summary_(kBuckets / 64 / 64, 0) {}

    bool empty() const { return size_ == 0; }

    void push(float cost, const Item& item)
    {
        const int b = bucket_of(cost);
        buckets_[b].push_back(item);
        words_[b >> 6] |= std::uint64_t{1} << (b & 63);
        summary_[b >> 12] |= std::uint64_t{1} << ((b >> 6) & 63);
        ++size_;
    }

    /// Removes and returns an item of the lowest bucket; the queue must not be empty.
    Item pop()
    {
        int s = 0;
        while (summary_[s] == 0)
            ++s;
        const int w = (s << 6) + std::countr_zero(summary_[s]);
        const int b = (w << 6) + std::countr_zero(words_[w]);
        auto& bucket = buckets_[b];
        const Item item = bucket.back();
        bucket.pop_back();
        --size_;
        if (bucket.empty()) {
            words_[w] &= ~(std::uint64_t{1} << (b & 63));
            if (words_[w] == 0)
                summary_[s] &= ~(std::uint64_t{1} << (w & 63));
        }
        return item;
    }

private:
    static constexpr int kBuckets = 1 << 15;

    static int bucket_of(float cost)
    {
        if (!(cost > 0.0f))
            return 0; // zero, negative zero and NaN go first
        return static_cast<int>(std::bit_cast<std::uint32_t>(cost) >> 16);
    }

    std::vector<std::vector<Item>> buckets_;
    std::vector<std::uint64_t> words_, summary_;
    std::size_t size_ = 0;
};

} // namespace remesh::segment_detail
