#include "ui/plots/SeriesStore.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace m3::ui {

SeriesStore::SeriesStore(std::size_t channelCount) : SeriesStore(channelCount, Options{}) {}

SeriesStore::SeriesStore(std::size_t channelCount, Options options)
    : channelCount_(channelCount),
      options_(options),
      values_(channelCount),
      blocks_(channelCount) {}

bool SeriesStore::append(double timeS, std::span<const float> values) {
    if (!std::isfinite(timeS) || values.size() != channelCount_ ||
        (!empty() && timeS <= lastTimeS())) {
        ++rejected_;
        return false;
    }
    timesS_.push_back(timeS);
    for (std::size_t c = 0; c < channelCount_; ++c) {
        values_[c].push_back(values[c]);
    }
    addToBlock(values);
    while (!timesS_.empty() && timesS_.front() < timeS - options_.fullRateSpanS) {
        foldOldest();
    }
    // Blocks wholly before the first sample kept are dropped.
    for (; blockBase_ < base_ / kBlockSamples; ++blockBase_) {
        for (auto& blocks : blocks_) {
            blocks.pop_front();
        }
    }
    return true;
}

namespace {

void widen(float value, auto& reduced) {
    if (std::isnan(value)) {
        return;
    }
    if (std::isnan(reduced.first)) {
        reduced = {value, value, value, value};
    } else {
        reduced.min = std::min(reduced.min, value);
        reduced.max = std::max(reduced.max, value);
        reduced.last = value;
    }
}

}  // namespace

void SeriesStore::addToBlock(std::span<const float> values) {
    const std::size_t sample = base_ + timesS_.size() - 1;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t c = 0; c < channelCount_; ++c) {
        if (sample % kBlockSamples == 0) {
            blocks_[c].push_back(Reduced{nan, nan, nan, nan});
        }
        widen(values[c], blocks_[c].back());
    }
}

void SeriesStore::foldOldest() {
    const double timeS = timesS_.front();
    const auto index = static_cast<long long>(std::floor(timeS / options_.historyBucketS));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (history_.empty() || history_.back().index != index) {
        history_.push_back(Bucket{index, timeS, timeS});
        historyValues_.insert(historyValues_.end(), channelCount_, Reduced{nan, nan, nan, nan});
    }
    history_.back().lastTimeS = timeS;
    Reduced* reduced = &historyValues_[(history_.size() - 1) * channelCount_];
    for (std::size_t c = 0; c < channelCount_; ++c) {
        widen(values_[c].front(), reduced[c]);
        values_[c].pop_front();
    }
    timesS_.pop_front();
    ++base_;
}

double SeriesStore::firstTimeS() const {
    if (!history_.empty()) {
        return history_.front().firstTimeS;
    }
    return timesS_.empty() ? 0.0 : timesS_.front();
}

double SeriesStore::lastTimeS() const {
    if (fullRateSize() > 0) {
        return timesS_.back();
    }
    return history_.empty() ? 0.0 : history_.back().lastTimeS;
}

double SeriesStore::fullRateStartS() const {
    return timesS_.empty() ? lastTimeS() : timesS_.front();
}

std::pair<std::size_t, std::size_t> SeriesStore::fullRateRange(double t0S, double t1S) const {
    const auto begin = timesS_.begin();
    const auto first = std::lower_bound(begin, timesS_.end(), t0S);
    const auto last = std::upper_bound(first, timesS_.end(), t1S);
    return {static_cast<std::size_t>(first - begin), static_cast<std::size_t>(last - begin)};
}

std::vector<ColumnExtent> SeriesStore::decimate(std::size_t channel, double t0S, double t1S,
                                                int columns) const {
    MinMaxDecimator decimator(t0S, t1S, columns);
    if (channel >= channelCount_ || t1S <= t0S || columns <= 0) {
        return {};
    }
    const auto bucketAfter = std::lower_bound(
        history_.begin(), history_.end(), t0S,
        [](const Bucket& bucket, double timeS) { return bucket.lastTimeS < timeS; });
    for (auto bucket = bucketAfter; bucket != history_.end() && bucket->firstTimeS <= t1S;
         ++bucket) {
        const auto b = static_cast<std::size_t>(bucket - history_.begin());
        const Reduced& r = historyValues_[b * channelCount_ + channel];
        decimator.addReduced(bucket->firstTimeS, bucket->lastTimeS, r.min, r.max, r.first, r.last);
    }
    const auto [first, last] = fullRateRange(t0S, t1S);
    // Deque iterators step cheaply; indexing a deque costs a division at every read.
    std::size_t p = first;  // sample number base_ + p
    auto timeS = timesS_.begin() + static_cast<std::ptrdiff_t>(p);
    auto value = values_[channel].begin() + static_cast<std::ptrdiff_t>(p);
    const bool useBlocks = (last - first) >= 4 * kBlockSamples * static_cast<std::size_t>(columns);
    if (useBlocks) {
        for (; (base_ + p) % kBlockSamples != 0; ++p, ++timeS, ++value) {
            decimator.add(*timeS, *value);
        }
        auto block = blocks_[channel].begin() +
                     static_cast<std::ptrdiff_t>((base_ + p) / kBlockSamples - blockBase_);
        constexpr auto kStep = static_cast<std::ptrdiff_t>(kBlockSamples);
        for (; p + kBlockSamples <= last; p += kBlockSamples, ++block) {
            decimator.addReduced(*timeS, *(timeS + (kStep - 1)), block->min, block->max,
                                 block->first, block->last);
            timeS += kStep;
            value += kStep;
        }
    }
    for (; p < last; ++p, ++timeS, ++value) {
        decimator.add(*timeS, *value);
    }
    return decimator.take();
}

void SeriesStore::clear() {
    timesS_.clear();
    for (auto& channel : values_) {
        channel.clear();
    }
    base_ = 0;
    for (auto& blocks : blocks_) {
        blocks.clear();
    }
    blockBase_ = 0;
    history_.clear();
    historyValues_.clear();
}

std::size_t SeriesStore::memoryBytes() const {
    return timesS_.size() * sizeof(double) + channelCount_ * timesS_.size() * sizeof(float) +
           channelCount_ * (blocks_.empty() ? 0 : blocks_[0].size()) * sizeof(Reduced) +
           history_.capacity() * sizeof(Bucket) + historyValues_.capacity() * sizeof(Reduced);
}

}  // namespace m3::ui
