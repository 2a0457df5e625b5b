#pragma once
// Potential energy of one elastic catenary (DESIGN §3.1) held between a cabin anchor and its
// tower top: strain energy plus the gravitational energy of the cable's own weight. The force
// the cable exerts on the anchor is minus the gradient of this energy with respect to the
// anchor's position (the cable is conservative), which is what makes it the cable term of the
// plant's energy balance.
//
// With s the unstretched arc length from the anchor (s = 0) to the tower (s = L0), the vertical
// component of the tension is q(s) = Vb + w s (Vb = V - w L0 at the anchor) and
// T(s) = sqrt(H^2 + q^2); dz/ds = q/T + q/EA. Then, in closed form (q from Vb to V),
//   strain  = (1/2EA) int T^2 ds = [H^2 L0 + (V^3 - Vb^3)/(3w)] / (2 EA)
//   gravity = w L0 z_anchor + w int (L0 - s) z'(s) ds, with (L0 - s) = (V - q)/w:
//             int (L0 - s) q/T ds  = [V (T_t - T_b) - (V T_t - Vb T_b)/2 + H^2 (asinh(V/H) -
//                                     asinh(Vb/H))/2] / w^2
//             int (L0 - s) q/EA ds = [V (V^2 - Vb^2)/2 - (V^3 - Vb^3)/3] / (EA w^2)
#include "core/catenary/ElasticCatenary.hpp"

namespace m3::sim {

/// Energy (J) of a solved cable (status Ok), gravity measured from z = 0. NaN when the
/// solution is not Ok.
double catenaryPotentialEnergyJ(const CatenaryCable& cable, const CatenarySolution& solution,
                                double anchorHeightM);

}  // namespace m3::sim
