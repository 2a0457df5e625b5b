// The plots' store and min/max decimation: a spike of one sample survives any zoom, columns are
// counted right, an empty window gives nothing, time must increase, NaN samples are skipped, and
// the history beyond the full-rate span keeps min and max.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "ui/plots/MinMaxDecimator.hpp"
#include "ui/plots/SeriesStore.hpp"

namespace m3::ui {
namespace {

constexpr double kRateHz = 330.0;

SeriesStore storeWithSine(double durationS, SeriesStore::Options options = {}) {
    SeriesStore store(1, options);
    const auto count = static_cast<int>(durationS * kRateHz);
    for (int i = 0; i < count; ++i) {
        const double timeS = i / kRateHz;
        const std::array<float, 1> value{static_cast<float>(std::sin(timeS))};
        EXPECT_TRUE(store.append(timeS, value));
    }
    return store;
}

float maxOf(const std::vector<ColumnExtent>& columns) {
    float result = -std::numeric_limits<float>::infinity();
    for (const auto& c : columns) {
        result = std::max(result, c.max);
    }
    return result;
}

TEST(MinMaxDecimator, OneSampleSpikeSurvivesEveryWidth) {
    SeriesStore store(1);
    const int count = 330 * 60;
    for (int i = 0; i < count; ++i) {
        const std::array<float, 1> value{i == 12345 ? 1000.0F : 0.0F};
        store.append(i / kRateHz, value);
    }
    for (int width : {1, 7, 100, 640, 1920, 50000}) {
        const auto columns = store.decimate(0, 0.0, 60.0, width);
        EXPECT_FLOAT_EQ(maxOf(columns), 1000.0F) << width;
        int spikes = 0;
        for (const auto& c : columns) {
            if (c.max == 1000.0F) {
                ++spikes;
                // Wide windows read 32-sample blocks: the spike is placed within its block.
                EXPECT_NEAR(c.maxTimeS, 12345 / kRateHz, width < 150 ? 32 / kRateHz : 1e-9);
                EXPECT_FLOAT_EQ(c.min, width < count ? 0.0F : 1000.0F);
            }
        }
        EXPECT_EQ(spikes, 1) << width;
    }
}

TEST(MinMaxDecimator, OneExtentPerColumnInOrderWithFirstAndLast) {
    const SeriesStore store = storeWithSine(20.0);
    const auto columns = store.decimate(0, 10.0, 20.0, 800);
    // 3300 samples over 800 columns: every column has 4 or 5 samples, none is empty.
    ASSERT_EQ(columns.size(), 800U);
    for (std::size_t i = 0; i < columns.size(); ++i) {
        const auto& c = columns[i];
        EXPECT_EQ(c.column, static_cast<int>(i));
        EXPECT_LE(c.firstTimeS, c.lastTimeS);
        EXPECT_LE(c.min, c.first);
        EXPECT_GE(c.max, c.last);
        EXPECT_NEAR(c.first, std::sin(c.firstTimeS), 1e-6);
        EXPECT_NEAR(c.last, std::sin(c.lastTimeS), 1e-6);
        const double columnStartS = 10.0 + static_cast<double>(i) * (10.0 / 800);
        EXPECT_GE(c.firstTimeS, columnStartS - 1e-9);
        EXPECT_LT(c.lastTimeS, columnStartS + 10.0 / 800 + 1e-9);
    }
}

TEST(MinMaxDecimator, MoreColumnsThanSamplesLeavesGapsNotInventions) {
    const SeriesStore store = storeWithSine(1.0);
    const auto columns = store.decimate(0, 0.0, 1.0, 10000);
    EXPECT_EQ(columns.size(), 330U);
    for (std::size_t i = 1; i < columns.size(); ++i) {
        EXPECT_GT(columns[i].column, columns[i - 1].column);
    }
}

TEST(MinMaxDecimator, EmptyWindowsGiveNothing) {
    const SeriesStore store = storeWithSine(5.0);
    EXPECT_TRUE(store.decimate(0, 3.0, 3.0, 100).empty());     // zero duration
    EXPECT_TRUE(store.decimate(0, 4.0, 3.0, 100).empty());     // reversed
    EXPECT_TRUE(store.decimate(0, 10.0, 20.0, 100).empty());   // after the data
    EXPECT_TRUE(store.decimate(0, -10.0, -1.0, 100).empty());  // before
    EXPECT_TRUE(store.decimate(0, 0.0, 5.0, 0).empty());       // no columns
    EXPECT_TRUE(store.decimate(1, 0.0, 5.0, 100).empty());     // no such channel
    EXPECT_TRUE(SeriesStore(3).decimate(0, 0.0, 5.0, 100).empty());
    EXPECT_EQ(store.fullRateRange(10.0, 20.0).first, store.fullRateRange(10.0, 20.0).second);
}

TEST(MinMaxDecimator, BlocksOfAWideWindowKeepEveryColumnsExtremesWithinOneColumn) {
    // Noise of a 60 s window over 40 columns (495 samples each): decimated from the 32-sample
    // blocks, compared with the samples one by one.
    SeriesStore store(1);
    std::uint32_t noise = 12345;
    std::vector<float> samples;
    for (int i = 0; i < 330 * 60; ++i) {
        noise = noise * 1664525U + 1013904223U;
        samples.push_back(static_cast<float>(noise >> 8) / 16777216.0F);
        store.append(i / kRateHz, std::array<float, 1>{samples.back()});
    }
    const int width = 40;
    const auto columns = store.decimate(0, 0.0, store.lastTimeS(), width);
    ASSERT_EQ(columns.size(), static_cast<std::size_t>(width));
    MinMaxDecimator bySample(0.0, store.lastTimeS(), width);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        bySample.add(static_cast<double>(i) / kRateHz, samples[i]);
    }
    ASSERT_EQ(bySample.columns().size(), static_cast<std::size_t>(width));
    // A block's extremes land in the column of its first sample: each column's extremes are
    // shown in it or the column before, and nothing is shown that its own samples or the next
    // column's do not hold.
    const auto& exact = bySample.columns();
    for (std::size_t c = 0; c < columns.size(); ++c) {
        const std::size_t before = c == 0 ? 0 : c - 1;
        const std::size_t after = std::min(c + 1, columns.size() - 1);
        EXPECT_LE(exact[c].max, std::max(columns[c].max, columns[before].max)) << c;
        EXPECT_GE(exact[c].min, std::min(columns[c].min, columns[before].min)) << c;
        EXPECT_LE(columns[c].max, std::max(exact[c].max, exact[after].max)) << c;
        EXPECT_GE(columns[c].min, std::min(exact[c].min, exact[after].min)) << c;
    }
}

TEST(SeriesStore, TimeMustIncrease) {
    SeriesStore store(2);
    const std::array<float, 2> values{1.0F, 2.0F};
    EXPECT_TRUE(store.append(1.0, values));
    EXPECT_FALSE(store.append(1.0, values));  // same time
    EXPECT_FALSE(store.append(0.5, values));  // backwards
    EXPECT_FALSE(store.append(std::numeric_limits<double>::quiet_NaN(), values));
    EXPECT_FALSE(store.append(2.0, std::array<float, 1>{1.0F}));  // wrong channel count
    EXPECT_TRUE(store.append(2.0, values));
    EXPECT_EQ(store.fullRateSize(), 2U);
    EXPECT_EQ(store.rejectedCount(), 4U);
    EXPECT_DOUBLE_EQ(store.firstTimeS(), 1.0);
    EXPECT_DOUBLE_EQ(store.lastTimeS(), 2.0);
}

TEST(SeriesStore, NanSamplesAreSkippedNotDrawnAsZero) {
    SeriesStore store(2);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 100; ++i) {
        // Channel 0 has a value every other sample only; channel 1 never.
        const std::array<float, 2> values{i % 2 == 0 ? 5.0F + static_cast<float>(i) : nan, nan};
        store.append(i * 0.01, values);
    }
    const auto columns = store.decimate(0, 0.0, 1.0, 100);
    EXPECT_EQ(columns.size(), 50U);
    for (const auto& c : columns) {
        EXPECT_FALSE(std::isnan(c.min) || std::isnan(c.max) || std::isnan(c.first) ||
                     std::isnan(c.last));
        EXPECT_GE(c.min, 5.0F);
    }
    EXPECT_TRUE(store.decimate(1, 0.0, 1.0, 100).empty());
    // The full-rate samples still hold the NaN (the CSV says "no value").
    EXPECT_TRUE(std::isnan(store.valueAt(0, 1)));
}

