#include "drivers/sim/plant/Plant.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/statics/MacroForwardKinematics.hpp"
#include "core/stewart/RotationMath.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "drivers/sim/plant/BeamClearance.hpp"

namespace m3::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool valid(int i) {
    return i >= 0 && i < kCableCount;
}

/// Seed of the gusts: the machine's seed, mixed (SplitMix64) so that the gusts do not reuse
/// the stream that drew the machine.
std::uint64_t windSeed(std::uint64_t seed) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

Mat3 orthonormalised(const Mat3& r) {
    return Eigen::Quaterniond(r).normalized().toRotationMatrix();
}

}  // namespace

Plant::Plant(const PlantParameters& parameters)
    : parameters_(parameters),
      geometry_(parameters.stewartGeometry()),
      massModel_(parameters, geometry_),
      cables_(parameters.towerTopsM, parameters.anchorsM, parameters.cables,
              parameters.settings.damping.cableChordNsPerM),
      modes_(parameters.settings.cables, parameters.cables, 2.0 * parameters.nominal.cable.radiusM,
             parameters.nominal.gravityMPerS2, parameters.settings.wind.airDensityKgPerM3),
      towers_(parameters.settings.towers),
      platform_(geometry_, massModel_.moving()),
      // Frozen turbulence from a reference plane beyond the towers (their circle plus 10 %).
      wind_(parameters.settings.wind,
            kPi * 0.25 * parameters.nominal.cabin.diameterM * parameters.nominal.cabin.diameterM,
            windSeed(parameters.seed), 0.55 * parameters.nominal.towers.circleDiameterM,
            parameters.settings.timing.stepS),
      dt_(parameters.settings.timing.stepS),
      substeps_(parameters.settings.timing.substeps),
      angularDampingNmsPerRad_(parameters.settings.damping.angularNmsPerRad),
      legForceLimitN_(parameters.nominal.stewart.legMaxForceN),
      gravityMPerS2_(parameters.nominal.gravityMPerS2) {
    const std::string problem = parameters.settings.validate();
    if (!problem.empty()) throw std::invalid_argument(problem);
    if (!(parameters.nominal.stewart.legMaxM > parameters.nominal.stewart.legMinM))
        throw std::invalid_argument("plant: the Stewart leg limits are not derived");
    const double extrapolation = parameters.settings.timing.referenceExtrapolationS;
    for (int i = 0; i < kCableCount; ++i)
        winches_[i] = WinchServo(parameters.nominal.winch, parameters.settings.winchServo,
                                 parameters.drumRadiusM[i], dt_, extrapolation);
    for (int i = 0; i < kLegCount; ++i)
        legs_[i] = LegActuator(parameters.nominal.stewart, parameters.settings.legServo,
                               parameters.legZeroOffsetM[i], dt_, extrapolation);
    rigid_ = massModel_.rigid();
    moving_ = massModel_.movingInCabin(geometry_.homePose);
    updateMass();
}

// --- PlantPort --------------------------------------------------------------------------

double Plant::timeS() const {
    return static_cast<double>(steps_) * dt_;
}

void Plant::setWinchReference(int i, double motorAngleRad, double motorSpeedRadPerS) {
    if (valid(i)) winches_[i].setReference(motorAngleRad, motorSpeedRadPerS, timeS());
}

double Plant::winchMotorAngleRad(int i) const {
    return valid(i) ? winches_[i].motorAngleRad() : kNaN;
}

double Plant::winchMotorTorqueNm(int i) const {
    return valid(i) ? winches_[i].cableTorqueNm(cables_.sample(i).tensionTowerN) : kNaN;
}

void Plant::setWinchEnabled(int i, bool enabled) {
    if (valid(i)) winches_[i].setEnabled(enabled, timeS());
}

void Plant::setLegReference(int i, double lengthM, double velocityMPerS) {
    if (valid(i)) legs_[i].setReference(lengthM, velocityMPerS, timeS());
}

double Plant::legLengthM(int i) const {
    return valid(i) ? legs_[i].trueLengthM() : kNaN;
}

double Plant::legForceN(int i) const {
    return valid(i) ? platform_.legForcesN()[i] : kNaN;
}

void Plant::setLegsEnabled(bool enabled) {
    for (LegActuator& leg : legs_) leg.setEnabled(enabled, timeS());
}

