#include "drivers/sim/plant/WindModel.hpp"

#include <algorithm>
#include <cmath>

namespace m3::sim {

namespace {
constexpr double kSigmaRatio[3] = {1.0, 0.8, 0.5};
constexpr double kLengthRatio[3] = {1.0, 1.0 / 3.0, 0.08};
constexpr double kMinTimeScaleSpeedMPerS = 0.5;
}  // namespace

WindModel::WindModel(const WindSettings& settings, double dragAreaM2, std::uint64_t seed)
    : settings_(settings), defaultAreaM2_(dragAreaM2), normal_(seed) {
    derive();
    for (double& g : gustUnit_) g = normal_.next();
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
    const double area = settings_.dragAreaM2 > 0.0 ? settings_.dragAreaM2 : defaultAreaM2_;
    dragFactor_ = 0.5 * settings_.airDensityKgPerM3 * settings_.dragCoefficient * area;
    cachedDtS_ = -1.0;
}

void WindModel::step(double dtS) {
    if (dtS != cachedDtS_) {
        for (int k = 0; k < 3; ++k) {
            decay_[k] = std::exp(-dtS / timeScaleS_[k]);
            drive_[k] = std::sqrt(std::max(0.0, 1.0 - decay_[k] * decay_[k]));
        }
        cachedDtS_ = dtS;
    }
    for (int k = 0; k < 3; ++k)
        gustUnit_[k] = decay_[k] * gustUnit_[k] + drive_[k] * normal_.next();
}

Vec3 WindModel::meanVelocityMPerS() const {
    return settings_.meanSpeedMPerS * along_;
}

Vec3 WindModel::velocityMPerS() const {
    return meanVelocityMPerS() + sigma_[0] * gustUnit_[0] * along_ +
           sigma_[1] * gustUnit_[1] * across_ + sigma_[2] * gustUnit_[2] * Vec3::UnitZ();
}

Vec3 WindModel::dragForceN(const Vec3& bodyVelocityMPerS) const {
    const Vec3 relative = velocityMPerS() - bodyVelocityMPerS;
    return dragFactor_ * relative.norm() * relative;
}

}  // namespace m3::sim
