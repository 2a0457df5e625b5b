#pragma once
// Builds a SceneState from the configuration and the machine's state, with the cable shapes
// from the core's model: each cable's elastic catenary (core/catenary) sampled between its
// cabin anchor and its tower top. No Qt. Call it off the GUI thread when it runs at rate (it
// solves the statics); the machine service's snapshots will carry its output.
#include <array>
#include <optional>

#include "core/config/Config.hpp"
#include "core/statics/CableRobotModel.hpp"
#include "core/stewart/StewartGeometry.hpp"
#include "ui/scene/SceneState.hpp"

namespace m3::ui {

/// Points per cable polyline (anchor and tower top included).
constexpr int kCableSamples = 31;

struct SceneInput {
    Vec6 cabinPose = Vec6::Zero();  ///< x, y, z, psi, phi, theta (m, rad)
    /// Unstretched cable lengths L0: each cable's shape is its forward catenary between the
    /// anchor and the tower top. Without them the cabin statics at the pose give the shapes.
    std::optional<std::array<double, kCableCount>> cableLengthsM;
    /// Joint-to-joint leg lengths: the platform pose by forward kinematics. Without them the
    /// platform is at home.
    std::optional<Vec6> legLengthsM;
    std::optional<Vec3> desiredFeedPositionM;
    std::optional<Vec3> desiredFeedAxis;
    Polyline pathAheadM;
    Polyline pathTravelledM;
};

/// The plant's truth in simulation: its own model (parameters the controller never reads) and
/// its cabin pose and cable lengths.
struct TruthInput {
    CableRobotModel model;
    Vec6 cabinPose = Vec6::Zero();
    std::array<double, kCableCount> cableLengthsM{};
    /// Each cable's own weight and stiffness (a plant's cables differ); model.cable otherwise.
    std::optional<std::array<CatenaryCable, kCableCount>> cables;
};

/// One cable's catenary in the global frame: `samples` points from the anchor (s = 0) to the
/// tower top (s = L0), uniform in unstretched arc length, on Irvine's elastic catenary with
/// horizontal force H and vertical force at the tower top V. The last point is the tower top
/// to the catenary's solution tolerance.
Polyline sampleCatenary(const CatenaryCable& cable, const Vec3& anchorM, const Vec3& towerTopM,
                        double horizontalN, double verticalTopN, double unstretchedLengthM,
                        int samples = kCableSamples);

/// The six cables for a cabin pose: shapes and tensions from the given unstretched lengths
/// (forward catenary of each) or, without them, from the exact cabin statics at the pose.
std::array<SceneCable, kCableCount> buildCables(
    const CableRobotModel& model, const Vec6& cabinPose,
    const std::optional<std::array<double, kCableCount>>& lengthsM,
    const std::array<CatenaryCable, kCableCount>* perCable = nullptr);

class SceneBuilder {
  public:
    explicit SceneBuilder(const Config& config);

    SceneState build(const SceneInput& input, const TruthInput* truth = nullptr) const;

    const Config& config() const { return config_; }
    const StewartGeometry& stewartGeometry() const { return stewart_; }

  private:
    Config config_;
    CableRobotModel model_;
    StewartGeometry stewart_;
};

}  // namespace m3::ui
