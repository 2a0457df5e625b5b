#include "drivers/sim/plant/PlantParameters.hpp"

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
    return p;
}

}  // namespace m3::sim
