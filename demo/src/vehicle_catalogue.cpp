#include "vehicle_catalogue.hpp"

#include <algorithm>
#include <filesystem>

#include "vde/files.hpp"

namespace drive {

bool drivable(const vde::VehicleSettings& car) {
    const bool driven = std::any_of(car.axles.begin(), car.axles.end(), [](const vde::AxleSettings& a) { return a.driven; });
    return driven && !car.engine.torque_curve.empty();
}

namespace {
bool is_trailer(const std::string& file) {
    try {
        return !drivable(vde::load_vehicle(file));
    } catch (const std::exception&) {
        return false; // listed: choosing it shows the file's error
    }
}
} // namespace

std::vector<std::string> vehicle_catalogue(const std::string& vehicle_file) {
    namespace fs = std::filesystem;
    std::vector<std::string> out;
    std::error_code ec;
    fs::path dir = fs::path(vehicle_file).parent_path();
    if (dir.empty()) dir = ".";
    for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.is_regular_file(ec) && entry.path().extension() == ".toml" && !is_trailer(entry.path().string()))
            out.push_back(entry.path().string());
    std::sort(out.begin(), out.end());
    const std::string self = fs::path(vehicle_file).string();
    const bool listed = std::any_of(out.begin(), out.end(), [&](const std::string& p) {
        return fs::equivalent(p, self, ec);
    });
    if (!listed) out.insert(out.begin(), self);
    return out;
}

std::size_t catalogue_index(const std::vector<std::string>& catalogue, const std::string& file) {
    std::error_code ec;
    for (std::size_t k = 0; k < catalogue.size(); ++k)
        if (catalogue[k] == file || std::filesystem::equivalent(catalogue[k], file, ec)) return k;
    return 0;
}

} // namespace drive
