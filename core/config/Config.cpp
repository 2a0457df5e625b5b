#include "core/config/Config.hpp"

namespace m3 {

Vec3 Config::suspendedCogM() const {
    const double fixedMassKg = stewart.totalMassKg - stewart.movingMassKg;
    const Transform platformInCabin = Transform(Eigen::Translation3d(stewart.baseOriginInCabinM)) *
                                      poseToTransform(stewart.homePose);
    const Vec3 movingCogInCabin = platformInCabin * stewart.movingCogM;
    const Vec3 moment = cabin.massKg * cabin.cogM + fixedMassKg * stewart.fixedCogM +
                        stewart.movingMassKg * movingCogInCabin;
    return moment / suspendedMassKg();
}

}  // namespace m3