Transform Plant::cabinPose() const {
    Transform t = Transform::Identity();
    t.linear() = rotation_;
    t.translation() = position_;
    return t;
}

Transform Plant::targetPose() const {
    return cabinPose() * parameters_.targetInCabin;
}

Transform Plant::feedTargetPose() const {
    return feedGlobal() * parameters_.feedTargetInPlatform;
}

double Plant::legEncoderLengthM(int i) const {
    return valid(i) ? legs_[i].encoderLengthM() : kNaN;
}

bool Plant::beamBlocked(const Vec3& fromM, const Vec3& toM, double clearanceM) const {
    for (int i = 0; i < kCableCount; ++i) {
        const CableSample& c = cables_.sample(i);
        const double horizontalN = std::hypot(c.forceOnCabinN.x(), c.forceOnCabinN.y());
        if (cableNearSegment(c.anchorGlobalM, cables_.towerTopM(i),
                             parameters_.cables[i].weightNPerM, horizontalN, fromM, toM,
                             clearanceM))
            return true;
    }
    return false;
}

Transform Plant::feedGlobal() const {
    return cabinPose() * parameters_.baseInCabin * poseToTransform(platform_.pose());
}

double Plant::trueUnstretchedM(int i, double payOutM) const {
    return (lengthsAtZeroM_[i] + parameters_.cableZeroOffsetM[i] + payOutM) *
           (1.0 + parameters_.beddingInStrain[i]);
}

// --- start ------------------------------------------------------------------------------