TEST(SeriesStore, HistoryBeyondTheFullRateSpanKeepsMinAndMaxInBoundedMemory) {
    SeriesStore::Options options;
    options.fullRateSpanS = 60.0;
    options.historyBucketS = 1.0;
    SeriesStore store(1, options);
    const int count = static_cast<int>(600 * kRateHz);  // 10 min
    for (int i = 0; i < count; ++i) {
        const std::array<float, 1> value{
            i == 1000 ? -77.0F : (i == 2000 ? 88.0F : (i == count - 5000 ? 99.0F : 1.0F))};
        store.append(i / kRateHz, value);
    }
    EXPECT_NEAR(store.fullRateStartS(), store.lastTimeS() - 60.0, 0.01);
    EXPECT_NEAR(static_cast<double>(store.fullRateSize()), 60.0 * kRateHz, 2.0);
    EXPECT_NEAR(static_cast<double>(store.historyBucketCount()), 540.0, 1.0);
    EXPECT_DOUBLE_EQ(store.firstTimeS(), 0.0);
    // The whole run at 300 columns: the spikes, both in the history, are there.
    const auto whole = store.decimate(0, 0.0, store.lastTimeS(), 300);
    EXPECT_EQ(whole.size(), 300U);
    float lowest = 0.0F;
    for (const auto& c : whole) {
        lowest = std::min(lowest, c.min);
    }
    EXPECT_FLOAT_EQ(lowest, -77.0F);
    EXPECT_FLOAT_EQ(maxOf(whole), 99.0F);
    // The last minute over 10 columns reads the blocks, after the front was erased many times.
    const auto lastMinute = store.decimate(0, store.lastTimeS() - 60.0, store.lastTimeS(), 10);
    EXPECT_EQ(lastMinute.size(), 10U);
    EXPECT_FLOAT_EQ(maxOf(lastMinute), 99.0F);
    for (const auto& c : lastMinute) {
        EXPECT_FLOAT_EQ(c.min, 1.0F);
    }
    // Memory: 60 s at full rate (12 B a sample here: 238 kB, its blocks 10 kB) and 540 buckets
    // (20 kB with the vector's growth), not 10 min (2.4 MB).
    EXPECT_LT(store.memoryBytes(), 300'000U);
}

TEST(SeriesStore, FullRateRangeIsInclusiveOfBothEnds) {
    const SeriesStore store = storeWithSine(10.0);
    const auto [first, last] = store.fullRateRange(1.0, 2.0);
    EXPECT_EQ(first, 330U);
    EXPECT_EQ(last, 661U);  // 330 … 660: 2.0 s is sample 660
    EXPECT_DOUBLE_EQ(store.timeAt(first), 1.0);
}

}  // namespace
}  // namespace m3::ui
