#pragma once
// The six cables as the plant sees them: quasi-static, massless elastic catenaries (Irvine,
// DESIGN §3.1) recomputed at every substep from the true anchor and tower-top positions and
// the true unstretched lengths, plus a dashpot along each chord. The cable's own dynamics
// (its transverse and axial waves, the lowest at several Hz on the 50 m model) are not
// simulated here: the cable is always in static equilibrium under its own weight and end
// forces (its transverse modes ride on top of it: CableModes). The tower tops may move
// (TowerCompliance): setTowerMotion gives their offsets from the surveyed places and velocities.
// Each forward solve is warm-started from the same cable's previous solution, so a substep
// costs one or two Newton iterations per cable. A cable that has no solution (over-stretched
// beyond kCatenaryMaxStrain, no convergence, invalid geometry) exerts no force and is
// flagged `failed`; it is cold-started next time. A cable hanging slack (H < w l, i.e. its
// lowest point well below the cabin anchor) keeps its catenary force and is flagged `slack`.
// No allocation.
#include <array>

#include "core/catenary/ElasticCatenary.hpp"
#include "core/config/Config.hpp"

namespace m3::sim {

struct CableSample {
    Vec3 anchorGlobalM = Vec3::Zero();
    Vec3 forceOnCabinN = Vec3::Zero();  ///< catenary pull plus chord damping
    Vec3 forceOnTowerN = Vec3::Zero();  ///< the cable's pull on its tower top, likewise
    double tensionCabinN = 0.0;         ///< |forceOnCabinN|
    double tensionTowerN = 0.0;         ///< catenary tension at the tower top plus damping
    double chordRateMPerS = 0.0;        ///< d|t - p|/dt (the tower top may move)
    double spanM = 0.0;
    double riseM = 0.0;
    bool slack = false;
    bool failed = false;
};

class CableSet {
  public:
    CableSet() = default;
    CableSet(const std::array<Vec3, kCableCount>& towerTopsM,
             const std::array<Vec3, kCableCount>& anchorsM,
             const std::array<CatenaryCable, kCableCount>& cables, double chordDampingNsPerM);

    /// Sum of the cable forces on the cabin and their moment about the cabin frame origin
    /// `positionM` (global axes), for the cabin at (positionM, rotation) moving with linear
    /// velocity `velocityMPerS` of its origin and angular velocity `omegaRadPerS` (global).
    void evaluate(const Vec3& positionM, const Mat3& rotation, const Vec3& velocityMPerS,
                  const Vec3& omegaRadPerS, const std::array<double, kCableCount>& lengthsM,
                  Vec3& forceN, Vec3& momentNm);

    const CableSample& sample(int i) const { return samples_[i]; }
    const CatenarySolution& solution(int i) const { return solutions_[i]; }
    const CatenaryCable& cable(int i) const { return cables_[i]; }
    /// Where the tower top is now (surveyed place plus the tower's deflection).
    const Vec3& towerTopM(int i) const { return towerTopsM_[i]; }
    /// The towers' horizontal offsets from their rest places and their velocities.
    void setTowerMotion(const std::array<Vec3, kCableCount>& offsetsM,
                        const std::array<Vec3, kCableCount>& velocitiesMPerS);
    const Vec3& anchorM(int i) const { return anchorsM_[i]; }
    /// Strain plus gravitational energy of the six cables in their current state (J); NaN if
    /// a cable has failed.
    double potentialEnergyJ() const;
    int failedCount() const;
    void setChordDamping(double nsPerM) { chordDampingNsPerM_ = nsPerM; }
    double chordDampingNsPerM() const { return chordDampingNsPerM_; }
    /// Forgets the warm starts (the next evaluation starts cold).
    void resetWarmStarts();

  private:
    std::array<Vec3, kCableCount> restTopsM_{};
    std::array<Vec3, kCableCount> towerTopsM_{};
    std::array<Vec3, kCableCount> towerVelocityMPerS_{};
    std::array<Vec3, kCableCount> anchorsM_{};
    std::array<CatenaryCable, kCableCount> cables_{};
    double chordDampingNsPerM_ = 0.0;
    std::array<CatenarySolution, kCableCount> solutions_{};
    std::array<CableSample, kCableCount> samples_{};
};

}  // namespace m3::sim
