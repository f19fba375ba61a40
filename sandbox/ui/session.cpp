#include "ui/session.hpp"

#include <SDL.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>

#include "geometry/atomic_file.hpp"
#include "geometry/input_file.hpp"
#include "matrvo/input_error.hpp"

namespace matrvo::ui {
namespace {

using nlohmann::json;

Vec2 read_point(const json& j, const std::string& file, const std::string& where) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
        throw InputError(file, where, "expected [x, y]");
    const Vec2 p(j[0].get<double>(), j[1].get<double>());
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw InputError(file, where, "not finite");
    // Pixels and scene metres both become float ImGui coordinates.
    if (std::abs(p.x()) > 1e6 || std::abs(p.y()) > 1e6)
        throw InputError(file, where, "out of range (|x|, |y| <= 1e6)");
    return p;
}

// A position is one of "scene", "screen" or "widget" inside `j` (or none).
Target read_target(const json& j, const std::string& file, const std::string& where) {
    Target t;
    int n = 0;
    if (j.contains("scene")) {
        t.space = Target::Space::scene;
        t.p = read_point(j["scene"], file, where + "/scene");
        ++n;
    }
    if (j.contains("screen")) {
        t.space = Target::Space::screen;
        t.p = read_point(j["screen"], file, where + "/screen");
        ++n;
    }
    if (j.contains("widget")) {
        if (!j["widget"].is_string()) throw InputError(file, where + "/widget", "expected a label");
        t.space = Target::Space::widget;
        t.widget = j["widget"].get<std::string>();
        ++n;
    }
    if (n > 1) throw InputError(file, where, "give only one of scene, screen, widget");
    return t;
}

// A script's time, wait and frame counts stay below an hour of replay (30 frames per second).
constexpr double kMaxSeconds = 3600.0;
constexpr int kMaxFrames = 30 * 3600;

template <class T>
T get_or(const json& j, const char* key, T dflt, const std::string& file,
         const std::string& where) {
    if (!j.contains(key)) return dflt;
    if constexpr (std::is_same_v<T, int>) {
        // get<int>() casts a float or a 64-bit value without a range check.
        const json& v = j[key];
        if (!v.is_number_integer())
            throw InputError(file, where + "/" + key, "expected an integer");
        if (v.is_number_unsigned()
                ? v.get<std::uint64_t>() > std::uint64_t(INT_MAX)
                : v.get<std::int64_t>() < INT_MIN || v.get<std::int64_t>() > INT_MAX)
            throw InputError(file, where + "/" + key, "integer out of range");
    }
    try {
        return j[key].get<T>();
    } catch (const json::exception&) {
        throw InputError(file, where + "/" + key, "wrong type");
    }
}

SessionStep parse_step(const json& j, const std::string& file, const std::string& where) {
    if (!j.is_object()) throw InputError(file, where, "expected an object");
    if (!j.contains("type") || !j["type"].is_string())
        throw InputError(file, where + "/type", "missing event type");
    const std::string type = j["type"].get<std::string>();
    using K = SessionStep::Kind;
    static const std::pair<const char*, K> kinds[] = {
        {"move", K::move},       {"press", K::press},
        {"release", K::release}, {"click", K::click},
        {"drag", K::drag},       {"wheel", K::wheel},
        {"key", K::key},         {"text", K::text},
        {"wait", K::wait},       {"screenshot", K::screenshot},
        {"save", K::save}};
    SessionStep s;
    bool known = false;
    for (const auto& [name, k] : kinds)
        if (type == name) {
            s.kind = k;
            known = true;
        }
    if (!known)
        throw InputError(file, where + "/type",
                         "unknown event type '" + type +
                             "' (move, press, release, click, drag, wheel, key, text, wait, "
                             "screenshot, save)");
    if (j.contains("t")) {
        const double t = get_or<double>(j, "t", 0.0, file, where);
        if (!std::isfinite(t) || t < 0 || t > kMaxSeconds)
            throw InputError(file, where + "/t", "must be in [0, 3600] s");
        s.at = t;
    }
    s.button = get_or<int>(j, "button", 0, file, where);
    if (s.button < 0 || s.button > 2)
        throw InputError(file, where + "/button", "must be 0, 1 or 2");
    switch (s.kind) {
        case K::move:
        case K::press:
        case K::release:
        case K::click:
        case K::wheel:
            s.target = read_target(j, file, where);
            if (s.kind == K::move && s.target.space == Target::Space::none)
                throw InputError(file, where, "move needs scene, screen or widget");
            s.amount = get_or<double>(j, "delta", 1.0, file, where);
            if (!(std::abs(s.amount) <= 1000.0))
                throw InputError(file, where + "/delta", "must be in [-1000, 1000]");
            break;
        case K::drag:
            if (!j.contains("from") || !j.contains("to"))
                throw InputError(file, where, "drag needs from and to");
            s.target = read_target(j["from"], file, where + "/from");
            s.to = read_target(j["to"], file, where + "/to");
            if (s.target.space == Target::Space::none || s.to.space == Target::Space::none)
                throw InputError(file, where, "drag: from and to need scene, screen or widget");
            s.steps = get_or<int>(j, "steps", 8, file, where);
            if (s.steps < 1 || s.steps > 1000) throw InputError(file, where + "/steps", "1..1000");
            break;
        case K::key: {
            const std::string name = get_or<std::string>(j, "key", "", file, where);
            s.key = key_from_name(name);
            if (s.key == 0) throw InputError(file, where + "/key", "unknown key '" + name + "'");
            s.ctrl = get_or<bool>(j, "ctrl", false, file, where);
            s.shift = get_or<bool>(j, "shift", false, file, where);
            s.alt = get_or<bool>(j, "alt", false, file, where);
            break;
        }
        case K::text:
            s.text = get_or<std::string>(j, "text", "", file, where);
            break;
        case K::wait:
            s.frames = get_or<int>(j, "frames", 0, file, where);
            s.amount = get_or<double>(j, "seconds", 0.0, file, where);
            if (s.frames < 0 || s.amount < 0 || !std::isfinite(s.amount))
                throw InputError(file, where, "wait must be >= 0");
            if (s.frames > kMaxFrames || s.amount > kMaxSeconds)
                throw InputError(file, where, "wait must be at most 3600 s (108000 frames)");
            break;
        case K::screenshot:
            s.text = get_or<std::string>(j, "name", "", file, where);
            if (s.text.empty() || s.text.find('/') != std::string::npos ||
                s.text.find("..") != std::string::npos)
                throw InputError(file, where + "/name", "needs a plain file name");
            break;
        case K::save: {
            s.text = get_or<std::string>(j, "path", "", file, where);
            const std::filesystem::path p = s.text;
            bool up = false;
            for (const auto& part : p) up = up || part == "..";
            if (p.is_absolute() || up)
                throw InputError(file, where + "/path",
                                 "'" + s.text +
                                     "' leaves the --out directory (give a path relative to it, "
                                     "without '..')");
            break;
        }
    }
    return s;
}

}  // namespace

