#include "core/assists.hpp"

namespace vde::core {

Assists::Assists(const VehicleSettings& s, const std::vector<WheelInfo>& wheels,
                 const std::vector<std::unique_ptr<TyreModel>>& tyres)
    : steering_(s, *tyres.back()), stability_(s, wheels, tyres), drift_(s.gameplay),
      air_(s.gameplay), righting_(s.gameplay) {}

Vec3 Assists::body_torque_nm(double dt_s, const DriverInputs& inputs, std::span<const double> load) {
    air_.update(dt_s, load);
    Vec3 t = air_.torque_nm(inputs);
    t.x += righting_.roll_torque_nm(body_, load);
    t.z += drift_.yaw_torque_nm(body_);
    return t;
}

} // namespace vde::core
