// What the ground is made of where the tyres touch it: named surface types (dry asphalt, gravel,
// ice...), laid over the terrain by a surface map image, by polygons and by roads. Settings only;
// docs/world-format.md ("Surfaces", "Surface maps", "Surface polygons", "Roads").
//
// Which surface is under a point (x, y), first match wins:
//   1. the last surface polygon containing it,
//   2. the last road whose paved width (plus none of its shoulder) contains it,
//   3. the surface map's pixel under it, when the map covers the point,
//   4. the world's base surface: WorldSettings::base_surface, or, when that is -1, a surface of
//      grip friction_scale, no extra rolling resistance and class asphalt (every world before
//      surfaces existed, unchanged).
// Objects (a ramp's top) carry their own surface index (WorldObject::surface).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vde {

// What a surface looks and sounds like: the demo picks tyre noise and colour from it. It does
// not change the physics; grip_scale and rolling_resistance do.
enum class SurfaceClass { asphalt, concrete, gravel, grass, sand, mud, snow, ice };

// The class's name as world files spell it ("asphalt" ... "ice").
inline const char* surface_class_name(SurfaceClass c) {
    static const char* const names[] = {"asphalt", "concrete", "gravel", "grass", "sand", "mud", "snow", "ice"};
    const int k = static_cast<int>(c);
    return k >= 0 && k <= static_cast<int>(SurfaceClass::ice) ? names[k] : "unknown";
}

struct SurfaceType {
    std::string name;                // unique in the world, e.g. "wet_asphalt"
    double grip_scale = 1.0;         // tyre friction relative to dry asphalt (the tyre data's own road), dimensionless, [0, 5]
    double rolling_resistance = 0.0; // coefficient added to the tyre's own Crr (force / load), dimensionless, [0, 1]
    SurfaceClass surface_class = SurfaceClass::asphalt;
};

// An image laid flat over the terrain, seen from above with north (+y) at the top: each pixel is
// one cell of size_x_m / width_px by size_y_m / height_px, and its colour names a surface.
struct SurfaceColour {
    std::uint8_t red = 0, green = 0, blue = 0; // 0..255 each; a grey image's pixel v is (v, v, v)
    int surface = -1;                          // index into WorldSettings::surfaces
};

struct SurfaceMap {
    std::string image;           // PNG (RGB, RGBA, palette or grey), resolved like a heightmap; empty: no map
    int width_px = 0;            // the image's stated size in pixels: a map of another size is refused
    int height_px = 0;
    double centre_x_m = 0.0;     // where the image's centre lies, world frame, m
    double centre_y_m = 0.0;
    double size_x_m = 0.0;       // extent of the image west to east, m
    double size_y_m = 0.0;       // extent south to north, m
    std::vector<SurfaceColour> colours; // every colour in the image must be listed
};

// A simple polygon (not self-intersecting) of at least 3 corners, in order (either winding).
struct SurfacePolygon {
    std::vector<double> x_m, y_m; // corners, world frame, m (same length)
    int surface = -1;             // index into WorldSettings::surfaces
};

// A road: a centripetal Catmull-Rom spline through the points, paved width_m wide with a surface,
// flattened into the terrain (trimesh kinds) with a shoulder of shoulder_m on each side that
// blends back into the untouched terrain. Along its length the road follows the terrain height
// under its centre line, averaged over height_smoothing_m, so its grades stay drivable.
struct Road {
    std::string name;
    std::vector<double> x_m, y_m;  // centre-line control points, world frame, m (same length, at least 2; 3 if closed)
    bool closed = false;           // a loop: the last point joins the first
    double width_m = 0.0;          // paved width, m, (0, 100]
    double shoulder_m = 0.0;       // blend from the road's height back to the terrain on each side, m, [0, 100]
    double height_smoothing_m = 0.0; // length of the moving average of the centre-line height, m, [0, 10 000] (0: none)
    int surface = -1;              // index into WorldSettings::surfaces (-1: the base surface)
};

} // namespace vde
