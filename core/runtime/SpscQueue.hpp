#pragma once
// Lock-free single-producer/single-consumer ring buffer of fixed capacity: no allocation after
// construction, no blocking on either side. One thread may push, one other thread may pop/peek.
// Head and tail are monotone counters (slot = counter % Capacity); the producer publishes a
// slot with a release store of the tail, the consumer frees it with a release store of the head,
// and each side reads the other's counter with acquire. Each side caches the other's counter to
// touch the shared cache line only when the cached value says full/empty.
#include <array>
#include <atomic>
#include <cstddef>
#include <type_traits>

namespace m3 {

template <typename T, std::size_t Capacity>
class SpscQueue {
    static_assert(Capacity >= 1, "SpscQueue needs at least one slot");
    static_assert(std::is_default_constructible_v<T> && std::is_copy_assignable_v<T>,
                  "slots are preallocated and assigned");

  public:
    static constexpr std::size_t capacity() { return Capacity; }

    /// Producer only. False (and nothing stored) when full.
    bool tryPush(const T& value) {
        const std::size_t tail = tail_.load(std::memory_order_relaxed);
        if (tail - headCache_ == Capacity) {
            headCache_ = head_.load(std::memory_order_acquire);
            if (tail - headCache_ == Capacity) return false;
        }
        slots_[tail % Capacity] = value;
        tail_.store(tail + 1, std::memory_order_release);
        return true;
    }

    /// Consumer only. The oldest element, or nullptr when empty; valid until pop().
    const T* front() {
        const std::size_t head = head_.load(std::memory_order_relaxed);
        if (head == tailCache_) {
            tailCache_ = tail_.load(std::memory_order_acquire);
            if (head == tailCache_) return nullptr;
        }
        return &slots_[head % Capacity];
    }

    /// Consumer only: drops the element front() returned (no-op when empty).
    void pop() {
        if (!front()) return;
        head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    }

    /// Consumer only. False when empty.
    bool tryPop(T& out) {
        const T* oldest = front();
        if (!oldest) return false;
        out = *oldest;
        head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
        return true;
    }

    /// Either side; exact only when the other side is idle.
    std::size_t sizeApprox() const {
        const std::size_t head = head_.load(std::memory_order_acquire);
        const std::size_t tail = tail_.load(std::memory_order_acquire);
        return tail >= head ? tail - head : 0;
    }
    bool emptyApprox() const { return sizeApprox() == 0; }

  private:
    static constexpr std::size_t kLine = 64;  // keep the two sides off each other's cache line
    alignas(kLine) std::atomic<std::size_t> head_{0};  ///< next slot to pop (consumer writes)
    std::size_t tailCache_ = 0;                        ///< consumer's copy of tail_
    alignas(kLine) std::atomic<std::size_t> tail_{0};  ///< next slot to fill (producer writes)
    std::size_t headCache_ = 0;                        ///< producer's copy of head_
    alignas(kLine) std::array<T, Capacity> slots_{};
};

}  // namespace m3
