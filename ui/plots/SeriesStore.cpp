#include "ui/plots/SeriesStore.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace m3::ui {

SeriesStore::SeriesStore(std::size_t channelCount) : SeriesStore(channelCount, Options{}) {}

SeriesStore::SeriesStore(std::size_t channelCount, Options options)
    : channelCount_(channelCount), options_(options), values_(channelCount) {}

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
    while (head_ < timesS_.size() && timesS_[head_] < timeS - options_.fullRateSpanS) {
        foldOldest();
    }
    compact();
    return true;
}

void SeriesStore::foldOldest() {
    const double timeS = timesS_[head_];
    const auto index = static_cast<long long>(std::floor(timeS / options_.historyBucketS));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (history_.empty() || history_.back().index != index) {
        history_.push_back(Bucket{index, timeS, timeS});
        historyValues_.insert(historyValues_.end(), channelCount_, Reduced{nan, nan, nan, nan});
    }
    history_.back().lastTimeS = timeS;
    Reduced* reduced = &historyValues_[(history_.size() - 1) * channelCount_];
    for (std::size_t c = 0; c < channelCount_; ++c) {
        const float value = values_[c][head_];
        if (std::isnan(value)) {
            continue;
        }
        Reduced& r = reduced[c];
        if (std::isnan(r.first)) {
            r = Reduced{value, value, value, value};
        } else {
            r.min = std::min(r.min, value);
            r.max = std::max(r.max, value);
            r.last = value;
        }
    }
    ++head_;
}

void SeriesStore::compact() {
    // Erasing the folded front only once it is as long as what stays keeps append O(1) amortised.
    if (head_ < 4096 || head_ < fullRateSize()) {
        return;
    }
    const auto head = static_cast<std::ptrdiff_t>(head_);
    timesS_.erase(timesS_.begin(), timesS_.begin() + head);
    for (auto& channel : values_) {
        channel.erase(channel.begin(), channel.begin() + head);
    }
    head_ = 0;
}

double SeriesStore::firstTimeS() const {
    if (!history_.empty()) {
        return history_.front().firstTimeS;
    }
    return fullRateSize() > 0 ? timesS_[head_] : 0.0;
}

double SeriesStore::lastTimeS() const {
    if (fullRateSize() > 0) {
        return timesS_.back();
    }
    return history_.empty() ? 0.0 : history_.back().lastTimeS;
}

double SeriesStore::fullRateStartS() const {
    return fullRateSize() > 0 ? timesS_[head_] : lastTimeS();
}

std::pair<std::size_t, std::size_t> SeriesStore::fullRateRange(double t0S, double t1S) const {
    const auto begin = timesS_.begin() + static_cast<std::ptrdiff_t>(head_);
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
    const float* values = values_[channel].data() + head_;
    const double* timesS = timesS_.data() + head_;
    for (std::size_t i = first; i < last; ++i) {
        decimator.add(timesS[i], values[i]);
    }
    return decimator.take();
}

void SeriesStore::clear() {
    timesS_.clear();
    for (auto& channel : values_) {
        channel.clear();
    }
    head_ = 0;
    history_.clear();
    historyValues_.clear();
}

std::size_t SeriesStore::memoryBytes() const {
    std::size_t bytes = timesS_.capacity() * sizeof(double) + history_.capacity() * sizeof(Bucket) +
                        historyValues_.capacity() * sizeof(Reduced);
    for (const auto& channel : values_) {
        bytes += channel.capacity() * sizeof(float);
    }
    return bytes;
}

}  // namespace m3::ui
