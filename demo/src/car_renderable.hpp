// The car's meshes on the GPU, and drawing them at a pose: the body once, and each wheel with its
// axle's mesh (a right wheel through the pose's mirroring matrix).
#pragma once

#include <cmath>
#include <vector>

#include "body_deformation.hpp"
#include "car_meshes.hpp"
#include "car_pose.hpp"
#include "gl_util.hpp"
#include "mesh_renderer.hpp"

namespace drive {

class CarRenderable {
public:
    CarRenderable(const CarMeshes& meshes, const vde::VehicleSettings& car)
        : body_(meshes.body), intact_body_(meshes.body), car_(car) {
        for (std::size_t k = 0; k < car.axles.size(); ++k) axle_wheels_.emplace_back(meshes.axle_wheel(k));
        for (const WheelSlot& s : wheel_slots(car)) wheel_axle_.push_back(static_cast<std::size_t>(s.axle));
    }
    // Dents the body as the car's crush zones say (body_deformation.hpp); the GPU copy is only
    // rewritten when a dent has moved by a millimetre or more.
    void show_damage(const vde::VehicleState& state) {
        std::vector<BodyDent> dents = body_dents(car_, state);
        bool same = dents.size() == dents_.size();
        for (std::size_t k = 0; same && k < dents.size(); ++k)
            same = dents[k].side == dents_[k].side && std::abs(dents[k].depth_m - dents_[k].depth_m) < 1e-3;
        if (same) return;
        dents_ = std::move(dents);
        deform_body(intact_body_, car_, dents_, shown_body_);
        body_.update_vertices(shown_body_);
    }
    const MeshData& intact_body() const { return intact_body_; } // the body mesh as loaded
    const MeshData& shown_body() const { return dents_.empty() && shown_body_.vertices.empty() ? intact_body_ : shown_body_; }
    std::size_t wheel_mesh_count() const { return axle_wheels_.size(); }
    void draw(MeshRenderer& r, const CarPose& pose) const {
        r.draw(body_, pose.body, 60.0f, 0.45f); // glossy paint
        for (std::size_t i = 0; i < pose.wheels.size() && i < wheel_axle_.size(); ++i)
            r.draw(axle_wheels_[wheel_axle_[i]], pose.wheels[i], 12.0f, 0.08f);
    }

private:
    GpuMesh body_;
    MeshData intact_body_, shown_body_;
    vde::VehicleSettings car_;
    std::vector<BodyDent> dents_;
    std::vector<GpuMesh> axle_wheels_;   // one per axle
    std::vector<std::size_t> wheel_axle_; // each wheel's axle, in the pose's wheel order
};

} // namespace drive
