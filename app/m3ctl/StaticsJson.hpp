#pragma once
// JSON form of cable states, shared by the commands that report statics.
#include "app/m3ctl/Command.hpp"
#include "core/statics/CabinStatics.hpp"

namespace m3::cli {

inline Json cablesToJson(const StaticsResult& result) {
    Json cables = Json::array();
    for (const CableState& c : result.cables)
        cables.push_back({{"H_N", c.horizontalN},
                          {"V_cabin_N", c.verticalCabinN},
                          {"tension_cabin_N", c.tensionCabinN},
                          {"tension_tower_N", c.tensionTowerN},
                          {"L0_m", c.unstretchedLengthM}});
    return cables;
}

}  // namespace m3::cli