PlantSettleResult Plant::settle(const std::array<double, kCableCount>& lengthsAtMotorZeroM,
                                const Vec6& legLengthsM, const Vec6& seedPose) {
    PlantSettleResult result;
    settled_ = false;
    steps_ = 0;
    targetTimeS_ = 0.0;
    for (WinchServo& w : winches_) w.reset(0.0);
    for (int i = 0; i < kLegCount; ++i) legs_[i].reset(legLengthsM[i], 0.0);
    for (int i = 0; i < kCableCount; ++i) {
        lengthsAtZeroM_[i] = lengthsAtMotorZeroM[i];
        lengthsM_[i] = trueUnstretchedM(i, 0.0);
        if (!std::isfinite(lengthsM_[i]) || !(lengthsM_[i] > 0.0)) {
            result.reason = "a cable length is not positive";
            return result;
        }
    }
    if (!legLengthsM.allFinite() || !seedPose.allFinite()) {
        result.reason = "non-finite leg length or seed pose";
        return result;
    }
    if (!platform_.reset(trueLegLengths())) {
        result.reason = "the leg lengths have no platform pose (forward kinematics failed)";
        return result;
    }
    dynamicForceBodyN_.setZero();
    dynamicMomentBodyNm_.setZero();
    moving_ = massModel_.movingInCabin(platform_.pose());
    updateMass();
    cables_.resetWarmStarts();
    towers_ = TowerCompliance(parameters_.settings.towers);
    modes_ = CableModes(parameters_.settings.cables, parameters_.cables,
                        2.0 * parameters_.nominal.cable.radiusM, gravityMPerS2_,
                        parameters_.settings.wind.airDensityKgPerM3);
    std::array<Vec3, kCableCount> still{};
    for (Vec3& v : still) v.setZero();

    // With compliant towers: place the cabin with the towers where they are, deflect them by
    // the cables' static forces (F / k), again, until the tops stop moving (a contraction: the
    // towers are stiffer than the cables' axial stiffness through their sag).
    const int maxPasses = towers_.enabled() ? 60 : 1;
    Vec6 wrench = Vec6::Zero();
    const double weightN = composite_.massKg * gravityMPerS2_;
    for (int pass = 0; pass < maxPasses; ++pass) {
        ++result.towerPasses;
        cables_.setTowerMotion(towers_.offsetsM(), still);
        // Placement by the core's macro forward kinematics on the plant's own parameters.
        CableRobotModel model = CableRobotModel::fromConfig(parameters_.nominal);
        for (int i = 0; i < kCableCount; ++i)
            model.towerTopsM[i] = parameters_.towerTopsM[i] + towers_.offsetsM()[i];
        model.anchorsM = parameters_.anchorsM;
        model.suspendedMassKg = composite_.massKg;
        model.cogM = composite_.cogM;
        double wSum = 0.0, eaSum = 0.0;
        for (const CatenaryCable& c : parameters_.cables) {
            wSum += c.weightNPerM;
            eaSum += c.axialStiffnessN;
        }
        model.cable = CatenaryCable{wSum / kCableCount, eaSum / kCableCount};
        model.gravityMPerS2 = gravityMPerS2_;
        if (pass == 0) {
            position_ = seedPose.head<3>();
            rotation_ = rotationXYZ(seedPose[3], seedPose[4], seedPose[5]);
        }
        velocity_.setZero();
        omega_.setZero();
        ExternalLoad load;
        const Vec6 windAtSeed = otherWrench(position_, rotation_, velocity_, omega_, nullptr);
        // otherWrench holds gravity too (MacroFK adds its own): keep only the wind's share.
        {
            const Vec3 g(0.0, 0.0, -gravityMPerS2_);
            const Vec3 weight = composite_.massKg * g;
            load.forceN = windAtSeed.head<3>() - weight;
            load.torqueNm = windAtSeed.tail<3>() - (rotation_ * composite_.cogM).cross(weight);
        }
        const MacroForwardKinematics macro(model);
        const MacroFkResult fk =
            macro.solve(lengthsM_, pass == 0 ? seedPose : cabinPoseVector(), load);
        result.macroStatus = fk.status;
        result.macroIterations = fk.iterations;
        if (fk.status == StaticsStatus::Ok || fk.status == StaticsStatus::NoConvergence) {
            position_ = fk.cabinPose.head<3>();
            rotation_ = rotationXYZ(fk.cabinPose[3], fk.cabinPose[4], fk.cabinPose[5]);
        }

        // Refinement on the plant's own model (per-cable w and EA): Newton with a central
        // finite-difference Jacobian of the static wrench.
        const double forceTolN = 1e-7 * weightN;
        const double momentTolNm = 1e-7 * weightN * 1.0;
        wrench = staticWrench(position_, rotation_);
        for (int it = 0; it < 12; ++it) {
            if (wrench.allFinite() && wrench.head<3>().norm() <= forceTolN &&
                wrench.tail<3>().norm() <= momentTolNm)
                break;
            if (!wrench.allFinite()) break;
            Mat6 jacobian;
            const double delta = 1e-6;
            for (int j = 0; j < 6; ++j) {
                Vec3 dp = Vec3::Zero(), dr = Vec3::Zero();
                (j < 3 ? dp : dr)[j % 3] = delta;
                const Vec6 plus =
                    staticWrench(position_ + dp, stewart_detail::expRotation(dr) * rotation_);
                const Vec6 minus =
                    staticWrench(position_ - dp, stewart_detail::expRotation(-dr) * rotation_);
                jacobian.col(j) = (plus - minus) / (2.0 * delta);
            }
            const Vec6 dx = -jacobian.partialPivLu().solve(wrench);
            if (!dx.allFinite()) break;
            position_ += dx.head<3>();
            rotation_ = orthonormalised(stewart_detail::expRotation(dx.tail<3>()) * rotation_);
            wrench = staticWrench(position_, rotation_);
            ++result.refineIterations;
        }
        if (!towers_.enabled() || !wrench.allFinite()) break;
        // The towers' static deflection under the cables at rest there.
        {
            CableSet cables = cables_;
            Vec3 force, moment;
            cables.evaluate(position_, rotation_, Vec3::Zero(), Vec3::Zero(), lengthsM_, force,
                            moment);
            std::array<Vec3, kCableCount> towerForce{};
            staticCableWind(cables, position_, force, moment, &towerForce);
            for (int i = 0; i < kCableCount; ++i) towerForce[i] += cables.sample(i).forceOnTowerN;
            const std::array<Vec3, kCableCount> before = towers_.offsetsM();
            towers_.settleStatic(towerForce);
            double moved = 0.0;
            for (int i = 0; i < kCableCount; ++i)
                moved = std::max(moved, (towers_.offsetsM()[i] - before[i]).norm());
            if (moved < 1e-10) break;
        }
    }
    cables_.setTowerMotion(towers_.offsetsM(), still);
    result.cabinPose = cabinPoseVector();
    result.forceResidualN = wrench.head<3>().norm();
    result.momentResidualNm = wrench.tail<3>().norm();
    if (!wrench.allFinite() || result.forceResidualN > 1e-4 * weightN ||
        result.momentResidualNm > 1e-4 * weightN) {
        result.reason = "no static equilibrium found for these cable lengths";
        return result;
    }
    // The legs' static forces at the settled attitude.
    platform_.update(trueLegLengths(), legRates(), dt_,
                     massModel_.baseInCabin().linear().transpose() *
                         (rotation_.transpose() * Vec3(0.0, 0.0, -gravityMPerS2_)));
    cables_.evaluate(position_, rotation_, velocity_, omega_, lengthsM_, cableForceN_,
                     cableMomentNm_);
    if (modes_.enabled()) {
        for (int i = 0; i < kCableCount; ++i) {
            anchorsGlobalM_[i] = cables_.sample(i).anchorGlobalM;
            towerTopsNowM_[i] = cables_.towerTopM(i);
            meanTensionN_[i] =
                0.5 * (cables_.solution(i).tensionTopN() + cables_.solution(i).tensionBottomN());
        }
        modes_.settleStatic(anchorsGlobalM_, towerTopsNowM_, meanTensionN_, &wind_);
    }
    evaluateCables();
    computeAcceleration();
    result.towerResidualN = towers_.residualN(towerForceN_);
    settled_ = true;
    result.ok = true;
    return result;
}

