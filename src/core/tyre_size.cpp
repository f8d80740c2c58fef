#include "core/tyre_size.hpp"

#include <cctype>

namespace vde::core {

namespace {
constexpr double mm_per_in = 25.4;

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_upper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }

// Reads an unsigned decimal number ("245", "17", "17.5") at pos; returns false when none is there.
bool read_number(std::string_view s, std::size_t& pos, double& out) {
    const std::size_t start = pos;
    double v = 0.0;
    while (pos < s.size() && is_digit(s[pos])) v = 10.0 * v + (s[pos++] - '0');
    if (pos == start) return false;
    if (pos + 1 < s.size() && s[pos] == '.' && is_digit(s[pos + 1])) {
        ++pos;
        double scale = 0.1;
        while (pos < s.size() && is_digit(s[pos])) {
            v += scale * (s[pos++] - '0');
            scale *= 0.1;
        }
    }
    out = v;
    return true;
}

void skip_spaces(std::string_view s, std::size_t& pos) {
    while (pos < s.size() && s[pos] == ' ') ++pos;
}

TyreSizeResult fail(const std::string& why) {
    return {std::nullopt, why + " (expected a size such as \"205/55 R16\", \"P245/45ZR17\" or \"205/55R16 91V\")"};
}
} // namespace

double TyreSize::unloaded_radius_m() const {
    return 0.5e-3 * rim_in * mm_per_in + 1e-3 * width_mm * aspect_percent / 100.0;
}

TyreSizeResult parse_tyre_size(std::string_view s) {
    std::size_t pos = 0;
    skip_spaces(s, pos);
    // Service-type prefix: P (passenger, US), LT (light truck), T (temporary spare).
    if (s.substr(pos, 2) == "LT") pos += 2;
    else if (pos < s.size() && (s[pos] == 'P' || s[pos] == 'T')) ++pos;
    TyreSize t;
    if (!read_number(s, pos, t.width_mm)) return fail("no section width in mm at the start");
    if (pos >= s.size() || s[pos] != '/') return fail("no '/' after the section width");
    ++pos;
    if (!read_number(s, pos, t.aspect_percent)) return fail("no aspect ratio (%) after the '/'");
    skip_spaces(s, pos);
    // An older speed-category letter may stand before the construction letter ("ZR", "VR", "HR").
    if (pos + 1 < s.size() && is_upper(s[pos]) && (s[pos + 1] == 'R' || s[pos + 1] == 'B' || s[pos + 1] == 'D'))
        ++pos;
    // Construction: R radial, B belted bias, D diagonal, '-' bias in older sizes.
    if (pos >= s.size() || !(s[pos] == 'R' || s[pos] == 'B' || s[pos] == 'D' || s[pos] == '-'))
        return fail("no construction letter (R, B, D or '-') before the rim diameter");
    ++pos;
    skip_spaces(s, pos);
    if (!read_number(s, pos, t.rim_in)) return fail("no rim diameter in inches after the construction letter");
    skip_spaces(s, pos);
    // Load index and speed symbol: digits (or "91/89") then one speed letter, nothing else.
    const std::size_t service = pos;
    while (pos < s.size() && (is_digit(s[pos]) || s[pos] == '/')) ++pos;
    if (pos < s.size() && is_upper(s[pos])) ++pos;
    skip_spaces(s, pos);
    if (pos != s.size()) return fail("unexpected text \"" + std::string(s.substr(pos)) + "\" after the rim diameter");
    t.service = std::string(s.substr(service, pos - service));
    while (!t.service.empty() && t.service.back() == ' ') t.service.pop_back();
    // The designations in use: widths 100-500 mm, aspect 20-100 %, rims 8-30 in (inch-size
    // truck and kart tyres use other designations altogether).
    if (t.width_mm < 100.0 || t.width_mm > 500.0) return fail("section width outside 100-500 mm");
    if (t.aspect_percent < 20.0 || t.aspect_percent > 100.0) return fail("aspect ratio outside 20-100 %");
    if (t.rim_in < 8.0 || t.rim_in > 30.0) return fail("rim diameter outside 8-30 in");
    return {t, {}};
}

} // namespace vde::core
