#pragma once
// A configuration built in code for tests that must not depend on the YAML files.
#include "core/config/Config.hpp"
#include "core/workspace/WorkspaceStudy.hpp"

namespace m3::test {

inline Config fiftyMetreModel() {
    Config config;
    for (int i = 0; i < kCableCount; ++i) {
        const double a = degToRad(config.towers.firstAzimuthDeg + 60.0 * i);
        config.towers.topsM[i] = Vec3(25.0 * std::cos(a), 25.0 * std::sin(a), config.towers.heightM);
    }
    config.cabin.anchorsM = AnchorLayout{}.anchors(config.cabin.diameterM, config.towers.firstAzimuthDeg);
    config.stewart.legMinM = config.stewart.actuatorBasicLengthM + config.stewart.strokeM;
    config.stewart.legMaxM = config.stewart.legMinM + config.stewart.strokeM;
    config.stewart.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    config.stewart.baseJointZM = -0.630 + 0.4665142306084348;  // mid-stroke at home (see DESIGN 3.4)
    return config;
}

}  // namespace m3::test
