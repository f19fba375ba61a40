#pragma once
// Session scripts: a JSON list of timed input events replayed through the real UI (see
// docs/frontend.md for the format). Positions may be given in scene metres ("scene": [x, y]), in
// screen pixels ("screen": [x, y]) or as the centre of a labelled widget ("widget": "Save"),
// resolved when the event is played. Live input can be recorded to the same format.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "matrvo/types.hpp"
#include "ui/input_event.hpp"

namespace matrvo::ui {

struct Target {
    enum class Space { none, screen, scene, widget } space = Space::none;
    Vec2 p = Vec2::Zero();
    std::string widget;
};

struct SessionStep {
    enum class Kind {
        move,
        press,
        release,
        click,
        drag,
        wheel,
        key,
        text,
        wait,
        screenshot,
        save
    } kind = Kind::wait;
    std::optional<double> at;  // absolute time (s since start); the step waits until then
    Target target, to;         // `to`: end of a drag
    int button = 0;
    int steps = 8;        // drag: intermediate moves
    double amount = 0.0;  // wheel delta; wait seconds
    int frames = 0;       // wait frames
    int key = 0;          // SDL scancode
    bool ctrl = false, shift = false, alt = false;
    std::string text;  // text to type; screenshot name; save path (relative to
                       // --out, no ".."; "" = the scenario)
};

struct Session {
    std::string file;  // for error messages
    std::vector<SessionStep> steps;
};

// Throws InputError naming `file` and the JSON path of a bad event.
Session parse_session(const std::string& json_text, const std::string& file);
Session load_session(const std::filesystem::path& file);

// Collects live events (screen coordinates) with their time and writes a session file.
class SessionRecorder {
  public:
    void add(const InputEvent& e, double time);
    void add_screenshot(const std::string& name, double time);
    // Temporary file + rename. Throws InputError when it cannot be written.
    void save(const std::filesystem::path& file) const;
    std::size_t size() const { return events_.size(); }

  private:
    std::vector<std::string> events_;  // serialised JSON objects
};

// Key names are SDL scancode names ("Space", "Delete", "Z", "Left").
int key_from_name(const std::string& name);  // 0 if unknown
std::string key_name(int scancode);

}  // namespace matrvo::ui
