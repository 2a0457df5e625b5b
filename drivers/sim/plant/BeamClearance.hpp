#pragma once
// Does a sagging cable cross a line of sight (the laser tracker's beam)? The cable is taken as
// its parabola (DESIGN §3.2's approximation: below the chord by w x (l - x) / (2 H) at the
// horizontal distance x of a span l) cut into straight pieces, against the beam as a segment.
// The parabola's error against the catenary is well under a millimetre at the 50 m model's
// sag-to-span ratios (about 1 %); the clearance asked for is a few millimetres plus the rope's
// radius. No allocation.
#include "core/config/Config.hpp"

namespace m3::sim {

/// Shortest distance between segments p0-p1 and q0-q1.
double segmentDistanceM(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

/// Whether the cable from `lowerEndM` to `upperEndM` (weight wNPerM, horizontal tension
/// horizontalN; no sag when horizontalN is not positive) comes within clearanceM of the
/// segment fromM-toM.
bool cableNearSegment(const Vec3& lowerEndM, const Vec3& upperEndM, double wNPerM,
                      double horizontalN, const Vec3& fromM, const Vec3& toM, double clearanceM);

}  // namespace m3::sim
