#include "drivers/sim/plant/CatenaryEnergy.hpp"

#include <cmath>
#include <limits>

namespace m3::sim {

double catenaryPotentialEnergyJ(const CatenaryCable& cable, const CatenarySolution& solution,
                                double anchorHeightM) {
    if (solution.status != CatenaryStatus::Ok) return std::numeric_limits<double>::quiet_NaN();
    const double w = cable.weightNPerM;
    const double ea = cable.axialStiffnessN;
    const double h = solution.horizontalN;
    const double v = solution.verticalTopN;
    const double vb = solution.verticalBottomN;
    const double l0 = solution.unstretchedLengthM;
    const double tTop = std::sqrt(h * h + v * v);
    const double tBottom = std::sqrt(h * h + vb * vb);
    const double cubes = v * v * v - vb * vb * vb;
    const double strain = (h * h * l0 + cubes / (3.0 * w)) / (2.0 * ea);
    const double inextensible = (v * (tTop - tBottom) - 0.5 * (v * tTop - vb * tBottom) +
                                 0.5 * h * h * (std::asinh(v / h) - std::asinh(vb / h))) /
                                (w * w);
    const double stretch = (0.5 * v * (v * v - vb * vb) - cubes / 3.0) / (ea * w * w);
    return strain + w * l0 * anchorHeightM + w * (inextensible + stretch);
}

}  // namespace m3::sim
