#include "device_map.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "vde/errors.hpp"

#ifndef VDE_DRIVE_DATA_DIR
#define VDE_DRIVE_DATA_DIR "."
#endif

namespace drive {

namespace {

// A mapping is a few dozen lines; anything far bigger is the wrong file.
constexpr std::uintmax_t max_map_bytes = 64 * 1024;
constexpr int max_axis_index = 31;   // more than any wheel or pedal set reports
constexpr int max_button_index = 127;

// The one-shot buttons, by the name the file uses.
const std::map<std::string, Action>& action_names() {
    static const std::map<std::string, Action> m = {
        {"shift_up", Action::shift_up},         {"shift_down", Action::shift_down},
        {"toggle_gearbox", Action::toggle_gearbox}, {"reset_car", Action::reset_car},
        {"pause", Action::pause},               {"next_vehicle", Action::next_vehicle},
        {"help", Action::help},                 {"camera_chase", Action::camera_chase},
        {"camera_hood", Action::camera_hood},   {"camera_wheel", Action::camera_wheel},
        {"camera_side", Action::camera_side},   {"camera_orbit", Action::camera_orbit},
        {"toggle_tuning", Action::toggle_tuning}, {"toggle_units", Action::toggle_units},
        {"screenshot", Action::screenshot},     {"quit", Action::quit},
        {"toggle_wireframe", Action::toggle_wireframe}, {"toggle_collision", Action::toggle_collision},
        {"toggle_debug_lines", Action::toggle_debug_lines}, {"toggle_fullscreen", Action::toggle_fullscreen},
        {"previous_vehicle", Action::previous_vehicle}, {"toggle_preset", Action::toggle_preset},
        {"repair_car", Action::repair_car},    {"add_ai_car", Action::add_ai_car},
        {"remove_ai_car", Action::remove_ai_car}, {"follow_next_car", Action::follow_next_car},
    };
    return m;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

std::string type_name(const toml::node& n) {
    switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
    }
}

// Reads one table of the file, knowing its dotted name for messages.
class Reader {
public:
    Reader(const std::string& file, const toml::table& t, std::string prefix)
        : file_(file), t_(t), prefix_(std::move(prefix)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        throw vde::FileError(file_, line(key), full(key), problem);
    }
    int line(const std::string& key) const {
        if (const toml::node* n = t_.get(key)) return int(n->source().begin.line);
        return int(t_.source().begin.line);
    }
    std::string full(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
    bool has(const std::string& key) const { return t_.contains(key); }

    // Every key must be one this table knows: a misspelt key must not be silently ignored.
    void only(const std::set<std::string>& known) const {
        for (auto&& [k, v] : t_) {
            const std::string key(k.str());
            if (!known.count(key)) {
                std::string list;
                for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
                throw vde::FileError(file_, int(k.source().begin.line), full(key),
                                     "unknown key (expected one of: " + list + ")");
            }
        }
    }
    const toml::node& node(const std::string& key) const { return *t_.get(key); }

    std::optional<double> number(const std::string& key, double lo, double hi, const char* unit) const {
        const toml::node* n = t_.get(key);
        if (!n) return std::nullopt;
        double v = 0.0;
        if (auto i = n->as_integer()) v = double(i->get());
        else if (auto f = n->as_floating_point()) v = f->get();
        else fail(key, "expected a number, got " + type_name(*n));
        if (!(v >= lo && v <= hi)) {
            std::ostringstream s;
            s << "must be between " << lo << " and " << hi << unit << ", got " << v;
            fail(key, s.str());
        }
        return v;
    }
    std::optional<int> integer(const std::string& key, int lo, int hi) const {
        const toml::node* n = t_.get(key);
        if (!n) return std::nullopt;
        const auto i = n->as_integer();
        if (!i) fail(key, "expected an integer, got " + type_name(*n));
        if (i->get() < lo || i->get() > hi)
            fail(key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " +
                          std::to_string(i->get()));
        return int(i->get());
    }
    std::optional<bool> boolean(const std::string& key) const {
        const toml::node* n = t_.get(key);
        if (!n) return std::nullopt;
        const auto b = n->as_boolean();
        if (!b) fail(key, "expected true or false, got " + type_name(*n));
        return b->get();
    }
    std::optional<std::string> string(const std::string& key) const {
        const toml::node* n = t_.get(key);
        if (!n) return std::nullopt;
        const auto s = n->as_string();
        if (!s) fail(key, "expected a string, got " + type_name(*n));
        return s->get();
    }
    const toml::table* table(const std::string& key) const {
        const toml::node* n = t_.get(key);
        if (!n) return nullptr;
        if (!n->as_table()) fail(key, "expected a table, got " + type_name(*n));
        return n->as_table();
    }

private:
    const std::string& file_;
    const toml::table& t_;
    std::string prefix_;
};

AxisSpec read_axis(const std::string& file, const toml::table& t, const std::string& name) {
    const Reader a(file, t, "axes." + name);
    a.only({"index", "raw_min", "raw_max", "invert", "dead_zone", "curve"});
    AxisSpec s;
    if (!a.has("index")) a.fail("index", "missing: the SDL axis number this input reads");
    s.index = *a.integer("index", 0, max_axis_index);
    s.raw_min = a.integer("raw_min", -32768, 32767).value_or(s.raw_min);
    s.raw_max = a.integer("raw_max", -32768, 32767).value_or(s.raw_max);
    if (s.raw_min == s.raw_max) a.fail("raw_max", "equals raw_min: the axis would have no travel");
    s.invert = a.boolean("invert").value_or(false);
    s.dead_zone = a.number("dead_zone", 0.0, 0.9, "").value_or(0.0);
    s.curve = a.number("curve", 0.2, 5.0, "").value_or(1.0);
    return s;
}

ForceFeedbackSettings read_force_feedback(const std::string& file, const toml::table& t) {
    const Reader r(file, t, "force_feedback");
    r.only({"gain", "full_scale_nm", "spring", "spring_fade_m_s", "smoothing_s", "invert", "texture_gain",
            "texture_full_speed_m_s", "texture_max_hz", "jolt_gain", "jolt_decay_s", "max_level"});
    ForceFeedbackSettings s;
    s.gain = r.number("gain", 0.0, 1.0, "").value_or(s.gain);
    s.full_scale_nm = r.number("full_scale_nm", 0.5, 100.0, " N·m").value_or(s.full_scale_nm);
    s.spring = r.number("spring", 0.0, 1.0, "").value_or(s.spring);
    s.spring_fade_m_s = r.number("spring_fade_m_s", 0.0, 30.0, " m/s").value_or(s.spring_fade_m_s);
    s.smoothing_s = r.number("smoothing_s", 0.0, 0.5, " s").value_or(s.smoothing_s);
    s.invert = r.boolean("invert").value_or(false);
    s.texture_gain = r.number("texture_gain", 0.0, 1.0, "").value_or(s.texture_gain);
    s.texture_full_speed_m_s = r.number("texture_full_speed_m_s", 0.0, 100.0, " m/s").value_or(s.texture_full_speed_m_s);
    s.texture_max_hz = r.number("texture_max_hz", 1.0, 100.0, " Hz").value_or(s.texture_max_hz);
    s.jolt_gain = r.number("jolt_gain", 0.0, 10.0, " per m/s").value_or(s.jolt_gain);
    s.jolt_decay_s = r.number("jolt_decay_s", 0.0, 1.0, " s").value_or(s.jolt_decay_s);
    s.max_level = r.number("max_level", 0.05, 1.0, "").value_or(s.max_level);
    return s;
}

toml::table parse(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw vde::FileError(path, 0, "", "no such file");
    if (std::filesystem::file_size(path, ec) > max_map_bytes)
        throw vde::FileError(path, 0, "", "larger than 64 KiB: not a device mapping");
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    try {
        return toml::parse(text.str(), path);
    } catch (const toml::parse_error& e) {
        throw vde::FileError(path, int(e.source().begin.line), "",
                             std::string("TOML syntax error: ") + std::string(e.description()));
    }
}

} // namespace

bool DeviceMap::matches(const std::string& device_name) const {
    if (match.empty()) return true;
    const std::string n = lower(device_name);
    for (const auto& m : match)
        if (n.find(lower(m)) != std::string::npos) return true;
    return false;
}

DeviceMap load_device_map(const std::string& path) {
    const toml::table root = parse(path);
    const Reader top(path, root, "");
    top.only({"device", "axes", "buttons", "force_feedback"});
    DeviceMap m;
    m.file = path;

    const toml::table* dev = top.table("device");
    if (!dev) top.fail("device", "missing: [device] names the device and its match rule");
    const Reader d(path, *dev, "device");
    d.only({"name", "match", "range_deg"});
    m.name = d.string("name").value_or(std::filesystem::path(path).stem().string());
    if (d.has("match")) {
        const toml::node& n = d.node("match");
        if (auto s = n.as_string()) m.match.push_back(s->get());
        else if (auto a = n.as_array()) {
            for (const toml::node& e : *a) {
                const auto s = e.as_string();
                if (!s) d.fail("match", "expected strings (parts of the device's name), got " + type_name(e));
                if (s->get().empty()) d.fail("match", "an empty string would match every device; leave match out instead");
                m.match.push_back(s->get());
            }
        } else d.fail("match", "expected a string or an array of strings, got " + type_name(n));
    }
    m.range_deg = d.number("range_deg", 90.0, 3600.0, " degrees").value_or(m.range_deg);

    const toml::table* axes = top.table("axes");
    if (!axes) top.fail("axes", "missing: [axes.steering] at least");
    const Reader ax(path, *axes, "axes");
    ax.only({"steering", "throttle", "brake", "clutch", "handbrake", "pedals"});
    std::map<int, std::string> axis_owner; // one physical axis drives one input
    auto axis = [&](const std::string& name, AxisSpec& out) {
        const toml::table* t = ax.table(name);
        if (!t) return;
        out = read_axis(path, *t, name);
        const auto [it, fresh] = axis_owner.emplace(out.index, name);
        if (!fresh)
            throw vde::FileError(path, Reader(path, *t, "axes." + name).line("index"), "axes." + name + ".index",
                                 "axis " + std::to_string(out.index) + " is already axes." + it->second);
    };
    axis("steering", m.steering);
    axis("throttle", m.throttle);
    axis("brake", m.brake);
    axis("clutch", m.clutch);
    axis("handbrake", m.handbrake);
    axis("pedals", m.pedals);
    if (!m.steering.mapped()) ax.fail("steering", "missing: a wheel's map needs [axes.steering]");
    if (m.pedals.mapped() && (m.throttle.mapped() || m.brake.mapped()))
        ax.fail("pedals", "a combined pedal axis carries throttle and brake: drop [axes.throttle] and [axes.brake]");

    if (const toml::table* b = top.table("buttons")) {
        const Reader br(path, *b, "buttons");
        std::set<std::string> known = {"handbrake", "clutch"};
        for (const auto& [n, a] : action_names()) known.insert(n);
        br.only(known);
        // In the file's order, so the second of two bindings of one button is the one named.
        std::vector<std::pair<int, std::string>> keys;
        for (auto&& [k, v] : *b) keys.emplace_back(int(k.source().begin.line), std::string(k.str()));
        std::sort(keys.begin(), keys.end());
        std::map<int, std::string> owner;
        for (const auto& [line, key] : keys) {
            const int button = *br.integer(key, 0, max_button_index);
            const auto [it, fresh] = owner.emplace(button, key);
            if (!fresh) br.fail(key, "button " + std::to_string(button) + " is already buttons." + it->second);
            if (key == "handbrake") m.handbrake_button = button;
            else if (key == "clutch") m.clutch_button = button;
            else m.buttons.push_back({button, action_names().at(key)});
        }
    }
    if (const toml::table* f = top.table("force_feedback")) m.force_feedback = read_force_feedback(path, *f);
    return m;
}

namespace {

std::string toml_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) continue; // a device name has no control characters worth keeping
        out += c;
    }
    return out + "\"";
}

