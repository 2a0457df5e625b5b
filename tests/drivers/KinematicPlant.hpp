#pragma once
// A small, honest kinematic stand-in for the physics plant, for testing the simulated devices
// on their own: every winch and leg follows its reference as a first-order lag with the
// reference's rate fed forward (the error decays as exp(-t / tau), a moving reference passes
// straight through) up to an optional speed limit (a motor's top speed; then it lags), a braked
// or disabled drive stands still, and the torques, forces and the
// cabin pose are whatever the test sets. References extrapolate along their rate for at most
// kExtrapolationS after they were set, as the real plant's do.
#include <array>
#include <cmath>

#include "drivers/sim/PlantPort.hpp"

namespace m3::sim::test {

class KinematicPlant final : public PlantPort {
  public:
    static constexpr double kExtrapolationS = 0.05;

    double winchTimeConstantS = 0.02;
    double legTimeConstantS = 0.005;
    double winchMaxSpeedRadPerS = HUGE_VAL;
    double legMaxSpeedMPerS = HUGE_VAL;

    explicit KinematicPlant(double legLengthM = 0.5271) {
        for (Axis& leg : legs_) leg.position = leg.reference = legLengthM;
        cabin_.setIdentity();
    }

    /// Advances every drive by dtS (exact solution of the lag for a reference that moves at
    /// a constant rate over the step).
    void step(double dtS) {
        for (Axis& w : winches_) advance(w, dtS, winchTimeConstantS, winchMaxSpeedRadPerS);
        for (Axis& l : legs_) {
            l.enabled = legsEnabled_;
            advance(l, dtS, legTimeConstantS, legMaxSpeedMPerS);
        }
        timeS_ += dtS;
    }

    // Test handles.
    void setCabinPose(const Transform& pose) { cabin_ = pose; }
    void setWinchTorqueNm(int i, double torqueNm) { winchTorque_[index(i)] = torqueNm; }
    void setLegForceN(int i, double forceN) { legForce_[index(i)] = forceN; }
    void setWinchAngleRad(int i, double angleRad) { winches_[index(i)].position = angleRad; }
    bool winchEnabled(int i) const { return winches_[index(i)].enabled; }
    bool legsEnabled() const { return legsEnabled_; }
    double winchReferenceRad(int i) const { return winches_[index(i)].reference; }
    double winchReferenceSpeed(int i) const { return winches_[index(i)].rate; }
    double legReferenceM(int i) const { return legs_[index(i)].reference; }
    double legReferenceVelocity(int i) const { return legs_[index(i)].rate; }

    // PlantPort
    double timeS() const override { return timeS_; }
    void setWinchReference(int i, double motorAngleRad, double motorSpeedRadPerS) override {
        set(winches_[index(i)], motorAngleRad, motorSpeedRadPerS);
    }
    double winchMotorAngleRad(int i) const override { return winches_[index(i)].position; }
    double winchMotorTorqueNm(int i) const override { return winchTorque_[index(i)]; }
    void setWinchEnabled(int i, bool enabled) override {
        Axis& w = winches_[index(i)];
        if (enabled && !w.enabled) set(w, w.position, 0.0);  // servo-on holds where it is
        w.enabled = enabled;
    }
    void setLegReference(int i, double lengthM, double velocityMPerS) override {
        set(legs_[index(i)], lengthM, velocityMPerS);
    }
    double legLengthM(int i) const override { return legs_[index(i)].position; }
    double legForceN(int i) const override { return legForce_[index(i)]; }
    void setLegsEnabled(bool enabled) override {
        if (enabled && !legsEnabled_) {
            for (Axis& l : legs_) set(l, l.position, 0.0);
        }
        legsEnabled_ = enabled;
    }
    Transform cabinPose() const override { return cabin_; }

  private:
    struct Axis {
        double position = 0.0;
        double reference = 0.0;
        double rate = 0.0;
        double setAtS = 0.0;
        bool enabled = true;
    };

    static std::size_t index(int i) { return static_cast<std::size_t>(i); }

    void set(Axis& a, double reference, double rate) const {
        a.reference = reference;
        a.rate = rate;
        a.setAtS = timeS_;
    }

    /// Reference at time t: extrapolated along its rate for at most kExtrapolationS.
    static double referenceAt(const Axis& a, double t) {
        const double age = std::fmin(t - a.setAtS, kExtrapolationS);
        return a.reference + a.rate * std::fmax(age, 0.0);
    }

    void advance(Axis& a, double dtS, double tauS, double maxSpeed) const {
        if (!a.enabled) return;  // brake
        const double before = referenceAt(a, timeS_);
        const double after = referenceAt(a, timeS_ + dtS);
        const double next = after + (a.position - before) * std::exp(-dtS / tauS);
        const double maxStep = maxSpeed * dtS;
        a.position += std::fmax(-maxStep, std::fmin(maxStep, next - a.position));
    }

    double timeS_ = 0.0;
    std::array<Axis, kCableCount> winches_{};
    std::array<Axis, kLegCount> legs_{};
    std::array<double, kCableCount> winchTorque_{};
    std::array<double, kLegCount> legForce_{};
    bool legsEnabled_ = true;
    Transform cabin_;
};

}  // namespace m3::sim::test