// --- time -------------------------------------------------------------------------------

void Plant::step(double dtS) {
    if (!settled_ || !(dtS > 0.0)) return;
    targetTimeS_ += dtS;
    advanceTo(targetTimeS_);
}

void Plant::advanceTo(double timeS) {
    if (!settled_) return;
    if (timeS > targetTimeS_) targetTimeS_ = timeS;
    while (static_cast<double>(steps_ + 1) * dt_ <= timeS + 1e-9 * dt_) stepOnce();
}

void Plant::stepOnce() {
    const double t0 = timeS();
    // Drives: the winches' lengths at the end of the step, the legs, the platform.
    std::array<double, kCableCount> lengthsStart = lengthsM_;
    std::array<double, kCableCount> lengthsEnd{};
    for (int i = 0; i < kCableCount; ++i) {
        winches_[i].step(t0, cables_.sample(i).tensionTowerN);
        lengthsEnd[i] = trueUnstretchedM(i, winches_[i].payOutM());
    }
    for (LegActuator& leg : legs_) leg.step(t0);
    // The true base frame is turned slightly in the cabin (PlantParameters::baseInCabin).
    const Mat3& baseRotation = massModel_.baseInCabin().linear();
    const Vec3 gravityInBase =
        baseRotation.transpose() * (rotation_.transpose() * Vec3(0.0, 0.0, -gravityMPerS2_));
    if (platform_.update(trueLegLengths(), legRates(), dt_, gravityInBase)) {
        if (platform_.moving()) {
            moving_ = massModel_.movingInCabin(platform_.pose().head<3>(), platform_.rotation());
            updateMass();
        }
        const Vec3 origin = massModel_.baseInCabin().translation();
        dynamicForceBodyN_ = baseRotation * platform_.dynamicForceN();
        dynamicMomentBodyNm_ =
            baseRotation * platform_.dynamicMomentNm() + origin.cross(dynamicForceBodyN_);
        for (int i = 0; i < kLegCount; ++i)
            legs_[i].checkForce(platform_.legForcesN()[i], legForceLimitN_);
    }
    wind_.step(dt_);
    modes_.sampleWind(wind_, anchorsGlobalM_, towerTopsNowM_);
    computeAcceleration();  // this step's platform reaction and wind at the current state

    // The cabin on its cables: Störmer-Verlet substeps.
    const double h = dt_ / substeps_;
    for (int k = 1; k <= substeps_; ++k) {
        const Vec3 vHalf = velocity_ + 0.5 * h * acceleration_;
        const Vec3 omegaHalf = omega_ + 0.5 * h * angularAcceleration_;
        towers_.kick(0.5 * h);
        modes_.kick(0.5 * h);
        position_ += h * vHalf;
        rotation_ = stewart_detail::expRotation(h * omegaHalf) * rotation_;
        towers_.drift(h);
        if (modes_.enabled()) {
            anchorVelocities(vHalf, omegaHalf);
            modes_.drift(h, anchorVelocityMPerS_, towers_.velocitiesMPerS());
        }
        const double f = static_cast<double>(k) / substeps_;
        for (int i = 0; i < kCableCount; ++i)
            lengthsM_[i] = lengthsStart[i] + f * (lengthsEnd[i] - lengthsStart[i]);
        velocity_ = vHalf;
        omega_ = omegaHalf;
        evaluateCables();
        computeAcceleration();
        velocity_ = vHalf + 0.5 * h * acceleration_;
        omega_ = omegaHalf + 0.5 * h * angularAcceleration_;
        towers_.kick(0.5 * h);
        modes_.kick(0.5 * h);
    }
    lengthsM_ = lengthsEnd;
    modes_.track(meanTensionN_, anchorsGlobalM_, towerTopsNowM_, dt_);
    ++steps_;
    if (steps_ % 1024 == 0) rotation_ = orthonormalised(rotation_);
}