void write_axis(std::ostringstream& o, const char* name, const AxisSpec& a) {
    if (!a.mapped()) return;
    o << "\n[axes." << name << "]\nindex = " << a.index << "\nraw_min = " << a.raw_min << "\nraw_max = " << a.raw_max
      << "\ninvert = " << (a.invert ? "true" : "false") << "\ndead_zone = " << a.dead_zone << "\ncurve = " << a.curve
      << "\n";
}

} // namespace

std::string device_map_toml(const DeviceMap& m) {
    std::ostringstream o;
    o.precision(17); // every double reads back to the same bits
    o << "[device]\nname = " << toml_string(m.name) << "\n";
    if (!m.match.empty()) {
        o << "match = [";
        for (std::size_t i = 0; i < m.match.size(); ++i) o << (i ? ", " : "") << toml_string(m.match[i]);
        o << "]\n";
    }
    o << "range_deg = " << m.range_deg << "\n";
    write_axis(o, "steering", m.steering);
    write_axis(o, "throttle", m.throttle);
    write_axis(o, "brake", m.brake);
    write_axis(o, "clutch", m.clutch);
    write_axis(o, "handbrake", m.handbrake);
    write_axis(o, "pedals", m.pedals);
    if (m.handbrake_button >= 0 || m.clutch_button >= 0 || !m.buttons.empty()) {
        o << "\n[buttons]\n";
        if (m.handbrake_button >= 0) o << "handbrake = " << m.handbrake_button << "\n";
        if (m.clutch_button >= 0) o << "clutch = " << m.clutch_button << "\n";
        for (const ButtonBinding& b : m.buttons)
            for (const auto& [n, a] : action_names())
                if (a == b.action) o << n << " = " << b.button << "\n";
    }
    if (const auto& f = m.force_feedback) {
        o << "\n[force_feedback]\ngain = " << f->gain << "\nfull_scale_nm = " << f->full_scale_nm << "\nspring = " << f->spring
          << "\nspring_fade_m_s = " << f->spring_fade_m_s << "\nsmoothing_s = " << f->smoothing_s
          << "\ninvert = " << (f->invert ? "true" : "false") << "\ntexture_gain = " << f->texture_gain
          << "\ntexture_full_speed_m_s = " << f->texture_full_speed_m_s << "\ntexture_max_hz = " << f->texture_max_hz
          << "\njolt_gain = " << f->jolt_gain << "\njolt_decay_s = " << f->jolt_decay_s << "\nmax_level = " << f->max_level
          << "\n";
    }
    return o.str();
}

std::string shipped_device_map_dir() {
    std::error_code ec;
    if (std::filesystem::is_directory("demo/devices", ec)) return "demo/devices";
    return (std::filesystem::path(VDE_DRIVE_DATA_DIR) / "demo/devices").string();
}

std::vector<DeviceMap> shipped_device_maps(const std::string& dir) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
        if (e.path().extension() == ".toml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    std::vector<DeviceMap> maps;
    for (const auto& f : files) maps.push_back(load_device_map(f));
    return maps;
}

const DeviceMap* pick_device_map(const std::vector<DeviceMap>& maps, const std::string& device_name) {
    for (const auto& m : maps)
        if (!m.match.empty() && m.matches(device_name)) return &m;
    return nullptr;
}

} // namespace drive
