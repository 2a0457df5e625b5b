#pragma once
// A fixed-size ring of time-stamped values, newest last: what a simulator needs to deliver
// feedback late (latency, delay faults) without allocating while it runs.
#include <array>
#include <cstddef>

namespace m3::sim {

template <class T, std::size_t Capacity>
class History {
    static_assert(Capacity >= 2);

  public:
    struct Entry {
        double timeS;
        T value;
    };

    void clear() { size_ = 0; }
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    static constexpr std::size_t capacity() { return Capacity; }

    /// Appends; when full the oldest entry is forgotten.
    void push(double timeS, const T& value) {
        const std::size_t slot = (head_ + size_) % Capacity;
        entries_[slot] = {timeS, value};
        if (size_ < Capacity) {
            ++size_;
        } else {
            head_ = (head_ + 1) % Capacity;
        }
    }

    const Entry* newest() const { return size_ == 0 ? nullptr : &at(size_ - 1); }

    /// The newest entry not later than `timeS`; the oldest held when all are later (a delay
    /// longer than the history), nullptr when empty.
    /// Entries must have been pushed in time order (binary search).
    const Entry* latestAtOrBefore(double timeS) const {
        if (size_ == 0) return nullptr;
        if (at(0).timeS > timeS) return &at(0);
        std::size_t lo = 0;  // at(lo).timeS <= timeS
        std::size_t hi = size_;
        while (hi - lo > 1) {
            const std::size_t mid = lo + (hi - lo) / 2;
            if (at(mid).timeS <= timeS) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return &at(lo);
    }

  private:
    const Entry& at(std::size_t k) const { return entries_[(head_ + k) % Capacity]; }

    std::array<Entry, Capacity> entries_{};
    std::size_t head_ = 0;
    std::size_t size_ = 0;
};

}  // namespace m3::sim
