#include "drivers/sim/plant/CableSet.hpp"

#include <cmath>
#include <limits>

#include "core/statics/CableRobotModel.hpp"
#include "drivers/sim/plant/CatenaryEnergy.hpp"

namespace m3::sim {

CableSet::CableSet(const std::array<Vec3, kCableCount>& towerTopsM,
                   const std::array<Vec3, kCableCount>& anchorsM,
                   const std::array<CatenaryCable, kCableCount>& cables, double chordDampingNsPerM)
    : restTopsM_(towerTopsM),
      towerTopsM_(towerTopsM),
      anchorsM_(anchorsM),
      cables_(cables),
      chordDampingNsPerM_(chordDampingNsPerM) {
    for (Vec3& v : towerVelocityMPerS_) v.setZero();
    resetWarmStarts();
}

void CableSet::setTowerMotion(const std::array<Vec3, kCableCount>& offsetsM,
                              const std::array<Vec3, kCableCount>& velocitiesMPerS) {
    for (int i = 0; i < kCableCount; ++i) {
        towerTopsM_[i] = restTopsM_[i] + offsetsM[i];
        towerVelocityMPerS_[i] = velocitiesMPerS[i];
    }
}

void CableSet::resetWarmStarts() {
    for (CatenarySolution& s : solutions_) s = CatenarySolution{};
}

void CableSet::evaluate(const Vec3& positionM, const Mat3& rotation, const Vec3& velocityMPerS,
                        const Vec3& omegaRadPerS, const std::array<double, kCableCount>& lengthsM,
                        Vec3& forceN, Vec3& momentNm) {
    forceN.setZero();
    momentNm.setZero();
    for (int i = 0; i < kCableCount; ++i) {
        CableSample& out = samples_[i];
        CableGeometry g;
        const bool geometryOk = cableGeometry(positionM, rotation, anchorsM_[i], towerTopsM_[i], g);
        out.anchorGlobalM = g.anchorGlobalM;
        out.spanM = g.spanM;
        out.riseM = g.riseM;
        CatenarySolution& s = solutions_[i];
        const bool warm = s.status == CatenaryStatus::Ok;
        if (geometryOk)
            s = solveCatenaryForward(cables_[i], g.spanM, g.riseM, lengthsM[i],
                                     warm ? &s : nullptr);
        out.failed = !geometryOk || s.status != CatenaryStatus::Ok;
        if (out.failed) {
            s.status = CatenaryStatus::NoConvergence;  // no warm start from it
            out.forceOnCabinN.setZero();
            out.forceOnTowerN.setZero();
            out.tensionCabinN = out.tensionTowerN = out.chordRateMPerS = 0.0;
            out.slack = false;
            continue;
        }
        // Chord from anchor to tower and its rate.
        const Vec3 chordUnit = (towerTopsM_[i] - g.anchorGlobalM) / g.chordM;
        const Vec3 anchorVelocity = velocityMPerS + omegaRadPerS.cross(g.leverM);
        out.chordRateMPerS = chordUnit.dot(towerVelocityMPerS_[i] - anchorVelocity);
        const double dampingN = chordDampingNsPerM_ * out.chordRateMPerS;
        out.forceOnCabinN = s.horizontalN * g.horizontalUnit + s.verticalBottomN * Vec3::UnitZ() +
                            dampingN * chordUnit;
        out.tensionCabinN = out.forceOnCabinN.norm();
        out.tensionTowerN = s.tensionTopN() + dampingN;
        // At the upper end the cable pulls the top back towards the cabin and down.
        out.forceOnTowerN = -s.horizontalN * g.horizontalUnit - s.verticalTopN * Vec3::UnitZ() -
                            dampingN * chordUnit;
        out.slack = s.horizontalN < cables_[i].weightNPerM * g.spanM;
        forceN += out.forceOnCabinN;
        momentNm += g.leverM.cross(out.forceOnCabinN);
    }
}

double CableSet::potentialEnergyJ() const {
    double sum = 0.0;
    for (int i = 0; i < kCableCount; ++i) {
        if (samples_[i].failed) return std::numeric_limits<double>::quiet_NaN();
        sum += catenaryPotentialEnergyJ(cables_[i], solutions_[i], samples_[i].anchorGlobalM.z());
    }
    return sum;
}

int CableSet::failedCount() const {
    int n = 0;
    for (const CableSample& s : samples_) n += s.failed ? 1 : 0;
    return n;
}

}  // namespace m3::sim