void Plant::anchorVelocities(const Vec3& velocityMPerS, const Vec3& omegaRadPerS) {
    for (int i = 0; i < kCableCount; ++i)
        anchorVelocityMPerS_[i] =
            velocityMPerS + omegaRadPerS.cross(rotation_ * parameters_.anchorsM[i]);
}

void Plant::evaluateCables() {
    cables_.setTowerMotion(towers_.offsetsM(), towers_.velocitiesMPerS());
    cables_.evaluate(position_, rotation_, velocity_, omega_, lengthsM_, cableForceN_,
                     cableMomentNm_);
    for (int i = 0; i < kCableCount; ++i) towerForceN_[i] = cables_.sample(i).forceOnTowerN;
    if (modes_.enabled()) {
        anchorVelocities(velocity_, omega_);
        for (int i = 0; i < kCableCount; ++i) {
            anchorsGlobalM_[i] = position_ + rotation_ * parameters_.anchorsM[i];
            towerTopsNowM_[i] = cables_.towerTopM(i);
            const CatenarySolution& c = cables_.solution(i);
            meanTensionN_[i] =
                cables_.sample(i).failed ? 0.0 : 0.5 * (c.tensionTopN() + c.tensionBottomN());
        }
        modes_.evaluate(anchorsGlobalM_, anchorVelocityMPerS_, towerTopsNowM_,
                        towers_.velocitiesMPerS(), meanTensionN_, &wind_);
        for (int i = 0; i < kCableCount; ++i) {
            const Vec3& f = modes_.anchorForceN(i);
            cableForceN_ += f;
            cableMomentNm_ += (anchorsGlobalM_[i] - position_).cross(f);
            towerForceN_[i] += modes_.towerForceN(i);
        }
    }
    towers_.setForces(towerForceN_);
}

void Plant::staticCableWind(const CableSet& cables, const Vec3& positionM, Vec3& forceN,
                            Vec3& momentNm, std::array<Vec3, kCableCount>* towerForceN) const {
    if (towerForceN != nullptr)
        for (Vec3& f : *towerForceN) f.setZero();
    if (!modes_.enabled()) return;
    std::array<Vec3, kCableCount> anchors{}, tops{};
    std::array<double, kCableCount> tensions{};
    for (int i = 0; i < kCableCount; ++i) {
        anchors[i] = cables.sample(i).anchorGlobalM;
        tops[i] = cables.towerTopM(i);
        tensions[i] =
            0.5 * (cables.solution(i).tensionTopN() + cables.solution(i).tensionBottomN());
    }
    CableModes modes = modes_;
    modes.settleStatic(anchors, tops, tensions, &wind_);
    for (int i = 0; i < kCableCount; ++i) {
        forceN += modes.anchorForceN(i);
        momentNm += (anchors[i] - positionM).cross(modes.anchorForceN(i));
        if (towerForceN != nullptr) (*towerForceN)[i] = modes.towerForceN(i);
    }
}

void Plant::updateMass() {
    composite_ = rigid_ + moving_;
    inverseInertiaAboutCog_ = composite_.inertiaAboutCogKgM2.inverse();
}

