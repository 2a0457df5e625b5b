#include "drivers/sim/plant/WindModel.hpp"

#include <algorithm>
#include <cmath>

namespace m3::sim {

namespace {
constexpr double kSigmaRatio[3] = {1.0, 0.8, 0.5};
constexpr double kLengthRatio[3] = {1.0, 1.0 / 3.0, 0.08};
constexpr double kMinTimeScaleSpeedMPerS = 0.5;
constexpr std::size_t kMaxHistorySamples = std::size_t{1} << 18;
}  // namespace

WindModel::WindModel(const WindSettings& settings, double dragAreaM2, std::uint64_t seed,
                     double reachM, double stepS)
    : settings_(settings), defaultAreaM2_(dragAreaM2), normal_(seed) {
    derive();
    for (auto& component : state_)
        for (int j = 0; j < terms_; ++j) component[j] = normal_.next();
    reachM_ = std::max(0.0, reachM);
    historyStepS_ = stepS > 0.0 ? stepS : 1e-3;
    std::size_t capacity = 1;
    if (reachM_ > 0.0) {
        const double longestS = 2.0 * reachM_ / kMinTimeScaleSpeedMPerS;
        capacity = std::min(kMaxHistorySamples,
                            static_cast<std::size_t>(std::ceil(longestS / historyStepS_)) + 2);
    }
    history_.assign(capacity, Vec3::Zero());
    history_[0] = gustUnitsNow();
    head_ = 0;
    filled_ = 1;
    // The past the current places need: as far back as 2 reach / U (when there are gusts).
    if (capacity > 1 && settings_.turbulenceIntensity > 0.0 && settings_.meanSpeedMPerS > 0.0) {
        const double needS =
            2.0 * reachM_ / std::max(settings_.meanSpeedMPerS, kMinTimeScaleSpeedMPerS);
        const std::size_t n =
            std::min(capacity - 1, static_cast<std::size_t>(std::ceil(needS / historyStepS_)) + 1);
        for (std::size_t k = 0; k < n; ++k) step(historyStepS_);
    }
}

void WindModel::setSettings(const WindSettings& settings) {
    settings_ = settings;
    derive();
}

void WindModel::derive() {
    const double azimuth = degToRad(settings_.towardsAzimuthDeg);
    along_ = Vec3(std::cos(azimuth), std::sin(azimuth), 0.0);
    across_ = Vec3(-std::sin(azimuth), std::cos(azimuth), 0.0);
    const double speed = settings_.meanSpeedMPerS;
    const double sigmaU = settings_.turbulenceIntensity * speed;
    for (int k = 0; k < 3; ++k) {
        sigma_[k] = kSigmaRatio[k] * sigmaU;
        timeScaleS_[k] = kLengthRatio[k] * settings_.integralLengthScaleM /
                         std::max(speed, kMinTimeScaleSpeedMPerS);
    }
    if (settings_.gustSpectrum == 1) {
        const GustSpectrumFit& fit = kaimalFit();
        terms_ = kTerms;
        for (int j = 0; j < kTerms; ++j) weight_[j] = std::sqrt(fit.varianceFraction[j]);
    } else {
        terms_ = 1;
        weight_.fill(0.0);
        weight_[0] = 1.0;
    }
    const double area = settings_.dragAreaM2 > 0.0 ? settings_.dragAreaM2 : defaultAreaM2_;
    dragFactor_ = 0.5 * settings_.airDensityKgPerM3 * settings_.dragCoefficient * area;
    cachedDtS_ = -1.0;
}

void WindModel::stepProcesses(double dtS) {
    if (dtS != cachedDtS_) {
        const GustSpectrumFit& fit = kaimalFit();
        for (int c = 0; c < 3; ++c) {
            for (int j = 0; j < terms_; ++j) {
                const double t =
                    terms_ == 1 ? timeScaleS_[c] : fit.timeScaleRatio[j] * timeScaleS_[c];
                decay_[c][j] = std::exp(-dtS / t);
                drive_[c][j] = std::sqrt(std::max(0.0, 1.0 - decay_[c][j] * decay_[c][j]));
            }
        }
        cachedDtS_ = dtS;
    }
    for (int c = 0; c < 3; ++c)
        for (int j = 0; j < terms_; ++j)
            state_[c][j] = decay_[c][j] * state_[c][j] + drive_[c][j] * normal_.next();
}

void WindModel::step(double dtS) {
    stepProcesses(dtS);
    if (history_.size() > 1) {
        head_ = (head_ + 1) % history_.size();
        history_[head_] = gustUnitsNow();
        filled_ = std::min(filled_ + 1, history_.size());
    } else {
        history_[0] = gustUnitsNow();
    }
}

Vec3 WindModel::gustUnitsNow() const {
    Vec3 g = Vec3::Zero();
    for (int c = 0; c < 3; ++c)
        for (int j = 0; j < terms_; ++j) g[c] += weight_[j] * state_[c][j];
    return g;
}

Vec3 WindModel::velocityFromUnits(const Vec3& units) const {
    return meanVelocityMPerS() + sigma_[0] * units[0] * along_ + sigma_[1] * units[1] * across_ +
           sigma_[2] * units[2] * Vec3::UnitZ();
}

Vec3 WindModel::meanVelocityMPerS() const {
    return settings_.meanSpeedMPerS * along_;
}

Vec3 WindModel::velocityMPerS() const {
    return velocityFromUnits(history_[head_]);
}

double WindModel::delayS(const Vec3& pointM) const {
    if (history_.size() <= 1) return 0.0;
    const double distanceM = std::max(0.0, along_.dot(pointM) + reachM_);
    const double delay = distanceM / std::max(settings_.meanSpeedMPerS, kMinTimeScaleSpeedMPerS);
    return std::min(delay, static_cast<double>(filled_ - 1) * historyStepS_);
}

Vec3 WindModel::velocityAtMPerS(const Vec3& pointM) const {
    if (history_.size() <= 1) return velocityMPerS();
    // Linear interpolation between the two samples around the delay.
    const double samples = delayS(pointM) / historyStepS_;
    const auto back = static_cast<std::size_t>(samples);
    const double frac = samples - static_cast<double>(back);
    const std::size_t n = history_.size();
    const std::size_t i0 = (head_ + n - std::min(back, filled_ - 1)) % n;
    const std::size_t i1 = (head_ + n - std::min(back + 1, filled_ - 1)) % n;
    return velocityFromUnits((1.0 - frac) * history_[i0] + frac * history_[i1]);
}

Vec3 WindModel::dragForceN(const Vec3& bodyVelocityMPerS) const {
    const Vec3 relative = velocityMPerS() - bodyVelocityMPerS;
    return dragFactor_ * relative.norm() * relative;
}

Vec3 WindModel::dragForceAtN(const Vec3& pointM, const Vec3& bodyVelocityMPerS) const {
    const Vec3 relative = velocityAtMPerS(pointM) - bodyVelocityMPerS;
    return dragFactor_ * relative.norm() * relative;
}

}  // namespace m3::sim
