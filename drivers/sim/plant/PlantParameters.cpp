#include "drivers/sim/plant/PlantParameters.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

#include "drivers/sim/plant/GaussianSource.hpp"

namespace m3::sim {

PlantParameters PlantParameters::draw(const Config& nominal, const PlantSettings& settings,
                                      std::uint64_t seed) {
    const std::string problem = settings.validate();
    if (!problem.empty()) throw std::invalid_argument(problem);

    PlantParameters p;
    p.nominal = nominal;
    // The machine as built: the controller's calibration of it changes nothing of it.
    p.nominal.stewart.clearCalibration();
    p.settings = settings;
    p.seed = seed;
    p.towerTopsM = nominal.towers.topsM;
    p.anchorsM = nominal.cabin.anchorsM;
    p.cabinMassKg = nominal.cabin.massKg;
    p.cabinCogM = nominal.cabin.cogM;
    const double radiusM = 0.5 * nominal.winch.drumDiameterM;
    for (int k = 0; k < kCableCount; ++k) {
        p.cables[k] = CatenaryCable{nominal.cableWeightNPerM(), nominal.cable.axialStiffnessN};
        p.drumRadiusM[k] = radiusM;
        p.cableZeroOffsetM[k] = 0.0;
    }
    p.legZeroOffsetM.fill(0.0);
    p.baseInCabin.translation() = nominal.stewart.baseOriginInCabinM;
    if (seed == 0) return p;

    GaussianSource normal(seed);
    const PlantErrorSettings& e = settings.errors;
    const auto factor = [&](double sigma) {
        return std::clamp(1.0 + sigma * normal.next(), 0.5, 1.5);
    };
    for (int k = 0; k < kCableCount; ++k) {
        p.cables[k].weightNPerM *= factor(e.cableWeightSigmaFraction);
        p.cables[k].axialStiffnessN *= factor(e.cableStiffnessSigmaFraction);
        for (int axis = 0; axis < 3; ++axis)
            p.towerTopsM[k][axis] += e.towerTopSigmaM * normal.next();
        p.drumRadiusM[k] *= factor(e.drumRadiusSigmaFraction);
        p.cableZeroOffsetM[k] = e.winchZeroOffsetSigmaM * normal.next();
    }
    p.cabinMassKg *= factor(e.cabinMassSigmaFraction);
    for (int axis = 0; axis < 3; ++axis) p.cabinCogM[axis] += e.cogOffsetSigmaM * normal.next();
    for (int i = 0; i < kLegCount; ++i) p.legZeroOffsetM[i] = e.legZeroOffsetSigmaM * normal.next();

    // Added later: drawn after everything above so that old seeds keep their old machines.
    const auto vector = [&](double sigma) {
        Vec3 v;
        for (int axis = 0; axis < 3; ++axis) v[axis] = sigma * normal.next();
        return v;
    };
    const auto registration = [&](double sigmaM, double sigmaDeg, Transform& t) {
        t.translation() += vector(sigmaM);
        const Vec3 rotation = vector(sigmaDeg * kPi / 180.0);
        const double angle = rotation.norm();
        if (angle > 0.0) t.linear() = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
    };
    for (Vec3& o : p.baseJointOffsetM) o = vector(e.stewartJointSigmaM);
    for (Vec3& o : p.platformJointOffsetM) o = vector(e.stewartJointSigmaM);
    registration(e.baseRegistrationSigmaM, e.baseRegistrationSigmaDeg, p.baseInCabin);
    registration(e.targetRegistrationSigmaM, e.targetRegistrationSigmaDeg, p.targetInCabin);
    const double windingBias = factor(e.windingRadiusBiasSigmaFraction);
    const double modulusBias = factor(e.ropeModulusBiasSigmaFraction);
    const double windingRatio = (radiusM + e.windingRadiusOffsetM) / radiusM;
    for (int k = 0; k < kCableCount; ++k) {
        p.drumRadiusM[k] *= windingRatio * windingBias;
        p.cables[k].axialStiffnessN *= modulusBias;
        p.beddingInStrain[k] =
            std::max(0.0, e.beddingInStrainMean + e.beddingInStrainSigma * normal.next());
    }
    registration(e.feedTargetRegistrationSigmaM, e.feedTargetRegistrationSigmaDeg,
                 p.feedTargetInPlatform);
    return p;
}

StewartGeometry PlantParameters::stewartGeometry() const {
    StewartGeometry g = StewartGeometry::fromConfig(nominal.stewart);
    for (int i = 0; i < kLegCount; ++i) {
        g.baseJointsM[i] += baseJointOffsetM[i];
        g.platformJointsM[i] += platformJointOffsetM[i];
    }
    return g;
}

}  // namespace m3::sim
