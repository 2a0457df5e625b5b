#include "drivers/sim/plant/CableModes.hpp"

#include <cmath>

#include "drivers/sim/plant/WindModel.hpp"

namespace m3::sim {

namespace {

constexpr double kPiValue = 3.14159265358979323846;

/// c_a and c_t of mode m (1-based).
double anchorShare(int m) {
    return 2.0 / (m * kPiValue);
}
double towerShare(int m) {
    return (m % 2 == 1 ? 2.0 : -2.0) / (m * kPiValue);
}

}  // namespace

CableModes::CableModes(const CableDynamicsSettings& settings,
                       const std::array<CatenaryCable, kCableCount>& cables, double diameterM,
                       double gravityMPerS2, double airDensityKgPerM3)
    : modes_(settings.modes),
      dampingRatio_(settings.structuralDampingRatio),
      dragPerLength_(0.5 * airDensityKgPerM3 * settings.dragCoefficient * diameterM) {
    for (int i = 0; i < kCableCount; ++i) massPerLength_[i] = cables[i].weightNPerM / gravityMPerS2;
    for (auto& f : anchorForceN_) f.setZero();
    for (auto& f : towerForceN_) f.setZero();
    for (int m = 0; m < kMaxModes; ++m)
        for (int j = 0; j < kDragPoints; ++j)
            shape_[m][j] = std::sin((m + 1) * kPiValue * (j + 0.5) / kDragPoints);
    for (auto& d : directions_) {
        d[0] = Vec3::UnitZ();
        d[1] = Vec3::UnitY();
    }
}

void CableModes::computeLoads(int i, const Vec3& anchorM, const Vec3& anchorVelocity,
                              const Vec3& towerM, const Vec3& towerVelocity, double tensionN,
                              const WindModel* wind, bool still) {
    const Vec3 chord = towerM - anchorM;
    const double lengthM = chord.norm();
    const Vec3 e = chord / lengthM;
    Vec3 b = e.cross(Vec3::UnitZ());
    if (b.norm() < 1e-6) b = e.cross(Vec3::UnitX());  // a vertical cable: any normal
    b.normalize();
    const Vec3 n = b.cross(e);
    directions_[i][0] = n;
    directions_[i][1] = b;
    const double mu = massPerLength_[i];
    if (still || !(slowLengthM_[i] > 0.0)) {
        slowTensionN_[i] = std::max(tensionN, 0.0);
        slowLengthM_[i] = lengthM;
    }
    const double tension = slowTensionN_[i];
    const double modeLengthM = slowLengthM_[i];
    ModeArray qDot{};
    for (int m = 0; m < modes_; ++m) {
        const double order = m + 1;
        stiffness_[i][m] = tension * order * order * kPiValue * kPiValue / (2.0 * modeLengthM);
        modalMass_[i][m] = 0.5 * mu * modeLengthM;
        damping_[i][m] = 2.0 * dampingRatio_ * std::sqrt(stiffness_[i][m] * modalMass_[i][m]);
        for (int d = 0; d < kDirections; ++d) {
            const Vec3& dir = directions_[i][d];
            qDot[m][d] = still ? 0.0
                               : pDot_[i][m][d] - anchorShare(m + 1) * dir.dot(anchorVelocity) -
                                     towerShare(m + 1) * dir.dot(towerVelocity);
            load_[i][m][d] = 0.0;
        }
    }
    Vec3 anchorLoad = Vec3::Zero(), towerLoad = Vec3::Zero();
    if (wind != nullptr && dragPerLength_ > 0.0) {
        const double dx = lengthM / kDragPoints;
        for (int j = 0; j < kDragPoints; ++j) {
            const double s = (j + 0.5) / kDragPoints;
            const Vec3 point = anchorM + s * chord;
            Vec3 velocity = Vec3::Zero();
            if (!still) {
                velocity = (1.0 - s) * anchorVelocity + s * towerVelocity;
                for (int m = 0; m < modes_; ++m) {
                    const double shape = shape_[m][j];
                    for (int d = 0; d < kDirections; ++d)
                        velocity += qDot[m][d] * shape * directions_[i][d];
                }
            }
            Vec3 relative =
                (still || !windSampled_ ? wind->velocityAtMPerS(point) : windAtMPerS_[i][j]) -
                velocity;
            relative -= relative.dot(e) * e;
            const Vec3 f = dragPerLength_ * relative.norm() * relative * dx;  // N on dx
            anchorLoad += (1.0 - s) * f;
            towerLoad += s * f;
            for (int m = 0; m < modes_; ++m) {
                const double shape = shape_[m][j];
                for (int d = 0; d < kDirections; ++d)
                    load_[i][m][d] += shape * f.dot(directions_[i][d]);
            }
        }
    }
    if (still) {
        for (int m = 0; m < modes_; ++m)
            for (int d = 0; d < kDirections; ++d) {
                q_[i][m][d] = stiffness_[i][m] > 0.0 ? load_[i][m][d] / stiffness_[i][m] : 0.0;
                pDot_[i][m][d] = 0.0;
            }
    }
    for (int m = 0; m < modes_; ++m) {
        for (int d = 0; d < kDirections; ++d) {
            const double modal =
                stiffness_[i][m] * q_[i][m][d] + damping_[i][m] * qDot[m][d] - load_[i][m][d];
            pDDot_[i][m][d] = -modal / modalMass_[i][m];
            anchorLoad += anchorShare(m + 1) * modal * directions_[i][d];
            towerLoad += towerShare(m + 1) * modal * directions_[i][d];
        }
    }
    anchorForceN_[i] = anchorLoad;
    towerForceN_[i] = towerLoad;
}

void CableModes::evaluate(const std::array<Vec3, kCableCount>& anchorM,
                          const std::array<Vec3, kCableCount>& anchorVelocityMPerS,
                          const std::array<Vec3, kCableCount>& towerM,
                          const std::array<Vec3, kCableCount>& towerVelocityMPerS,
                          const std::array<double, kCableCount>& tensionN, const WindModel* wind) {
    if (modes_ == 0) return;
    for (int i = 0; i < kCableCount; ++i)
        computeLoads(i, anchorM[i], anchorVelocityMPerS[i], towerM[i], towerVelocityMPerS[i],
                     tensionN[i], wind, false);
}

void CableModes::settleStatic(const std::array<Vec3, kCableCount>& anchorM,
                              const std::array<Vec3, kCableCount>& towerM,
                              const std::array<double, kCableCount>& tensionN,
                              const WindModel* wind) {
    if (modes_ == 0) return;
    for (int i = 0; i < kCableCount; ++i)
        computeLoads(i, anchorM[i], Vec3::Zero(), towerM[i], Vec3::Zero(), tensionN[i], wind, true);
}

void CableModes::track(const std::array<double, kCableCount>& tensionN,
                       const std::array<Vec3, kCableCount>& anchorM,
                       const std::array<Vec3, kCableCount>& towerM, double dtS) {
    if (modes_ == 0) return;
    const double a = std::min(1.0, dtS / kSlowTimeS);
    for (int i = 0; i < kCableCount; ++i) {
        slowTensionN_[i] += a * (std::max(tensionN[i], 0.0) - slowTensionN_[i]);
        slowLengthM_[i] += a * ((towerM[i] - anchorM[i]).norm() - slowLengthM_[i]);
    }
}

void CableModes::sampleWind(const WindModel& wind, const std::array<Vec3, kCableCount>& anchorM,
                            const std::array<Vec3, kCableCount>& towerM) {
    if (modes_ == 0 || dragPerLength_ <= 0.0) return;
    for (int i = 0; i < kCableCount; ++i)
        for (int j = 0; j < kDragPoints; ++j) {
            const double s = (j + 0.5) / kDragPoints;
            windAtMPerS_[i][j] = wind.velocityAtMPerS(anchorM[i] + s * (towerM[i] - anchorM[i]));
        }
    windSampled_ = true;
}

void CableModes::kick(double hS) {
    for (int i = 0; i < kCableCount; ++i)
        for (int m = 0; m < modes_; ++m)
            for (int d = 0; d < kDirections; ++d) pDot_[i][m][d] += hS * pDDot_[i][m][d];
}

void CableModes::drift(double hS, const std::array<Vec3, kCableCount>& anchorVelocityMPerS,
                       const std::array<Vec3, kCableCount>& towerVelocityMPerS) {
    for (int i = 0; i < kCableCount; ++i)
        for (int m = 0; m < modes_; ++m)
            for (int d = 0; d < kDirections; ++d) {
                const Vec3& dir = directions_[i][d];
                const double qDot = pDot_[i][m][d] -
                                    anchorShare(m + 1) * dir.dot(anchorVelocityMPerS[i]) -
                                    towerShare(m + 1) * dir.dot(towerVelocityMPerS[i]);
                q_[i][m][d] += hS * qDot;
            }
}

double CableModes::energyJ() const {
    double e = 0.0;
    for (int i = 0; i < kCableCount; ++i)
        for (int m = 0; m < modes_; ++m)
            for (int d = 0; d < kDirections; ++d)
                e += 0.5 * modalMass_[i][m] * pDot_[i][m][d] * pDot_[i][m][d] +
                     0.5 * stiffness_[i][m] * q_[i][m][d] * q_[i][m][d];
    return e;
}

double CableModes::frequencyHz(int cable, int mode) const {
    if (modalMass_[cable][mode] <= 0.0) return 0.0;
    return std::sqrt(stiffness_[cable][mode] / modalMass_[cable][mode]) / (2.0 * kPiValue);
}

}  // namespace m3::sim
