// An open-addressing map from 64-bit keys to small values, for the caches that the curve selection reads at every trial move (paper Section 6.1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace remesh::detail {

/// Keys are spread by a 64-bit finalizer and probed linearly in a power-of-two table at most half full: a lookup
/// reads one slot (key and value side by side) in the common case, where std::unordered_map reads a bucket and a
/// node. Keys are any 64-bit values (0 included); values are copied in and out.
template <class Value>
class KeyMap {
public:
    std::size_t size() const { return size_ + (zero_ ? 1 : 0); }

    /// The value of `key`, or null.
    const Value* find(std::uint64_t key) const
    {
        if (key == kEmpty)
            return zero_ ? &*zero_ : nullptr;
        if (slots_.empty())
            return nullptr;
        for (std::size_t i = spread(key) & mask_;; i = (i + 1) & mask_) {
            const Slot& s = slots_[i];
            if (s.key == key)
                return &s.value;
            if (s.key == kEmpty)
                return nullptr;
        }
    }

    /// Inserts key -> value unless the key is present; returns whether it was inserted.
    bool insert(std::uint64_t key, const Value& value)
    {
        if (key == kEmpty) {
            if (zero_)
                return false;
            zero_ = value;
            return true;
        }
        if (2 * (size_ + 1) > slots_.size())
            grow();
        for (std::size_t i = spread(key) & mask_;; i = (i + 1) & mask_) {
            Slot& s = slots_[i];
            if (s.key == key)
                return false;
            if (s.key == kEmpty) {
                s = {key, value};
                ++size_;
                return true;
            }
        }
    }

    /// Removes every key, keeping the table's capacity.
    void clear()
    {
        for (Slot& s : slots_)
            s.key = kEmpty;
        size_ = 0;
        zero_.reset();
    }

    /// Calls visit(key, value) for every entry.
    template <class Visit>
    void for_each(Visit&& visit) const
    {
        if (zero_)
            visit(kEmpty, *zero_);
        for (const Slot& s : slots_)
            if (s.key != kEmpty)
                visit(s.key, s.value);
    }

private:
    static constexpr std::uint64_t kEmpty = 0;
    struct Slot {
        std::uint64_t key = kEmpty;
        Value value{};
    };

    static std::size_t spread(std::uint64_t x)
    {
        x ^= x >> 30;
        x *= 0xbf58476d1ce4e5b9ULL;
        x ^= x >> 27;
        x *= 0x94d049bb133111ebULL;
        return static_cast<std::size_t>(x ^ (x >> 31));
    }

    void grow()
    {
        std::vector<Slot> old = std::move(slots_);
        slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
        mask_ = slots_.size() - 1;
        size_ = 0;
        for (const Slot& s : old)
            if (s.key != kEmpty)
                insert(s.key, s.value);
    }

    std::vector<Slot> slots_;
    std::size_t mask_ = 0, size_ = 0;
    std::optional<Value> zero_; ///< the value of key 0, which marks empty slots
};

} // namespace remesh::detail
