#pragma once
// Bounded multi-producer multi-consumer queue (D. Vyukov's array queue): the control loop, the
// planner worker and the console all push rows; the recorder's thread pops them. A push never
// waits for room: when the queue is full it fails at once (the recorder counts the row as
// dropped). Each cell carries a sequence number that says whether it is free for the producer
// of a given position or filled for the consumer; positions are claimed with one CAS. The
// storage is allocated once, at construction.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <stdexcept>

namespace m3::records {

template <typename T>
class RecordQueue {
  public:
    /// `capacity` must be a power of two, at least 2.
    explicit RecordQueue(std::size_t capacity) : cells_(new Cell[capacity]), mask_(capacity - 1) {
        if (capacity < 2 || (capacity & (capacity - 1)) != 0)
            throw std::invalid_argument("record queue capacity must be a power of two >= 2");
        for (std::size_t i = 0; i < capacity; ++i)
            cells_[i].sequence.store(i, std::memory_order_relaxed);
    }

    RecordQueue(const RecordQueue&) = delete;
    RecordQueue& operator=(const RecordQueue&) = delete;

    /// False when full; never waits for a consumer.
    bool tryPush(const T& value) noexcept {
        std::size_t pos = enqueuePos_.load(std::memory_order_relaxed);
        Cell* cell = nullptr;
        for (;;) {
            cell = &cells_[pos & mask_];
            const std::size_t seq = cell->sequence.load(std::memory_order_acquire);
            const auto dif = static_cast<std::intptr_t>(seq) - static_cast<std::intptr_t>(pos);
            if (dif == 0) {
                if (enqueuePos_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed))
                    break;
            } else if (dif < 0) {
                return false;  // full
            } else {
                pos = enqueuePos_.load(std::memory_order_relaxed);
            }
        }
        cell->value = value;
        cell->sequence.store(pos + 1, std::memory_order_release);
        return true;
    }

    /// False when nothing is ready to take.
    bool tryPop(T& out) noexcept {
        std::size_t pos = dequeuePos_.load(std::memory_order_relaxed);
        Cell* cell = nullptr;
        for (;;) {
            cell = &cells_[pos & mask_];
            const std::size_t seq = cell->sequence.load(std::memory_order_acquire);
            const auto dif = static_cast<std::intptr_t>(seq) - static_cast<std::intptr_t>(pos + 1);
            if (dif == 0) {
                if (dequeuePos_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed))
                    break;
            } else if (dif < 0) {
                return false;  // empty
            } else {
                pos = dequeuePos_.load(std::memory_order_relaxed);
            }
        }
        out = cell->value;
        cell->sequence.store(pos + mask_ + 1, std::memory_order_release);
        return true;
    }

    std::size_t capacity() const { return mask_ + 1; }
    /// Rows pushed so far (every successful push claimed one position).
    std::uint64_t pushed() const { return enqueuePos_.load(std::memory_order_acquire); }
    /// Rows popped so far.
    std::uint64_t popped() const { return dequeuePos_.load(std::memory_order_acquire); }

  private:
    struct Cell {
        std::atomic<std::size_t> sequence{0};
        T value{};
    };
    std::unique_ptr<Cell[]> cells_;
    std::size_t mask_;
    alignas(64) std::atomic<std::size_t> enqueuePos_{0};
    alignas(64) std::atomic<std::size_t> dequeuePos_{0};
};

}  // namespace m3::records
