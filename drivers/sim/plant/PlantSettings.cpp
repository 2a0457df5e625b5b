#include "drivers/sim/plant/PlantSettings.hpp"

#include <cmath>
#include <sstream>

namespace m3::sim {

namespace {

/// Collects the first field outside its closed range.
class RangeCheck {
  public:
    void check(const char* field, double value, double lo, double hi) {
        if (!first_.empty()) return;
        if (std::isfinite(value) && value >= lo && value <= hi) return;
        std::ostringstream s;
        s << "plant." << field << ": " << value << " not in [" << lo << ", " << hi << "]";
        first_ = s.str();
    }
    const std::string& result() const { return first_; }

  private:
    std::string first_;
};

}  // namespace

std::string PlantSettings::validate() const {
    RangeCheck c;
    c.check("errors.cable_weight_sigma_fraction", errors.cableWeightSigmaFraction, 0.0, 0.2);
    c.check("errors.cable_stiffness_sigma_fraction", errors.cableStiffnessSigmaFraction, 0.0, 0.2);
    c.check("errors.tower_top_sigma_m", errors.towerTopSigmaM, 0.0, 1.0);
    c.check("errors.drum_radius_sigma_fraction", errors.drumRadiusSigmaFraction, 0.0, 0.05);
    c.check("errors.cabin_mass_sigma_fraction", errors.cabinMassSigmaFraction, 0.0, 0.2);
    c.check("errors.cog_offset_sigma_m", errors.cogOffsetSigmaM, 0.0, 0.2);
    c.check("errors.winch_zero_offset_sigma_m", errors.winchZeroOffsetSigmaM, 0.0, 1.0);
    c.check("errors.leg_zero_offset_sigma_m", errors.legZeroOffsetSigmaM, 0.0, 0.005);
    c.check("errors.stewart_joint_sigma_m", errors.stewartJointSigmaM, 0.0, 0.005);
    c.check("errors.base_registration_sigma_m", errors.baseRegistrationSigmaM, 0.0, 0.01);
    c.check("errors.base_registration_sigma_deg", errors.baseRegistrationSigmaDeg, 0.0, 1.0);
    c.check("errors.target_registration_sigma_m", errors.targetRegistrationSigmaM, 0.0, 0.01);
    c.check("errors.target_registration_sigma_deg", errors.targetRegistrationSigmaDeg, 0.0, 1.0);
    c.check("errors.winding_radius_offset_m", errors.windingRadiusOffsetM, 0.0, 0.1);
    c.check("errors.winding_radius_bias_sigma_fraction", errors.windingRadiusBiasSigmaFraction, 0.0,
            0.05);
    c.check("errors.rope_modulus_bias_sigma_fraction", errors.ropeModulusBiasSigmaFraction, 0.0,
            0.3);
    c.check("errors.bedding_in_strain_mean", errors.beddingInStrainMean, 0.0, 0.01);
    c.check("errors.bedding_in_strain_sigma", errors.beddingInStrainSigma, 0.0, 0.005);
    c.check("errors.feed_target_registration_sigma_m", errors.feedTargetRegistrationSigmaM, 0.0,
            0.01);
    c.check("errors.feed_target_registration_sigma_deg", errors.feedTargetRegistrationSigmaDeg, 0.0,
            1.0);

    c.check("wind.mean_speed_m_per_s", wind.meanSpeedMPerS, 0.0, 60.0);
    c.check("wind.towards_azimuth_deg", wind.towardsAzimuthDeg, -360.0, 360.0);
    c.check("wind.turbulence_intensity", wind.turbulenceIntensity, 0.0, 1.0);
    c.check("wind.integral_length_scale_m", wind.integralLengthScaleM, 1.0, 1000.0);
    c.check("wind.air_density_kg_per_m3", wind.airDensityKgPerM3, 0.5, 1.5);
    c.check("wind.drag_coefficient", wind.dragCoefficient, 0.0, 3.0);
    c.check("wind.drag_area_m2", wind.dragAreaM2, 0.0, 1000.0);
    c.check("wind.centre_of_pressure_height_m", wind.centreOfPressureHeightM, -20.0, 20.0);

    c.check("wind.gust_spectrum", wind.gustSpectrum, 0, 1);
    c.check("cables.modes", cables.modes, 0, 2);
    c.check("cables.structural_damping_ratio", cables.structuralDampingRatio, 0.0, 0.2);
    c.check("cables.drag_coefficient", cables.dragCoefficient, 0.0, 3.0);
    c.check("towers.modal_mass_kg", towers.modalMassKg, 1.0, 1e8);
    c.check("towers.natural_frequency_hz", towers.naturalFrequencyHz, 0.0, 50.0);
    c.check("towers.damping_ratio", towers.dampingRatio, 0.0, 0.5);

    c.check("damping.cable_chord_Ns_per_m", damping.cableChordNsPerM, 0.0, 1e5);
    c.check("damping.angular_Nms_per_rad", damping.angularNmsPerRad, 0.0, 1e5);

    c.check("winch_servo.natural_frequency_hz", winchServo.naturalFrequencyHz, 0.1, 100.0);
    c.check("winch_servo.damping_ratio", winchServo.dampingRatio, 0.05, 5.0);
    c.check("winch_servo.peak_torque_factor", winchServo.peakTorqueFactor, 1.0, 10.0);
    c.check("winch_servo.inertia_at_motor_kg_m2", winchServo.inertiaAtMotorKgM2, 1e-5, 10.0);
    c.check("leg_servo.natural_frequency_hz", legServo.naturalFrequencyHz, 0.1, 200.0);
    c.check("leg_servo.damping_ratio", legServo.dampingRatio, 0.05, 5.0);

    c.check("timing.step_s", timing.stepS, 1e-5, 1e-2);
    c.check("timing.substeps", timing.substeps, 1, 64);
    c.check("timing.reference_extrapolation_s", timing.referenceExtrapolationS, 0.0, 10.0);
    // The servo loops are propagated exactly per step, but their saturated phases are not:
    // keep omega_n * step small.
    c.check("timing.step_s * 2 pi * leg_servo.natural_frequency_hz",
            timing.stepS * 2.0 * 3.14159265358979323846 * legServo.naturalFrequencyHz, 0.0, 0.5);
    return c.result();
}

}  // namespace m3::sim
