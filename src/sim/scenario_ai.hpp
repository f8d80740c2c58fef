// The AI cars of a scenario ([[ai_cars]]): placed on their roads beside the scripted car and
// driven by their AI every step; each one's summary is kept as the run goes.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "vde/ai.hpp"
#include "vde/scenario.hpp"

namespace vde {

class ScenarioAiCars {
public:
    // Loads each AI car's vehicle and puts it on its lane. Throws FileError pointing at the
    // scenario's entry for a road the world does not have, or a racing driver on an open road.
    ScenarioAiCars(const Scenario& scenario, const WorldSettings& world, Simulation& sim, VehicleId scripted,
                   const VehicleSettings& scripted_vehicle);
    // Before a step: every AI car's inputs, each seeing all the other cars.
    void drive(double dt_s);
    // After a step: speeds, lane offsets, and contacts between car bodies that began.
    void observe(int& scripted_contacts);
    std::vector<AiCarSummary> summaries() const;

private:
    struct Car {
        VehicleId id;
        VehicleLimits limits;
        DrivePath lane;
        std::variant<TrafficDriver, PathFollower, RacingDriver> driver;
        AiCarSummary summary;
        PathLocation where; // on its lane
        bool located = false;
        std::size_t road = 0;   // index into roads_
        double lane_offset_m = 0.0;
        PathLocation on_road;   // this step, on its road's centre line
        bool on_road_known = false;
    };
    Simulation& sim_;
    VehicleId scripted_;
    VehicleLimits scripted_limits_;
    std::vector<Car> cars_;
    std::vector<DrivePath> roads_;
    std::vector<std::string> road_names_;
    std::vector<PathObstacle> all_, others_;
    std::vector<VehicleState> states_; // the AI cars' before this step, read once for the obstacles and the drivers
    void gather();
    // Whether car k could be what traffic car i follows: on another road, or within its horizon
    // ahead and near its lane. A coarse filter on the road's own stations, with margins, so that
    // leader_ahead's exact search runs on a few cars instead of all of them.
    bool may_lead(const Car& follower, const Car& other) const;
};

} // namespace vde