Vec6 Plant::otherWrench(const Vec3& positionM, const Mat3& rotation, const Vec3& velocityMPerS,
                        const Vec3& omegaRadPerS, Vec3* windForceN) const {
    const Vec3 g(0.0, 0.0, -gravityMPerS2_);
    const Vec3 rigidWeight = rigid_.massKg * g;
    const Vec3 movingWeight = moving_.massKg * g;
    Vec3 force = rigidWeight + movingWeight;
    Vec3 moment =
        (rotation * rigid_.cogM).cross(rigidWeight) + (rotation * moving_.cogM).cross(movingWeight);
    // The platform's dynamic reaction (cabin frame, about the cabin origin).
    const Vec3 dynamicForce = rotation * dynamicForceBodyN_;
    force += dynamicForce;
    moment += rotation * dynamicMomentBodyNm_;
    // Wind drag at the centre of pressure.
    const Vec3 lever = rotation.col(2) * parameters_.settings.wind.centreOfPressureHeightM;
    const Vec3 drag =
        wind_.dragForceAtN(positionM + lever, velocityMPerS + omegaRadPerS.cross(lever));
    force += drag;
    moment += lever.cross(drag) - angularDampingNmsPerRad_ * omegaRadPerS;
    if (windForceN != nullptr) *windForceN = drag;
    Vec6 w;
    w << force, moment;
    return w;
}

void Plant::computeAcceleration() {
    Vec6 wrench = otherWrench(position_, rotation_, velocity_, omega_, &windForceN_);
    wrench.head<3>() += cableForceN_;
    wrench.tail<3>() += cableMomentNm_;
    // Newton-Euler in body axes, about the composite CoG c (cabin frame):
    //   m a_cog = F,  I_c alpha + w x (I_c w) = tau_P - c x F,
    //   a_P = a_cog - alpha x c - w x (w x c).
    const Mat3 rt = rotation_.transpose();
    const Vec3 w = rt * omega_;
    const Vec3& c = composite_.cogM;
    const Vec3 force = rt * wrench.head<3>();
    const Vec3 torqueAboutCog = rt * wrench.tail<3>() - c.cross(force);
    const Vec3 alpha =
        inverseInertiaAboutCog_ * (torqueAboutCog - w.cross(composite_.inertiaAboutCogKgM2 * w));
    const Vec3 accelOrigin = force / composite_.massKg - alpha.cross(c) - w.cross(w.cross(c));
    acceleration_ = rotation_ * accelOrigin;
    angularAcceleration_ = rotation_ * alpha;
}

Vec6 Plant::trueLegLengths() const {
    Vec6 l;
    for (int i = 0; i < kLegCount; ++i) l[i] = legs_[i].trueLengthM();
    return l;
}

Vec6 Plant::legRates() const {
    Vec6 v;
    for (int i = 0; i < kLegCount; ++i) v[i] = legs_[i].velocityMPerS();
    return v;
}

// --- faults and environment -------------------------------------------------------------

void Plant::setWinchFault(int i, bool faulted) {
    if (valid(i)) winches_[i].setFault(faulted);
}
bool Plant::winchFaulted(int i) const {
    return valid(i) && winches_[i].faulted();
}
void Plant::setLegStuck(int i, bool stuck) {
    if (valid(i)) legs_[i].setStuck(stuck);
}
bool Plant::legStuck(int i) const {
    return valid(i) && legs_[i].stuck();
}
bool Plant::legTripped(int i) const {
    return valid(i) && legs_[i].tripped();
}
void Plant::clearLegTrip(int i) {
    if (valid(i)) legs_[i].clearTrip();
}

void Plant::setDamping(const DampingSettings& damping) {
    cables_.setChordDamping(damping.cableChordNsPerM);
    angularDampingNmsPerRad_ = damping.angularNmsPerRad;
}

// --- state ------------------------------------------------------------------------------

Vec6 Plant::cabinPoseVector() const {
    Vec6 pose;
    pose << position_, eulerXYZ(rotation_);
    return pose;
}

double Plant::cableTensionCabinN(int i) const {
    return valid(i) ? cables_.sample(i).tensionCabinN : kNaN;
}
double Plant::cableTensionTowerN(int i) const {
    return valid(i) ? cables_.sample(i).tensionTowerN : kNaN;
}
double Plant::unstretchedLengthM(int i) const {
    return valid(i) ? lengthsM_[i] : kNaN;
}
bool Plant::cableSlack(int i) const {
    return valid(i) && cables_.sample(i).slack;
}
bool Plant::cableFailed(int i) const {
    return valid(i) && cables_.sample(i).failed;
}