Session parse_session(const std::string& text, const std::string& file) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {  // syntax errors and numbers out of range (1e999)
        throw InputError(file, "", std::string("not valid JSON: ") + e.what());
    }
    const json* events = &j;
    if (j.is_object()) {
        if (!j.contains("events")) throw InputError(file, "/events", "missing");
        events = &j["events"];
    }
    if (!events->is_array()) throw InputError(file, "/events", "expected a list of events");
    Session s;
    s.file = file;
    for (std::size_t i = 0; i < events->size(); ++i)
        s.steps.push_back(parse_step((*events)[i], file, "/events/" + std::to_string(i)));
    return s;
}

Session load_session(const std::filesystem::path& file) {
    return parse_session(read_input_file(file), file.string());
}

int key_from_name(const std::string& name) {
    if (name.empty()) return 0;
    return static_cast<int>(SDL_GetScancodeFromName(name.c_str()));
}

std::string key_name(int scancode) {
    return SDL_GetScancodeName(static_cast<SDL_Scancode>(scancode));
}

void SessionRecorder::add(const InputEvent& e, double time) {
    json j;
    j["t"] = std::round(time * 1000.0) / 1000.0;
    const auto screen = [&] { j["screen"] = {e.screen.x(), e.screen.y()}; };
    switch (e.kind) {
        case InputKind::mouse_move:
            j["type"] = "move";
            screen();
            break;
        case InputKind::mouse_down:
            j["type"] = "press";
            j["button"] = e.button;
            screen();
            break;
        case InputKind::mouse_up:
            j["type"] = "release";
            j["button"] = e.button;
            screen();
            break;
        case InputKind::wheel:
            j["type"] = "wheel";
            j["delta"] = e.wheel;
            screen();
            break;
        case InputKind::key_down:
            j["type"] = "key";
            j["key"] = key_name(e.key);
            if (e.ctrl) j["ctrl"] = true;
            if (e.shift) j["shift"] = true;
            if (e.alt) j["alt"] = true;
            break;
        case InputKind::key_up:
            return;  // a "key" step presses and releases
        case InputKind::text:
            j["type"] = "text";
            j["text"] = e.text;
            break;
    }
    events_.push_back(j.dump());
}

void SessionRecorder::add_screenshot(const std::string& name, double time) {
    events_.push_back(json{{"t", time}, {"type", "screenshot"}, {"name", name}}.dump());
}

void SessionRecorder::save(const std::filesystem::path& file) const {
    std::string text = "{\"events\": [\n";
    for (std::size_t i = 0; i < events_.size(); ++i)
        text += "  " + events_[i] + (i + 1 < events_.size() ? ",\n" : "\n");
    text += "]}\n";
    write_file_atomically(file, text, "--record-session");
}

}  // namespace matrvo::ui
