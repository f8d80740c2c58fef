// The analytic backend of vde::Simulation: the terrain surface and the cars. The cars do not touch
// each other (the report's model has no bodywork).
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "analytic/analytic_vehicle.hpp"
#include "analytic/ground.hpp"
#include "sim/backend.hpp"
#include "vde/files.hpp"

namespace vde {

namespace {

class AnalyticBackend final : public sim::Backend {
public:
    AnalyticBackend(const WorldSettings& world, const SimulationConfig& config)
        : world_(world), config_(config), ground_(world_) {
        if (!world.fixed_boxes.empty())
            throw std::invalid_argument("the analytic model has no bodywork to meet fixed boxes: use the ODE model");
        if (!world.objects.empty())
            throw std::invalid_argument("the analytic model has no bodywork to meet the world's " +
                                        std::to_string(world.objects.size()) +
                                        " objects: use the ODE model, or a world without [[objects]] and [[scatter]]");
    }
    const std::vector<CollisionEvent>& collision_events() const override { return no_events_; }
    int object_count() const override { return 0; }
    void repair(int index) override { vehicle(index); } // nothing to repair: no bodywork
    ObjectState object_state(int) const override { return {}; }

    int add_vehicle(const VehicleSettings& settings, const Pose& pose) override {
        vehicles_.push_back(std::make_unique<analytic::AnalyticVehicle>(settings, ground_, world_, config_.step_s, pose));
        return static_cast<int>(vehicles_.size() - 1);
    }
    void remove_vehicle(int index) override {
        vehicle(index);
        vehicles_[static_cast<std::size_t>(index)].reset();
    }
    void teleport(int index, const Pose& pose, double forward_speed_m_s) override {
        const analytic::AnalyticVehicle& old = vehicle(index);
        auto fresh = std::make_unique<analytic::AnalyticVehicle>(old.settings(), ground_, world_, config_.step_s, pose);
        fresh->continue_from(old);
        if (forward_speed_m_s != 0.0) fresh->set_forward_speed(forward_speed_m_s);
        vehicles_[static_cast<std::size_t>(index)] = std::move(fresh);
    }
    void set_velocity(int index, double forward_speed_m_s) override { vehicle(index).set_forward_speed(forward_speed_m_s); }
    void set_inputs(int index, const DriverInputs& inputs) override { vehicle(index).set_inputs(inputs); }
    void step() override {
        for (auto& v : vehicles_)
            if (v) v->step();
    }
    VehicleState state(int index) const override { return vehicle(index).state(); }
    const VehicleSettings& settings(int index) const override { return vehicle(index).settings(); }
    void set_gameplay(int index, const GameplaySettings& g) override { vehicle(index).set_gameplay(g); }
    double terrain_height(double x, double y) const override { return ground_.height(x, y); }
    void set_gravity(const Vec3&) override {
        // The report's equations take g as a magnitude normal to the ground.
        throw std::invalid_argument("vde::Simulation::set_gravity: the analytic model keeps the world's gravity; "
                                    "use the ODE model");
    }

private:
    std::vector<CollisionEvent> no_events_; // the report's cars touch nothing
    analytic::AnalyticVehicle& vehicle(int index) const {
        if (index < 0 || index >= static_cast<int>(vehicles_.size()) || !vehicles_[static_cast<std::size_t>(index)])
            throw std::out_of_range("vde::Simulation: no vehicle with index " + std::to_string(index));
        return *vehicles_[static_cast<std::size_t>(index)];
    }

    WorldSettings world_;
    SimulationConfig config_;
    analytic::Ground ground_;
    std::vector<std::unique_ptr<analytic::AnalyticVehicle>> vehicles_;
};

} // namespace

std::unique_ptr<sim::Backend> sim::make_analytic_backend(const WorldSettings& world, const SimulationConfig& config) {
    return std::make_unique<AnalyticBackend>(world, config);
}

} // namespace vde
