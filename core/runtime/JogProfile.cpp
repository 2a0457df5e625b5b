#include "core/runtime/JogProfile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace m3 {

namespace {
// Peak speed and acceleration of the quintic s(u) = 10u^3 - 15u^4 + 6u^5 over unit distance
// and time (as PositioningMove).
constexpr double kPeakSpeed = 1.875;
constexpr double kPeakAccel = 5.773502691896258;
}  // namespace

void JogProfile::clear() {
    *this = JogProfile();
}

void JogProfile::startIncrement(double distanceM, double maxSpeedMPerS, double maxAccelMPerS2,
                                double startS) {
    clear();
    const double d = std::abs(distanceM);
    durationS_ = std::max(
        {kPeakSpeed * d / maxSpeedMPerS, std::sqrt(kPeakAccel * d / maxAccelMPerS2), 1e-3});
    incremental_ = true;
    distanceM_ = distanceM;
    accelMPerS2_ = maxAccelMPerS2;
    startS_ = timeS_ = startS;
    active_ = std::isfinite(durationS_) && std::isfinite(distanceM);
}

void JogProfile::startContinuous(int direction, double speedMPerS, double accelMPerS2, double loM,
                                 double hiM, double startS) {
    clear();
    direction_ = direction >= 0 ? 1 : -1;
    speedMPerS_ = speedMPerS;
    accelMPerS2_ = accelMPerS2;
    loM_ = std::min(loM, 0.0);
    hiM_ = std::max(hiM, 0.0);
    startS_ = timeS_ = startS;
    active_ = true;
}

void JogProfile::stop() {
    if (!active_ || stopping_) return;
    if (incremental_) {
        // From here on a continuous ramp-down from the increment's present speed.
        incremental_ = false;
        direction_ = velocityMPerS_ >= 0.0 ? 1 : -1;
        speedMPerS_ = std::abs(velocityMPerS_);
        loM_ = -std::numeric_limits<double>::infinity();
        hiM_ = std::numeric_limits<double>::infinity();
    }
    stopping_ = true;
}

void JogProfile::update(double timeS) {
    if (!active_) return;
    const double dt = std::max(0.0, timeS - timeS_);
    timeS_ = std::max(timeS_, timeS);
    if (incremental_) {
        const double u = std::clamp((timeS_ - startS_) / durationS_, 0.0, 1.0);
        const double s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
        const double ds = 30.0 * u * u * (1.0 - u) * (1.0 - u);
        positionM_ = s * distanceM_;
        velocityMPerS_ = ds * distanceM_ / durationS_;
        if (u >= 1.0) {
            positionM_ = distanceM_;
            velocityMPerS_ = 0.0;
            active_ = false;
        }
        return;
    }
    if (dt <= 0.0) return;
    // Speed along the direction of travel (>= 0: a continuous jog never reverses).
    const double speed = std::abs(velocityMPerS_);
    const double room = direction_ > 0 ? hiM_ - positionM_ : positionM_ - loM_;
    // The fastest speed at the end of this step from which the room left after it still
    // suffices to brake at the limit: room - (speed + next) dt / 2 >= next^2 / 2a.
    const double a = accelMPerS2_;
    const double left = room - 0.5 * speed * dt;
    const double brake =
        left > 0.0 ? -0.5 * a * dt + std::sqrt(0.25 * a * a * dt * dt + 2.0 * a * left) : 0.0;
    double next = stopping_ ? std::max(0.0, speed - accelMPerS2_ * dt)
                            : std::min(speed + accelMPerS2_ * dt, speedMPerS_);
    if (!stopping_ && speed > speedMPerS_) next = std::max(speedMPerS_, speed - accelMPerS2_ * dt);
    next = std::min(next, brake);
    double step = 0.5 * (speed + next) * dt;
    if (step >= room) {
        step = std::max(0.0, room);
        next = 0.0;
        atLimit_ = true;
    }
    positionM_ += direction_ * step;
    velocityMPerS_ = direction_ * next;
    if (next == 0.0 && (stopping_ || atLimit_)) active_ = false;
}

}  // namespace m3
