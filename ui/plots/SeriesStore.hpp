#pragma once
// The live plots' memory of the whole run, for any number of float channels sharing one time
// axis. Plain C++, no Qt.
//
// Two tiers, so that a run of any length costs bounded memory per hour: the last
// `fullRateSpanS` (15 min by default: the longest window short of the whole run) at full rate,
// 4 bytes per channel and 8 for the time per sample (21 channels at 330 Hz: 30 kB/s, 27 MB for
// 15 min); older samples folded into buckets of `historyBucketS` (1 s) holding each channel's
// min, max, first and last (21 channels: 1.2 MB per hour). Spikes survive the folding (min/max);
// the full-rate samples of the history are gone (the CSV export gives the full-rate part only).
//
// The full-rate tier also keeps each channel's min/max/first/last per block of 32 samples
// (0.1 s at 330 Hz, 1/8 of the samples' memory) so that a wide window is decimated from the
// blocks, 32 times fewer reads: a block's min and max land in the column of its first sample,
// at most one column early when a block straddles two (only when a column holds >= 4 blocks).
#include <cstddef>
#include <deque>
#include <span>
#include <utility>
#include <vector>

#include "ui/plots/MinMaxDecimator.hpp"

namespace m3::ui {

class SeriesStore {
  public:
    struct Options {
        double fullRateSpanS = 900.0;
        double historyBucketS = 1.0;
    };

    explicit SeriesStore(std::size_t channelCount);
    SeriesStore(std::size_t channelCount, Options options);

    /// Appends one sample of every channel (NaN: no value for that channel, skipped when drawn).
    /// Refused (false, counted) when the time is not after the last one, is not finite, or the
    /// count of values is not the store's: the decimation relies on increasing time.
    bool append(double timeS, std::span<const float> values);

    std::size_t channelCount() const { return channelCount_; }
    bool empty() const { return fullRateSize() == 0 && history_.empty(); }
    /// Full-rate samples held.
    std::size_t fullRateSize() const { return timesS_.size(); }
    std::size_t historyBucketCount() const { return history_.size(); }
    std::size_t rejectedCount() const { return rejected_; }
    /// The earliest and latest times held (history included); 0 when empty.
    double firstTimeS() const;
    double lastTimeS() const;
    /// From here on the samples are at full rate (lastTimeS() when none).
    double fullRateStartS() const;
    const Options& options() const { return options_; }

    /// Channel `channel` over [t0S, t1S] reduced to `columns` pixel columns: the history's
    /// buckets and the full-rate samples alike; nothing for an empty window or no samples.
    std::vector<ColumnExtent> decimate(std::size_t channel, double t0S, double t1S,
                                       int columns) const;

    /// The full-rate samples with t0S <= time <= t1S, as indices [first, second) for
    /// timeAt/valueAt.
    std::pair<std::size_t, std::size_t> fullRateRange(double t0S, double t1S) const;
    double timeAt(std::size_t index) const { return timesS_[index]; }
    float valueAt(std::size_t channel, std::size_t index) const { return values_[channel][index]; }

    void clear();
    /// Bytes held by the samples (deques: about their size; the history: its capacity).
    std::size_t memoryBytes() const;

  private:
    struct Reduced {
        float min;
        float max;
        float first;
        float last;
    };
    struct Bucket {
        long long index;  // floor(time / historyBucketS)
        double firstTimeS;
        double lastTimeS;
    };

    void foldOldest();
    void addToBlock(std::span<const float> values);

    static constexpr std::size_t kBlockSamples = 32;

    std::size_t channelCount_;
    Options options_;
    // Deques: folding the oldest sample frees its memory as it goes (a vector erased at the
    // front keeps its capacity: 4 times the memory measured).
    std::deque<double> timesS_;
    std::vector<std::deque<float>> values_;
    std::size_t base_ = 0;  // samples folded into the history: timesS_[p] is sample base_ + p
    std::vector<std::deque<Reduced>> blocks_;  // per channel, from block blockBase_ on
    std::size_t blockBase_ = 0;
    std::vector<Bucket> history_;
    std::vector<Reduced> historyValues_;  // history_.size() x channelCount_
    std::size_t rejected_ = 0;
};

}  // namespace m3::ui
