#include "drivers/sim/plant/TowerCompliance.hpp"

#include <algorithm>
#include <cmath>

namespace m3::sim {

namespace {
Vec3 horizontal(const Vec3& v) {
    return Vec3(v.x(), v.y(), 0.0);
}
}  // namespace

TowerCompliance::TowerCompliance(const TowerSettings& settings)
    : enabled_(settings.naturalFrequencyHz > 0.0), mass_(settings.modalMassKg) {
    const double omega = 2.0 * 3.14159265358979323846 * settings.naturalFrequencyHz;
    stiffness_ = mass_ * omega * omega;
    damping_ = 2.0 * settings.dampingRatio * mass_ * omega;
    for (int i = 0; i < kCableCount; ++i) {
        offsetM_[i].setZero();
        velocityMPerS_[i].setZero();
        accelerationMPerS2_[i].setZero();
    }
}

void TowerCompliance::setForces(const std::array<Vec3, kCableCount>& forceN) {
    if (!enabled_) return;
    for (int i = 0; i < kCableCount; ++i)
        accelerationMPerS2_[i] =
            (horizontal(forceN[i]) - stiffness_ * offsetM_[i] - damping_ * velocityMPerS_[i]) /
            mass_;
}

void TowerCompliance::kick(double hS) {
    if (!enabled_) return;
    for (int i = 0; i < kCableCount; ++i) velocityMPerS_[i] += hS * accelerationMPerS2_[i];
}

void TowerCompliance::drift(double hS) {
    if (!enabled_) return;
    for (int i = 0; i < kCableCount; ++i) offsetM_[i] += hS * velocityMPerS_[i];
}

void TowerCompliance::settleStatic(const std::array<Vec3, kCableCount>& forceN) {
    if (!enabled_) return;
    for (int i = 0; i < kCableCount; ++i) {
        offsetM_[i] = horizontal(forceN[i]) / stiffness_;
        velocityMPerS_[i].setZero();
        accelerationMPerS2_[i].setZero();
    }
}

double TowerCompliance::energyJ() const {
    if (!enabled_) return 0.0;
    double e = 0.0;
    for (int i = 0; i < kCableCount; ++i)
        e += 0.5 * mass_ * velocityMPerS_[i].squaredNorm() +
             0.5 * stiffness_ * offsetM_[i].squaredNorm();
    return e;
}

double TowerCompliance::residualN(const std::array<Vec3, kCableCount>& forceN) const {
    if (!enabled_) return 0.0;
    double r = 0.0;
    for (int i = 0; i < kCableCount; ++i)
        r = std::max(r, (stiffness_ * offsetM_[i] - horizontal(forceN[i])).norm());
    return r;
}

}  // namespace m3::sim