PlantSnapshot Plant::snapshot() const {
    PlantSnapshot s;
    s.timeS = timeS();
    s.cabinPose = cabinPoseVector();
    s.cabinVelocityMPerS = velocity_;
    s.cabinAngularVelocityRadPerS = omega_;
    for (int i = 0; i < kCableCount; ++i) {
        const CableSample& c = cables_.sample(i);
        s.tensionCabinN[i] = c.tensionCabinN;
        s.tensionTowerN[i] = c.tensionTowerN;
        s.unstretchedLengthM[i] = lengthsM_[i];
        s.winchMotorAngleRad[i] = winches_[i].motorAngleRad();
        s.cableSlack[i] = c.slack;
        s.cableFailed[i] = c.failed;
        s.winchFaulted[i] = winches_[i].faulted();
    }
    for (int i = 0; i < kLegCount; ++i) {
        s.legLengthM[i] = legs_[i].trueLengthM();
        s.legTripped[i] = legs_[i].tripped();
        s.legStuck[i] = legs_[i].stuck();
    }
    s.legForceN = platform_.legForcesN();
    s.platformPose = platform_.pose();
    s.feedGlobal = feedGlobal();
    s.windVelocityMPerS = wind_.velocityMPerS();
    s.windForceN = windForceN_;
    return s;
}

PlantEnergy Plant::energy() const {
    PlantEnergy e;
    const Vec3 w = rotation_.transpose() * omega_;
    const Vec3 cogVelocity = velocity_ + omega_.cross(rotation_ * composite_.cogM);
    e.kineticJ = 0.5 * composite_.massKg * cogVelocity.squaredNorm() +
                 0.5 * w.dot(composite_.inertiaAboutCogKgM2 * w);
    const double zRigid = (position_ + rotation_ * rigid_.cogM).z();
    const double zMoving = (position_ + rotation_ * moving_.cogM).z();
    e.gravityJ = gravityMPerS2_ * (rigid_.massKg * zRigid + moving_.massKg * zMoving);
    e.cableJ = cables_.potentialEnergyJ();
    e.cableModesJ = modes_.energyJ();
    e.towersJ = towers_.energyJ();
    return e;
}

void Plant::setCabinState(const Vec3& positionM, const Mat3& rotation, const Vec3& velocityMPerS,
                          const Vec3& omegaRadPerS) {
    position_ = positionM;
    rotation_ = orthonormalised(rotation);
    velocity_ = velocityMPerS;
    omega_ = omegaRadPerS;
    evaluateCables();
    computeAcceleration();
}

void Plant::setCableModeAmplitude(int cable, int mode, int direction, double amplitudeM) {
    if (!valid(cable) || mode < 0 || mode >= modes_.modes() || direction < 0 ||
        direction >= CableModes::kDirections)
        return;
    modes_.setAmplitudeM(cable, mode, direction, amplitudeM);
    evaluateCables();
    computeAcceleration();
}

void Plant::setTowerOffset(int tower, const Vec3& offsetM) {
    if (!valid(tower)) return;
    towers_.setOffsetM(tower, offsetM);
    evaluateCables();
    computeAcceleration();
}

Vec6 Plant::staticWrench(const Vec3& positionM, const Mat3& rotation) const {
    CableSet cables = cables_;  // warm starts from the current state, kept unchanged
    Vec3 force, moment;
    cables.evaluate(positionM, rotation, Vec3::Zero(), Vec3::Zero(), lengthsM_, force, moment);
    if (cables.failedCount() > 0) return Vec6::Constant(kNaN);
    staticCableWind(cables, positionM, force, moment, nullptr);
    Vec6 w = otherWrench(positionM, rotation, Vec3::Zero(), Vec3::Zero(), nullptr);
    w.head<3>() += force;
    w.tail<3>() += moment;
    return w;
}

Mat6 Plant::massMatrix() const {
    Mat6 r = Mat6::Zero();
    r.block<3, 3>(0, 0) = rotation_;
    r.block<3, 3>(3, 3) = rotation_;
    return r * spatialInertia(composite_) * r.transpose();
}

}  // namespace m3::sim
