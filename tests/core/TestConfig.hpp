#pragma once
// A configuration built in code for tests that must not depend on the YAML files.
#include "core/config/Config.hpp"
#include "core/workspace/WorkspaceStudy.hpp"

namespace m3::test {

inline Config fiftyMetreModel(const AnchorLayout& layout = AnchorLayout{}) {
    Config config;
    config.stewart.legMinM = config.stewart.actuatorBasicLengthM + config.stewart.strokeM;
    config.stewart.legMaxM = config.stewart.legMinM + config.stewart.strokeM;
    config.stewart.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    config.stewart.baseJointZM =
        -0.630 + 0.4665142306084348;  // mid-stroke at home (see DESIGN 3.4)
    return withLayout(config, layout);
}

}  // namespace m3::test
